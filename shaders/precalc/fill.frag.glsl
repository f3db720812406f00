#version 460
#extension GL_GOOGLE_include_directive : require
// PreCalc fill: each fragment writes at its pixel's offset plus a per-pixel atomic slot.
#include "common/shading.glsl"
#include "precalc/precalc.glsl"

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  const uint slot = imageAtomicAdd(fill, pixel, 1u);
  const uint index = offsets[pixel_index(pixel)] + slot;
  if (index >= uint(fragments.length())) {  // the array is grown after this frame
    atomicAdd(counters.dropped, 1u);
    return;
  }
  fragments[index] = FragmentSlot(packUnorm4x8(shade(in_normal)), floatBitsToUint(gl_FragCoord.z));
}
