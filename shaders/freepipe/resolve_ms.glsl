// FreePipe's multisampled resolve: common/msaa_resolve.glsl over the pixel's slots, each with
// its coverage from the parallel array; the slot's index within the pixel keeps keys unique.
#define OIT_MSAA
#include "common/msaa_resolve.glsl"
#include "freepipe/freepipe.glsl"

layout(location = 0) out vec4 out_color;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  const uint arrived = imageLoad(counts, pixel).r;
  const uint stored = min(arrived, kSlots);
  const uint base = first_slot(pixel);
  OIT_ACC_TYPE acc;
  uint left_out;  // none: at most k slots are stored
  OIT_RESOLVE(i, base, i < base + stored,
              make_key(slots[i].depth, slots[i].color, key_id(coverage[i], i - base)), i + 1u, 0u,
              acc, left_out)
  const bool tally = msaa_tallies();
  if (tally && arrived > 0u) atomicAdd(counters.arrived, arrived);
  if (tally && arrived > stored) atomicAdd(counters.dropped, arrived - stored);
  out_color = msaa_result(acc);
}
