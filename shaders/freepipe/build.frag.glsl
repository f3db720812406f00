#version 460
#extension GL_GOOGLE_include_directive : require
// FreePipe build: each fragment takes the next slot of its pixel's fixed array with a per-pixel
// atomic counter; past k slots it is dropped (the resolve counts the drops).
#include "common/shading.glsl"
#include "freepipe/freepipe.glsl"

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  const uint slot = imageAtomicAdd(counts, pixel, 1u);
  if (slot >= kSlots) return;
  slots[first_slot(pixel) + slot] =
      FragmentSlot(packUnorm4x8(shade(in_normal)), floatBitsToUint(gl_FragCoord.z));
}
