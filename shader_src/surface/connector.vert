#version 310 es
// Bonds as ray-cast capped-cylinder impostors: one box per instance around the cylinder;
// surface.frag intersects the view ray with the cylinder and writes the exact depth. Each half
// of the bond takes the colour of the atom at its end.

layout(constant_id = 3) const int PASS_MODE = 0;  // 0 colour, 1 hull, 2 depth, 3 geometry, 4 hull geometry
layout(constant_id = 28) const float HULL_SIZE = 0.0;

// CONNECTOR_QUAD (define, 0/1, default 0): depth passes from an orthographic viewpoint (a
// directional light's shadow map) draw one quad per bond instead of the box (bundle draw object
// connector-quads): two triangles to set up instead of twelve.
#ifndef CONNECTOR_QUAD
#define CONNECTOR_QUAD 0
#endif
#if CONNECTOR_QUAD
layout(location = 0) in highp vec2 aCorner;   // per vertex: quad corner in [-1, 1]^2
#else
layout(location = 0) in highp vec3 aCorner;   // per vertex: box corner in [-1, 1]^3
#endif
layout(location = 1) in highp vec4 aEndA;     // per instance: end A (model space), radius
layout(location = 2) in highp vec3 aEndB;     // per instance: end B (model space)
layout(location = 3) in mediump vec4 aColor;  // per instance: sRGB colour of end A
layout(location = 4) in mediump vec4 aColorB; // per instance: sRGB colour of end B

uniform highp mat4 uModelView;
uniform highp mat4 uProj;

layout(location = 0) out highp vec3 vViewPos;
layout(location = 1) out highp vec4 vPrimitiveA;  // end A (view space), radius
layout(location = 2) out highp vec3 vPrimitiveB;  // end B (view space)
layout(location = 3) out mediump vec3 vColorA;
layout(location = 4) out mediump vec3 vColorB;

// --- shared srgb decode (identical text in atom.vert, connector.vert) ---
// Per-instance sRGB bytes / 255 -> linear albedo, the exact transfer function (IEC 61966-2-1,
// jcf/bundle/srgb.h): c / 12.92 up to 0.04045, ((c + 0.055) / 1.055)^2.4 above.
highp vec3 srgbToLinear(highp vec3 c) {
  return mix(pow((c + 0.055) / 1.055, vec3(2.4)), c / 12.92, lessThanEqual(c, vec3(0.04045)));
}
// --- end shared srgb decode ---

void main() {
  highp vec3 a = (uModelView * vec4(aEndA.xyz, 1.0)).xyz;
  highp vec3 b = (uModelView * vec4(aEndB, 1.0)).xyz;
  highp float grow = PASS_MODE == 1 || PASS_MODE == 4 ? HULL_SIZE * aEndA.w : 0.0;
  highp float radius = aEndA.w + grow;
  highp vec3 axis = b - a;
  highp float len = max(length(axis), 1e-6);
  highp vec3 u = axis / len;
  highp vec3 helper = abs(u.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  highp vec3 v = normalize(cross(helper, u));
  highp vec3 w = cross(u, v);
#if CONNECTOR_QUAD
  // Looking down -z, the capped cylinder lies inside the rectangle from a - r to b + r along
  // its projected axis and r either side of it (each cap projects to an ellipse of semi-axes r
  // and r |cos|). The quad lies in front of the cylinder, inside the near plane, from where
  // surface.frag casts the ray along -z.
  highp vec2 d = b.xy - a.xy;
  highp float dLen = length(d);
  highp vec2 along = dLen > 1e-6 * len ? d / dLen : vec2(1.0, 0.0);
  highp vec2 xy = 0.5 * (a.xy + b.xy) + along * (aCorner.x * (0.5 * dLen + radius)) +
                  vec2(-along.y, along.x) * (aCorner.y * radius);
  highp float zNear = (-1.0 - uProj[3][2]) / uProj[2][2];
  highp vec3 position = vec3(xy, min(max(a.z, b.z) + radius, zNear - 1e-4 * abs(zNear)));
#else
  highp vec3 position = 0.5 * (a + b) + u * (aCorner.x * (0.5 * len + grow)) +
                        (v * aCorner.y + w * aCorner.z) * radius;
#endif
  vViewPos = position;
  vPrimitiveA = vec4(a - u * grow, radius);
  vPrimitiveB = b + u * grow;
  vColorA = srgbToLinear(aColor.rgb);
  vColorB = srgbToLinear(aColorB.rgb);
  gl_Position = uProj * vec4(position, 1.0);
}
