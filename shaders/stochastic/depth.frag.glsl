#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
// Stochastic transparency, stochastic depth: each fragment writes its depth into the samples its
// random mask covers (gl_SampleMask), so a sample keeps the nearest fragment that covered it: a
// sample of the pixel's visibility function.
#include "common/oit.glsl"
#include "common/shading.glsl"
#include "stochastic/stochastic.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;

void main() {
  if (behind_opaque()) discard;
  const uint mask = coverage_mask(shade(in_normal, in_world).a, in_world);
  OIT_TALLY(counters.unsampled, mask == 0u ? 1u : 0u)
  if (mask == 0u) discard;
  gl_SampleMask[0] = int(mask);
}
