// Multisampled resolves of per-pixel fragment arrays (linked list, FreePipe). A fragment's
// coverage mask travels in the top 8 bits of its sort key's id; each fragment is composited into
// the samples it covers. Per sample (OIT_PER_SAMPLE): the shader runs at every sample and keeps
// the one accumulation of gl_SampleID; the composite blends over that sample's opaque color,
// exactly what single-sample rendering does per sample. Per pixel: one invocation keeps all
// samples' accumulations and writes their average (oit_output), blended over the pixel's
// (averaged, after the resolve) opaque color: it walks the fragments once per pixel instead of
// once per sample, and differs from per sample only where both the coverage and the opaque color
// vary inside one pixel. Included for OIT_MSAA instead of common/oit.glsl.
#ifndef OIT_MSAA_RESOLVE_GLSL
#define OIT_MSAA_RESOLVE_GLSL
#include "common/interface.h"
#extension GL_EXT_control_flow_attributes : require

layout(constant_id = OIT_SPEC_SAMPLES) const uint kSamples = 4u;

#ifdef OIT_PER_SAMPLE
#define OIT_ACC_TYPE vec4
#define OIT_ACC_ZERO vec4(0.0)
#define OIT_COMPOSITE(ACC, KEY)                             \
  if ((((KEY).z >> 24u) & (1u << uint(gl_SampleID))) != 0u) \
  ACC = composite_front_to_back(ACC, unpackUnorm4x8((KEY).y))
#else
#define OIT_ACC_TYPE SampleAccumulations
#define OIT_ACC_ZERO no_samples()
#define OIT_COMPOSITE(ACC, KEY) ACC = composite_samples(ACC, KEY)
#endif

#include "common/oit.glsl"

#ifndef OIT_PER_SAMPLE
struct SampleAccumulations {
  vec4 s[8];
};
SampleAccumulations no_samples() {
  SampleAccumulations a;
  [[unroll]] for (uint i = 0u; i < 8u; ++i) a.s[i] = vec4(0.0);
  return a;
}
// Per composited fragment, so unrolled by the preprocessor (common/unroll.glsl says why).
#define OIT_SAMPLE_OVER_(I, A, C, COVERAGE, u0) \
  if (((COVERAGE) & (1u << (I))) != 0u) A.s[I] = composite_front_to_back(A.s[I], C);
SampleAccumulations composite_samples(SampleAccumulations a, uvec3 key) {
  const vec4 c = unpackUnorm4x8(key.y);
  const uint coverage = key.z >> 24u;
  OIT_REP8(OIT_SAMPLE_OVER_, a, c, coverage, 0)
  return a;
}
#endif

// Whether this invocation tallies the pixel's counters: per sample, every sample runs the
// shader; per pixel, a pixel may still get two invocations with complementary sample masks where
// the full-screen triangle is split (llvmpipe splits it after clipping). The one with sample 0
// counts.
bool oit_tallies() {
#ifdef OIT_PER_SAMPLE
  return gl_SampleID == 0;
#else
  return (uint(gl_SampleMaskIn[0]) & 1u) != 0u;
#endif
}

OIT_CONST kCoverageShift = 24u;
uint key_id(uint coverage, uint id) { return (coverage << kCoverageShift) | id; }

#ifdef OIT_PER_SAMPLE
vec4 oit_output(vec4 acc) { return acc; }
#else
vec4 oit_output(SampleAccumulations acc) {
  vec4 sum = vec4(0.0);
  [[unroll]] for (uint i = 0u; i < 8u; ++i) if (i < kSamples) sum += acc.s[i];
  return sum / float(kSamples);
}
#endif
#endif
