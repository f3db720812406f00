#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
// Weighted blended OIT (McGuire and Bavoil, JCGT 2013), accumulation: each fragment adds its
// premultiplied color and alpha times a weight w(z, alpha) into attachment 0 (ONE, ONE) and
// multiplies (1 - alpha) into the revealage, attachment 1 (ZERO, ONE_MINUS_SRC_COLOR). Order
// does not matter to either sum, so no fragment is stored; the weight is what stands in for
// the sort. Early fragment tests: every invocation is a fragment in front of the opaque depth.
#include "common/oit.glsl"
#include "common/shading.glsl"

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out vec4 out_accum;
layout(location = 1) out vec4 out_reveal;
layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_WEIGHTED_COUNTERS) buffer CounterBlock {
  WeightedCounters counters;
};
layout(constant_id = OIT_SPEC_WEIGHT) const uint kWeight = 10;

// The paper's equations 7-10, with its clamps. z is the view distance (1 / gl_FragCoord.w for a
// perspective projection), in scene units: the paper tuned 7-9 for depths up to about 500, so on
// a scene a few units across they vary little. Equation 10 uses the window depth, which our
// cameras fit to the scene (near and far planes around it).
float weight(float alpha) {
  const float z = 1.0 / gl_FragCoord.w;
  float w = 1.0;
  if (kWeight == 7u) {
    w = 10.0 / (1e-5 + pow(z / 5.0, 2.0) + pow(z / 200.0, 6.0));
  } else if (kWeight == 8u) {
    w = 10.0 / (1e-5 + pow(z / 10.0, 3.0) + pow(z / 200.0, 6.0));
  } else if (kWeight == 9u) {
    w = 0.03 / (1e-5 + pow(z / 200.0, 4.0));
  } else if (kWeight == 10u) {
    w = 3e3 * pow(1.0 - gl_FragCoord.z, 3.0);
  }
  if (kWeight != 0u) w = clamp(w, 1e-2, 3e3);
  return alpha * w;
}

void main() {
  const vec4 c = shade(in_normal, in_world);  // premultiplied
  out_accum = c * weight(c.a);
  out_reveal = vec4(c.a);
  OIT_TALLY(counters.composited, 1u)
}
