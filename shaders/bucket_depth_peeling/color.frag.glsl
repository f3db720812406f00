#version 460
#extension GL_GOOGLE_include_directive : require
// Bucket depth peeling, color pass: the fragment whose depth its bucket kept stores its color
// there. Fragments that lost their bucket store nothing (the resolve counts what was kept);
// fragments tied at the kept depth keep the largest packed color, whatever the draw order.
#include "bucket_depth_peeling/bucket.glsl"
#include "common/shading.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const float z = gl_FragCoord.z;
  if (!in_front_of_opaque(p, z)) return;
  const uint bucket = bucket_of(z, p);
  if (bucket >= kBuckets) {
    atomicAdd(counters.overflow, 1u);
    return;
  }
  float kept = 0.0;
  [[unroll]] for (uint t = 0u; t < kMaxBucketTargets; ++t) if (t == bucket / 4u) kept =
      texelFetch(bucket_depths[t], p, 0)[bucket % 4u];
  if (kept != z) return;
  imageAtomicMax(bucket_colors, ivec3(p, bucket), packUnorm4x8(shade(in_normal, in_world)));
}
