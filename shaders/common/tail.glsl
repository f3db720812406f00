// Tail blending (the nvpro sample's OIT_TAILBLEND; Maule et al.'s hybrid transparency): what a
// bounded method cannot keep in order is blended unsorted into two targets, as weighted
// blending does with weight 1 (a sum of premultiplied colors; a product of 1 - alpha), and
// composited behind everything it kept: nothing is lost but the tail's order. The build side
// (OIT_TAIL_BUILD) writes color attachments 0 and 1; the resolve side reads them as textures.
#ifndef OIT_TAIL_GLSL
#define OIT_TAIL_GLSL
#include "common/blended.glsl"
#include "common/interface.h"
#include "common/oit.glsl"

#ifdef OIT_TAIL_BUILD
layout(location = 0) out vec4 out_tail_accum;
layout(location = 1) out vec4 out_tail_reveal;
// Every invocation writes both: the premultiplied color it could not keep, or nothing.
void tail_blend(vec4 premultiplied) {
  out_tail_accum = premultiplied;
  out_tail_reveal = vec4(premultiplied.a);
}
void tail_keep() { tail_blend(vec4(0.0)); }
#else
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_TAIL_ACCUM) uniform sampler2D tail_accum;
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_TAIL_REVEAL) uniform sampler2D tail_reveal;
// The front-to-back accumulation `acc` of what was kept, with the pixel's tail behind it: its
// average color covering 1 - revealage.
vec4 with_tail(vec4 acc, ivec2 pixel) {
  const float revealage = texelFetch(tail_reveal, pixel, 0).r;
  if (revealage >= 1.0) return acc;
  return composite_front_to_back(
      acc, average_covering(texelFetch(tail_accum, pixel, 0), 1.0 - revealage));
}
#endif
#endif
