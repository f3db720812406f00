// k-buffer resolve: the slots are already in depth order; composite them front to back until
// the first empty one, then (hybrid) the tail behind them all: its average color covering
// 1 - revealage, as weighted blending composites. Premultiplied out, blended "over" the opaque.
#include "common/blended.glsl"
#include "common/oit.glsl"
#include "k_buffer/k_buffer.glsl"

layout(location = 0) out vec4 out_color;
#ifdef OIT_KBUFFER_TAIL
layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_KBUFFER_TAIL_ACCUM) uniform sampler2D tail_accum;
layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_KBUFFER_TAIL_REVEAL) uniform sampler2D tail_reveal;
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
  const float revealage = texelFetch(tail_reveal, pixel, 0).r;
  const vec4 sum = texelFetch(tail_accum, pixel, 0);
  if (revealage < 1.0) acc = composite_front_to_back(acc, average_covering(sum, 1.0 - revealage));
#endif
  OIT_TALLY(counters.composited, composited)
  out_color = acc;
}
