#version 460
#extension GL_GOOGLE_include_directive : require
// Stochastic transparency, accumulation: every fragment adds its premultiplied color into the
// samples where it is not behind the stochastic depth (LESS_OR_EQUAL, no writes): averaged over
// the samples, its color times an estimate of the transmittance in front of it.
#include "common/shading.glsl"
#include "stochastic/stochastic.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out vec4 out_accum;

void main() {
  if (behind_opaque()) discard;
  out_accum = shade(in_normal, in_world);
}
