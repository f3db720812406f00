// PreCalc fill: each fragment writes at its pixel's offset plus a per-pixel atomic slot.
// Multisampled (OIT_MSAA): the count pass's per-sample test again, and the coverage mask stored
// beside the slot.
#include "common/shading.glsl"
#include "precalc/precalc.glsl"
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
  if (mask == 0u) return;
#endif
  const uint slot = imageAtomicAdd(fill, pixel, 1u);
  const uint index = offsets[pixel_index(pixel)] + slot;
  if (index >= uint(fragments.length())) {  // the array is grown after this frame
    atomicAdd(counters.dropped, 1u);
    return;
  }
  fragments[index] =
      FragmentSlot(packUnorm4x8(shade(in_normal, in_world)), floatBitsToUint(gl_FragCoord.z));
#ifdef OIT_MSAA
  coverage[index] = mask;
#endif
}
