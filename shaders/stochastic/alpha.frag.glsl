#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
// Stochastic transparency, total alpha: the product of (1 - alpha) over the pixel's fragments,
// exact and order-independent (ZERO, ONE_MINUS_SRC_COLOR into R16), the coverage the composite
// gives the noisy color (the paper's alpha correction). Early tests against the opaque depth.
#include "common/oit.glsl"
#include "common/shading.glsl"
#include "stochastic/stochastic.glsl"

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out vec4 out_reveal;

void main() {
  out_reveal = vec4(shade(in_normal, in_world).a);
  OIT_TALLY(counters.shaded, 1u)
}
