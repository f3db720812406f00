// k-buffer resolve: the slots are already in depth order; composite them front to back until
// the first empty one, then (hybrid) the tail behind them all: its average color covering
// 1 - revealage, as weighted blending composites. Premultiplied out, blended "over" the opaque.
#include "common/oit.glsl"
#include "k_buffer/k_buffer.glsl"

layout(location = 0) out vec4 out_color;
#ifdef OIT_KBUFFER_TAIL
#include "common/tail.glsl"
#endif

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 acc = vec4(0.0);
  uint composited = 0u;
  for (uint i = 0u; i < kSlots; ++i) {
    const uint64_t v = slots[layered_index(pixel, i)];
    if (v == kEmpty) break;
    acc = composite_front_to_back(acc, unpackUnorm4x8(uint(v)));
    ++composited;
  }
#ifdef OIT_KBUFFER_TAIL
  acc = with_tail(acc, pixel);
#endif
  OIT_TALLY(counters.composited, composited)
  out_color = acc;
}
