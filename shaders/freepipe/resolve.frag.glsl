#version 460
#extension GL_GOOGLE_include_directive : require
// FreePipe resolve: sort the pixel's stored slots and composite them front to back.
#include "common/oit.glsl"
#include "freepipe/freepipe.glsl"

layout(location = 0) out vec4 out_color;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  const uint arrived = imageLoad(counts, pixel).r;
  const uint stored = min(arrived, kSlots);
  const uint base = first_slot(pixel);
  vec4 acc;
  uint left_out;  // none: at most k slots are stored
  OIT_RESOLVE(i, base, i < base + stored,
              make_key(slots[i].depth, slots[i].color, i), i + 1u, 0u, acc, left_out)
  if (arrived > 0u) atomicAdd(counters.arrived, arrived);
  if (arrived > stored) atomicAdd(counters.dropped, arrived - stored);
  out_color = acc;
}
