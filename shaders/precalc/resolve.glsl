// PreCalc resolve: the pixel's fragments lie contiguously at its offset; sort and composite.
// Multisampled (OIT_MSAA: resolve_sample, resolve_pixel): common/msaa_resolve.glsl, each
// fragment's coverage from the parallel array; the index within the pixel keeps keys unique.
#ifdef OIT_MSAA
#include "common/msaa_resolve.glsl"
#else
#include "common/oit.glsl"
#endif
#include "common/register_sort.glsl"
#include "precalc/precalc.glsl"

layout(location = 0) out vec4 out_color;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  const uint first = offsets[pixel_index(pixel)];
  const uint last = min(first + imageLoad(counts, pixel).r, uint(fragments.length()));
  OIT_ACC_TYPE acc;
  uint left_out, composited;  // past kMaxResolveArray or the walk's bound: lost, and counted
#ifdef OIT_MSAA
#define OIT_FRAGMENT_ID(i) key_id(coverage[i], (i)-first)
#else
#define OIT_FRAGMENT_ID(i) (i)
#endif
  OIT_RESOLVE_SORTED(i, first, i < last,
                     make_key(fragments[i].depth, fragments[i].color, OIT_FRAGMENT_ID(i)), i + 1u,
                     0u, acc, left_out, composited)
  OIT_TALLY(counters.composited, oit_tallies() ? composited : 0u)
  out_color = oit_output(acc);
}
