#version 460
#extension GL_GOOGLE_include_directive : require
// Dual depth peeling, first pass: MAX blending of (-z, z) gives each pixel's nearest and
// farthest transparent depth in front of the opaque surface; also counts the fragments.
#include "common/shading.glsl"
#include "dual_depth_peeling/dual.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out vec2 out_minmax;

void main() {
  const float z = gl_FragCoord.z;
  if (z >= texelFetch(opaque_depth, ivec2(gl_FragCoord.xy), 0).r) discard;
  atomicAdd(counters.total, 1u);
  out_minmax = vec2(-z, z);
}
