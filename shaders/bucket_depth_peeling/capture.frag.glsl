#version 460
#extension GL_GOOGLE_include_directive : require
// Bucket depth peeling, bucket pass (Liu et al. 2009): the fragment's depth goes to the channel
// of its bucket, zero to all others; MAX blending keeps one depth per bucket, the farthest of
// those that collide. Attachments beyond the buckets in use are not bound; their writes drop.
#include "bucket_depth_peeling/bucket.glsl"

layout(location = 0) in vec3 in_normal;  // unused; matches the scene vertex shader
layout(location = 1) in vec3 in_world;   // unused; matches the scene vertex shader
layout(location = 0) out vec4 out_depths0;
layout(location = 1) out vec4 out_depths1;
layout(location = 2) out vec4 out_depths2;
layout(location = 3) out vec4 out_depths3;
layout(location = 4) out vec4 out_depths4;
layout(location = 5) out vec4 out_depths5;
layout(location = 6) out vec4 out_depths6;
layout(location = 7) out vec4 out_depths7;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const float z = gl_FragCoord.z;
  if (!in_front_of_opaque(p, z)) discard;
  vec4 depths[kMaxBucketTargets];
  [[unroll]] for (uint t = 0u; t < kMaxBucketTargets; ++t) depths[t] = vec4(0.0);
  const uint bucket = bucket_of(z, p);
  if (bucket < kBuckets) depths[bucket / 4u][bucket % 4u] = z;
  out_depths0 = depths[0];
  out_depths1 = depths[1];
  out_depths2 = depths[2];
  out_depths3 = depths[3];
  out_depths4 = depths[4];
  out_depths5 = depths[5];
  out_depths6 = depths[6];
  out_depths7 = depths[7];
}
