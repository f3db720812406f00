// FreePipe resolve: sort the pixel's stored slots and composite them front to back.
// Multisampled (OIT_MSAA: resolve_sample, resolve_pixel): common/msaa_resolve.glsl, each slot's
// coverage from the parallel array; the slot's index within the pixel keeps keys unique.
#ifdef OIT_MSAA
#include "common/msaa_resolve.glsl"
#else
#include "common/oit.glsl"
#endif
#include "common/register_sort.glsl"
#include "freepipe/freepipe.glsl"
#ifdef OIT_TAIL
#include "common/tail.glsl"  // tail=1: what did not fit the k slots, behind them
#endif

layout(location = 0) out vec4 out_color;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  const uint arrived = imageLoad(counts, pixel).r;
  const uint stored = min(arrived, kSlots);
  const uint base = first_slot(pixel);
  OIT_ACC_TYPE acc;
  uint left_out, composited;
#ifdef OIT_MSAA
#define OIT_SLOT_ID(i) key_id(coverage[i], (i)-base)
#else
#define OIT_SLOT_ID(i) (i)
#endif
  OIT_RESOLVE_SORTED(i, base, i < base + stored,
                     make_key(slots[i].depth, slots[i].color, OIT_SLOT_ID(i)), i + 1u, 0u, acc,
                     left_out, composited)
  OIT_TALLY(counters.arrived, oit_tallies() ? arrived : 0u)
  OIT_TALLY(counters.dropped, oit_tallies() ? arrived - stored : 0u)
  OIT_TALLY(counters.composited, oit_tallies() ? composited : 0u)
#ifdef OIT_TAIL
  acc = with_tail(acc, pixel);
#endif
  out_color = oit_output(acc);
}
