// k-buffer build (the nvpro sample's loop64; Bavoil et al. 2007 for the k-buffer): the fragment,
// packed as (depth << 32) | color, goes down its pixel's k slots by atomic min; each slot keeps
// the nearer value and the farther one goes on, so the slots hold the k nearest in ascending
// order whatever the arrival order. What leaves the last slot is displaced: lost and counted,
// or (hybrid, OIT_KBUFFER_TAIL) accumulated into the tail targets unsorted, as weighted blending
// does with weight 1. Early fragment tests: every invocation is in front of the opaque depth.
#include "common/oit.glsl"
#include "common/shading.glsl"
#include "k_buffer/k_buffer.glsl"
#ifdef OIT_KBUFFER_TAIL
#define OIT_TAIL_BUILD
#include "common/tail.glsl"
#endif

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  const uint color = packUnorm4x8(shade(in_normal, in_world));
  uint64_t value = (uint64_t(floatBitsToUint(gl_FragCoord.z)) << 32) | uint64_t(color);
  for (uint i = 0u; i < kSlots && value != kEmpty; ++i) {
    const uint64_t old = atomicMin(slots[layered_index(pixel, i)], value);
    value = max(old, value);  // the farther of the two goes on; empty ends the walk
  }
  const bool displaced = value != kEmpty;
#ifdef OIT_KBUFFER_TAIL
  tail_blend(displaced ? unpackUnorm4x8(uint(value)) : vec4(0.0));  // premultiplied
#endif
  OIT_TALLY(counters.arrived, 1u)
  OIT_TALLY(counters.displaced, displaced ? 1u : 0u)
}
