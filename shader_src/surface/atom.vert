#version 310 es
// Atoms as ray-cast sphere impostors: one camera-facing quad per instance that exactly covers
// the sphere's silhouette; surface.frag intersects the view ray with the sphere and writes the
// exact depth. Spec-constant ids are shared with surface.frag (see shader_src/README.md).

layout(constant_id = 0) const bool ORTHOGRAPHIC = false;
layout(constant_id = 3) const int PASS_MODE = 0;  // 0 colour, 1 hull, 2 depth, 3 geometry, 4 hull geometry
layout(constant_id = 28) const float HULL_SIZE = 0.0;  // fraction of the radius

layout(location = 0) in highp vec2 aCorner;   // per vertex: quad corner in [-1, 1]^2
layout(location = 1) in highp vec4 aSphere;   // per instance: centre (model space), radius
layout(location = 2) in mediump vec4 aColor;  // per instance: sRGB colour, normalized bytes

uniform highp mat4 uModelView;
uniform highp mat4 uProj;

layout(location = 0) out highp vec3 vViewPos;     // quad point in view space: the ray starts here
layout(location = 1) out highp vec4 vPrimitiveA;  // sphere centre (view space), radius
layout(location = 3) out mediump vec3 vColorA;    // linear albedo

// --- shared srgb decode (identical text in atom.vert, connector.vert) ---
// Per-instance sRGB bytes / 255 -> linear albedo, the exact transfer function (IEC 61966-2-1,
// jcf/bundle/srgb.h): c / 12.92 up to 0.04045, ((c + 0.055) / 1.055)^2.4 above.
highp vec3 srgbToLinear(highp vec3 c) {
  return mix(pow((c + 0.055) / 1.055, vec3(2.4)), c / 12.92, lessThanEqual(c, vec3(0.04045)));
}
// --- end shared srgb decode ---

void main() {
  highp vec3 centre = (uModelView * vec4(aSphere.xyz, 1.0)).xyz;
  highp float radius = aSphere.w * (PASS_MODE == 1 || PASS_MODE == 4 ? 1.0 + HULL_SIZE : 1.0);
  highp vec3 position;
  if (ORTHOGRAPHIC) {
    position = centre + vec3(aCorner * radius, radius);
  } else {
    // Quad through the centre, perpendicular to the eye ray, as wide as the tangent cone.
    highp float distance = length(centre);
    highp vec3 axis = centre / distance;
    highp vec3 helper = abs(axis.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    highp vec3 right = normalize(cross(helper, axis));
    highp vec3 up = cross(axis, right);
    highp float inside = max(distance * distance - radius * radius, 1e-6 * distance * distance);
    highp float halfSize = radius * distance * inversesqrt(inside);
    position = centre + (right * aCorner.x + up * aCorner.y) * halfSize;
  }
  vViewPos = position;
  vPrimitiveA = vec4(centre, radius);
  vColorA = srgbToLinear(aColor.rgb);
  gl_Position = uProj * vec4(position, 1.0);
}
