#version 460
#extension GL_GOOGLE_include_directive : require
// Bucket depth peeling, bounding pass: MAX blending of (-z, z) gives each pixel's nearest and
// farthest transparent depth in front of the opaque surface; also counts the fragments.
#include "bucket_depth_peeling/bucket.glsl"

layout(location = 0) in vec3 in_normal;  // unused; matches the scene vertex shader
layout(location = 1) in vec3 in_world;   // unused; matches the scene vertex shader
layout(location = 0) out vec2 out_bounds;

void main() {
  const float z = gl_FragCoord.z;
  if (!in_front_of_opaque(ivec2(gl_FragCoord.xy), z)) discard;
  atomicAdd(counters.total, 1u);
  out_bounds = vec2(-z, z);
}
