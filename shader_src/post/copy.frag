#version 310 es
// Copies the scene colour to the output: planned only when every post effect of the chain was
// specialized away (e.g. DoF whose borders put everything in focus).
precision mediump float;
layout(location = 0) in highp vec2 vUv;
uniform highp sampler2D uColor;
layout(location = 0) out mediump vec4 oColor;
void main() { oColor = vec4(texture(uColor, vUv).rgb, 1.0); }
