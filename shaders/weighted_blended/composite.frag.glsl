#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
// Weighted blended OIT, composite: the weighted average color, covering 1 - revealage of the
// pixel, over the opaque color (premultiplied "over": avg * (1 - r) + dst * r). A pixel whose
// 16-bit accumulation overflowed to infinity takes the paper's remedy (its color replaced by
// its weight: white at the right coverage) and is counted.
#include "common/blended.glsl"
#include "common/oit.glsl"

layout(location = 0) out vec4 out_color;
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_WEIGHTED_ACCUM) uniform sampler2D accum_tex;
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_WEIGHTED_REVEAL) uniform sampler2D reveal_tex;
layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_WEIGHTED_COUNTERS) buffer CounterBlock {
  WeightedCounters counters;
};

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const float revealage = texelFetch(reveal_tex, p, 0).r;
  if (revealage >= 1.0) discard;  // no transparent fragment here
  const vec4 accum = texelFetch(accum_tex, p, 0);
  const bool overflow = any(isinf(accum));
  OIT_TALLY(counters.overflow, overflow ? 1u : 0u)
  out_color = overflow ? vec4(1.0 - revealage) : average_covering(accum, 1.0 - revealage);
}
