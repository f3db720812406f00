// What the shadowing passes share: the set-1 bindings, the RSM sample pattern, the one-bounce
// term and the shadow ray through the grid. reference/visibility.cpp mirrors every function
// here on the CPU, operation for operation.
#ifndef OIT_SHADOW_GLSL
#define OIT_SHADOW_GLSL
#include "common/hash.h"
#include "shadowing/interface.h"

layout(std140, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_SHADOW_PARAMS) uniform ParamsBlock {
  ShadowParams params;
};

// RSM texel of a pixel's sample i: a 2D additive recurrence (R2, in 16-bit fixed point) rotated
// per pixel by a hash. All integer, so the GPU and the CPU pick the same texels.
uvec2 shadow_sample_texel(uvec2 pixel, uint i) {
  const uint h = hash(pixel.x + pixel.y * 65536u);
  const uint sx = ((h & 0xffffu) + i * 49471u) & 0xffffu;  // 0.7548777 * 65536
  const uint sy = ((h >> 16) + i * 37345u) & 0xffffu;      // 0.5698403 * 65536
  const uint r = params.counts.w;
  return uvec2((sx * r) >> 16, (sy * r) >> 16);
}

// The one-bounce term of an RSM sample (position xp, normal np, albedo) at x with normal n,
// times the sample's irradiance scale; 0 where either surface faces away (no ray is cast).
float shadow_bounce(vec3 x, vec3 n, vec3 xp, vec3 np) {
  const vec3 d = xp - x;
  const float d2 = dot(d, d);
  const float len = sqrt(d2);
  const float cos_x = dot(n, d) / len;
  const float cos_p = -dot(np, d) / len;
  if (!(cos_x > 0.0) || !(cos_p > 0.0)) return 0.0;
  return params.indirect.x * cos_x * cos_p / max(d2, params.indirect.y);
}

// Moller-Trumbore: whether the segment o + t d, tmin < t < tmax, crosses the triangle abc.
bool shadow_hits(vec3 o, vec3 d, vec3 a, vec3 b, vec3 c, float tmin, float tmax) {
  const vec3 e1 = b - a;
  const vec3 e2 = c - a;
  const vec3 p = cross(d, e2);
  const float det = dot(e1, p);
  if (det == 0.0) return false;
  const float inv = 1.0 / det;
  const vec3 s = o - a;
  const float u = dot(s, p) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const vec3 q = cross(s, e1);
  const float v = dot(d, q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  const float t = dot(e2, q) * inv;
  return t > tmin && t < tmax;
}

// The shadow ray's ends: both pushed off their surfaces along their normals, so neither end's
// own surface is crossed; its length is bounded by the ray knob (tmax < 1 stops it short).
void shadow_ray(vec3 x, vec3 n, vec3 xp, vec3 np, out vec3 o, out vec3 d, out float tmax) {
  o = x + n * params.indirect.w;
  d = (xp + np * params.indirect.w) - o;
  tmax = min(1.0, params.indirect.z / length(d));
}
#endif
