// PreCalc's multisampled resolve: common/msaa_resolve.glsl over the pixel's contiguous
// fragments, each with its coverage; the index within the pixel keeps keys unique.
#define OIT_MSAA
#include "common/msaa_resolve.glsl"
#include "precalc/precalc.glsl"

layout(location = 0) out vec4 out_color;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  const uint first = offsets[pixel_index(pixel)];
  const uint last = min(first + imageLoad(counts, pixel).r, uint(fragments.length()));
  OIT_ACC_TYPE acc;
  uint left_out;  // none: the array holds every counted fragment
  OIT_RESOLVE(i, first, i < last,
              make_key(fragments[i].depth, fragments[i].color, key_id(coverage[i], i - first)),
              i + 1u, 0u, acc, left_out)
  out_color = msaa_result(acc);
}
