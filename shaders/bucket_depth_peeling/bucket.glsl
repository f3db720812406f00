// Resources of bucket depth peeling (set 1) and the one mapping from a fragment's depth to its
// bucket, shared by every pass so that all of them route a fragment to the same bucket.
#ifndef OIT_BUCKET_GLSL
#define OIT_BUCKET_GLSL
#extension GL_EXT_control_flow_attributes : require
#include "common/interface.h"

layout(constant_id = OIT_BUCKET_CONSTANT_BUCKETS) const uint kBuckets = kMaxBuckets;
layout(constant_id = OIT_BUCKET_CONSTANT_HISTOGRAM) const uint kHistogramTargets = 0u;

layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_BUCKET_OPAQUE_DEPTH) uniform sampler2D opaque_depth;
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_BUCKET_BOUNDS) uniform sampler2D bounds;
layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_BUCKET_HISTOGRAM) uniform usampler2D histogram[kMaxBucketTargets];
layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_BUCKET_DEPTHS) uniform sampler2D bucket_depths[kMaxBucketTargets];
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_BUCKET_COLORS,
       r32ui) uniform uimage2DArray bucket_colors;
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_BUCKET_COUNTERS) buffer CounterBlock {
  BucketCounters counters;
};

bool in_front_of_opaque(ivec2 p, float z) { return z < texelFetch(opaque_depth, p, 0).r; }

// Which of n equal subintervals of the pixel's [nearest, farthest] range holds z. `precise`
// keeps the compiler from contracting it differently in different passes.
uint depth_slot(float z, ivec2 p, uint n) {
  const vec2 range = texelFetch(bounds, p, 0).rg;
  const float near = -range.x, far = range.y;
  if (!(far > near)) return 0u;
  precise const float t = (z - near) / (far - near) * float(n);
  return min(uint(max(t, 0.0)), n - 1u);
}

// The bucket of a fragment at depth z: its subinterval (uniform, Liu et al. 2009, section 3), or,
// adaptive (section 4), the number of occupied histogram bins in front of its bin, so that each
// occupied bin has a bucket of its own. kBuckets or more: no bucket is left for it.
uint bucket_of(float z, ivec2 p) {
  if (kHistogramTargets == 0u) return depth_slot(z, p, kBuckets);
  const uint bin = depth_slot(z, p, kHistogramTargets * kBinsPerTarget);
  uint before = 0u;
  [[unroll]] for (uint t = 0u; t < kMaxBucketTargets; ++t) {
    if (t < kHistogramTargets) {
      const uvec4 words = texelFetch(histogram[t], p, 0);
      [[unroll]] for (uint w = 0u; w < 4u; ++w) {
        const uint first = (t * 4u + w) * 32u;  // the word's first bin
        const uint mask = bin >= first + 32u ? 0xFFFFFFFFu
                          : bin > first      ? (1u << (bin - first)) - 1u
                                             : 0u;
        before += bitCount(words[w] & mask);
      }
    }
  }
  return before;
}
#endif
