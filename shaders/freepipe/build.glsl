// FreePipe build: each fragment takes the next slot of its pixel's fixed array with a per-pixel
// atomic counter; past k slots it is dropped (the resolve counts the drops). Multisampled
// (OIT_MSAA): no depth attachment; the shader tests each sample and stores the mask of those in
// front beside the slot.
#include "common/shading.glsl"
#include "freepipe/freepipe.glsl"
#ifdef OIT_TAIL
#define OIT_TAIL_BUILD
#include "common/oit.glsl"
#include "common/tail.glsl"
#endif
#ifdef OIT_MSAA
#include "common/msaa.glsl"
#endif

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
#ifdef OIT_MSAA
  const uint mask = msaa_coverage(opaque_depth, frame.extent.z);
  if (mask == 0u) return;  // every sample hidden
#endif
  const uint slot = imageAtomicAdd(counts, pixel, 1u);
  const uint color = packUnorm4x8(shade(in_normal, in_world));
#ifdef OIT_TAIL
  // tail=1: past k the fragment goes to the tail (its color as a slot would hold it), counted.
  const bool fits = slot < kSlots;
  tail_blend(fits ? vec4(0.0) : unpackUnorm4x8(color));
  OIT_TALLY(counters.tail_blended, fits ? 0u : 1u)
#endif
  if (slot >= kSlots) return;
  slots[first_slot(pixel) + slot] = FragmentSlot(color, floatBitsToUint(gl_FragCoord.z));
#ifdef OIT_MSAA
  coverage[first_slot(pixel) + slot] = mask;
#endif
}
