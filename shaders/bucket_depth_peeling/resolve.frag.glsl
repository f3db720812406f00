#version 460
#extension GL_GOOGLE_include_directive : require
// Bucket depth peeling, resolve: buckets are in depth order, so the occupied ones are composited
// front to back as they are, no sort; the result is laid over the opaque color (blend: ONE,
// ONE_MINUS_SRC_ALPHA). Counts the occupied buckets: the fragments that were kept.
#extension GL_EXT_control_flow_attributes : require
#include "bucket_depth_peeling/bucket.glsl"
#include "common/oit.glsl"

layout(location = 0) out vec4 out_color;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 acc = vec4(0.0);
  uint kept = 0u;
  if (texelFetch(bounds, p, 0).g >= 0.0) {
    [[unroll]] for (uint t = 0u; t < kMaxBucketTargets; ++t) {
      if (4u * t < kBuckets) {
        const vec4 depths = texelFetch(bucket_depths[t], p, 0);
        [[unroll]] for (uint c = 0u; c < 4u; ++c) {
          const uint bucket = 4u * t + c;
          if (bucket < kBuckets && depths[c] != 0.0) {
            const uint color = imageLoad(bucket_colors, ivec3(p, bucket)).r;
            acc = composite_front_to_back(acc, unpackUnorm4x8(color));
            ++kept;
          }
        }
      }
    }
  }
  if (kept > 0u) atomicAdd(counters.stored, kept);
  out_color = acc;
}
