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
  uint left_out;
  OIT_RESOLVE_BEGIN(0u)
    for (uint i = 0u; i < stored; ++i)
      OIT_OFFER(make_key(slots[base + i].depth, slots[base + i].color, i))
  OIT_RESOLVE_END(acc, left_out)
  if (arrived > 0u) atomicAdd(counters.arrived, arrived);
  if (arrived > stored) atomicAdd(counters.dropped, arrived - stored);
  out_color = acc;
}
