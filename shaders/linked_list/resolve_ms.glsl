// Multisampled resolve of the list (the talk: "works with and without MSAA"). A node's coverage
// (top bits of `next`) travels in its sort key's id; each fragment is composited into the
// samples it covers. Per sample (OIT_PER_SAMPLE): the shader runs at every sample and keeps the
// one accumulation of gl_SampleID; the composite blends over that sample's opaque color, exactly
// what single-sample rendering does per sample. Per pixel: one invocation keeps all samples'
// accumulations and writes their average, blended over the pixel's (averaged, after the resolve)
// opaque color: it walks the list once per pixel instead of once per sample, and differs from
// per sample only where both the coverage and the opaque color vary inside one pixel.
#include "common/interface.h"
#extension GL_EXT_control_flow_attributes : require

layout(constant_id = OIT_SPEC_SAMPLES) const uint kSamples = 4u;

#ifdef OIT_PER_SAMPLE
#define OIT_ACC_TYPE vec4
#define OIT_ACC_ZERO vec4(0.0)
#define OIT_COMPOSITE(ACC, KEY)                                                         \
  if ((((KEY).z >> kNodeIndexBits) & (1u << uint(gl_SampleID))) != 0u)                 \
  ACC = composite_front_to_back(ACC, unpackUnorm4x8((KEY).y))
#else
#define OIT_ACC_TYPE SampleAccumulations
#define OIT_ACC_ZERO no_samples()
#define OIT_COMPOSITE(ACC, KEY) ACC = composite_samples(ACC, KEY)
#endif

#include "common/oit.glsl"
#include "linked_list/list.glsl"

#ifndef OIT_PER_SAMPLE
struct SampleAccumulations {
  vec4 s[8];
};
SampleAccumulations no_samples() {
  SampleAccumulations a;
  [[unroll]] for (uint i = 0u; i < 8u; ++i) a.s[i] = vec4(0.0);
  return a;
}
SampleAccumulations composite_samples(SampleAccumulations a, uvec3 key) {
  const vec4 c = unpackUnorm4x8(key.y);
  const uint coverage = key.z >> kNodeIndexBits;
  [[unroll]] for (uint i = 0u; i < 8u; ++i)
    if ((coverage & (1u << i)) != 0u) a.s[i] = composite_front_to_back(a.s[i], c);
  return a;
}
#endif

layout(constant_id = OIT_SPEC_RESOLVE_ARRAY) const uint kArraySize = 64u;
layout(location = 0) out vec4 out_color;

void main() {
  const uint head = imageLoad(heads, ivec2(gl_FragCoord.xy)).r & kNodeIndexEnd;
  OIT_ACC_TYPE acc;
  uint dropped;
  OIT_RESOLVE(n, head, n != kNodeIndexEnd,
              make_key(load_node(n).depth, load_node(n).color,
                       (load_node(n).next & ~kNodeIndexEnd) | n),
              load_node(n).next & kNodeIndexEnd, kArraySize, acc, dropped)
  // Per sample, every sample's invocation walked the list: count the overflow once.
#ifdef OIT_PER_SAMPLE
  if (dropped > 0u && gl_SampleID == 0) atomicAdd(counters.resolve_overflow, dropped);
  out_color = acc;
#else
  if (dropped > 0u) atomicAdd(counters.resolve_overflow, dropped);
  vec4 sum = vec4(0.0);
  [[unroll]] for (uint i = 0u; i < 8u; ++i)
    if (i < kSamples) sum += acc.s[i];
  out_color = sum / float(kSamples);
#endif
}
