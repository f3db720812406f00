#version 460
#extension GL_GOOGLE_include_directive : require
// Stochastic transparency, composite with alpha correction: the accumulated color averaged over
// the samples and normalized by its own alpha, covering the exact 1 - product(1 - alpha).
#include "common/blended.glsl"
#include "common/interface.h"

layout(location = 0) out vec4 out_color;
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_STOCHASTIC_ACCUM) uniform sampler2DMS accum;
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_STOCHASTIC_REVEAL) uniform sampler2D reveal;
layout(constant_id = OIT_SPEC_STOCHASTIC_SAMPLES) const uint kSamples = 4;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const float revealage = texelFetch(reveal, p, 0).r;
  if (revealage >= 1.0) discard;  // no transparent fragment here
  vec4 sum = vec4(0.0);
  for (uint i = 0u; i < kSamples; ++i) sum += texelFetch(accum, p, int(i));
  out_color = average_covering(sum, 1.0 - revealage);
}
