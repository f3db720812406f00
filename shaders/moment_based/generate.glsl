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
#ifdef OIT_TRIGONOMETRIC
  const vec2 w = circle_point(warped_depth());
  const vec2 w2 = cmul(w, w);
  out_low = a * vec4(w, w2);
#if OIT_MOMENTS == 6
  out_high = a * cmul(w2, w);
#elif OIT_MOMENTS == 8
  out_high = a * vec4(cmul(w2, w), cmul(w2, w2));
#endif
#else
  const float z = warped_depth();
  const float z2 = z * z, z4 = z2 * z2;
  out_low = a * vec4(z, z2, z2 * z, z4);
#if OIT_MOMENTS == 6
  out_high = a * vec2(z4 * z, z4 * z2);
#elif OIT_MOMENTS == 8
  out_high = a * vec4(z4 * z, z4 * z2, z4 * z2 * z, z4 * z4);
#endif
#endif
  OIT_TALLY(counters.generated, 1u)
}
