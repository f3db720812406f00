// Moment-based OIT, first pass: every fragment adds its absorbance and its absorbance-weighted
// moments of depth (additive blending into 32-bit float targets). No color is kept.
#include "common/oit.glsl"
#include "common/shading.glsl"
#include "moment_based/moments.glsl"

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out float out_b0;
layout(location = 1) out vec4 out_low;  // b1..b4: power, or trigonometric 1, 2 as (re, im)
#if OIT_MOMENTS == 6
layout(location = 2) out vec2 out_high;  // b5, b6: power, or trigonometric 3
#elif OIT_MOMENTS == 8
layout(location = 2) out vec4 out_high;  // b5..b8: power, or trigonometric 3, 4
#endif

void main() {
  const float a = absorbance(shade(in_normal, in_world).a);
  out_b0 = a;
  float m[OIT_MOMENTS];
  fragment_moments(m);
  out_low = a * vec4(m[0], m[1], m[2], m[3]);
#if OIT_MOMENTS == 6
  out_high = a * vec2(m[4], m[5]);
#elif OIT_MOMENTS == 8
  out_high = a * vec4(m[4], m[5], m[6], m[7]);
#endif
  OIT_TALLY(counters.generated, 1u)
}
