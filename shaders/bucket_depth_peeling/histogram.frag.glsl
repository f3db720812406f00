#version 460
#extension GL_GOOGLE_include_directive : require
// Adaptive bucket depth peeling, histogram pass: the bit of the fragment's depth bin is ORed
// (logic op) into kHistogramTargets x 128 bins spanning the pixel's depth range.
#include "bucket_depth_peeling/bucket.glsl"

layout(location = 0) in vec3 in_normal;  // unused; matches the scene vertex shader
layout(location = 1) in vec3 in_world;   // unused; matches the scene vertex shader
layout(location = 0) out uvec4 out_bins0;
layout(location = 1) out uvec4 out_bins1;
layout(location = 2) out uvec4 out_bins2;
layout(location = 3) out uvec4 out_bins3;
layout(location = 4) out uvec4 out_bins4;
layout(location = 5) out uvec4 out_bins5;
layout(location = 6) out uvec4 out_bins6;
layout(location = 7) out uvec4 out_bins7;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const float z = gl_FragCoord.z;
  if (!in_front_of_opaque(p, z)) discard;
  const uint bin = depth_slot(z, p, kHistogramTargets * kBinsPerTarget);
  uvec4 bins[kMaxBucketTargets];
  [[unroll]] for (uint t = 0u; t < kMaxBucketTargets; ++t) bins[t] = uvec4(0u);
  bins[bin / kBinsPerTarget][(bin % kBinsPerTarget) / 32u] = 1u << (bin % 32u);
  out_bins0 = bins[0];
  out_bins1 = bins[1];
  out_bins2 = bins[2];
  out_bins3 = bins[3];
  out_bins4 = bins[4];
  out_bins5 = bins[5];
  out_bins6 = bins[6];
  out_bins7 = bins[7];
}
