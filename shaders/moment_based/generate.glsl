// Moment-based OIT, first pass: every fragment adds its absorbance and its absorbance-weighted
// powers of depth (additive blending into 32-bit float targets). No color is kept.
#include "common/oit.glsl"
#include "common/shading.glsl"
#include "moment_based/moments.glsl"

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out float out_b0;
layout(location = 1) out vec4 out_low;  // b1..b4
#if OIT_MOMENTS == 6
layout(location = 2) out vec2 out_high;  // b5, b6
#endif

void main() {
  const float a = absorbance(shade(in_normal, in_world).a);
  const float z = warped_depth();
  const float z2 = z * z;
  out_b0 = a;
  out_low = a * vec4(z, z2, z2 * z, z2 * z2);
#if OIT_MOMENTS == 6
  out_high = a * vec2(z2 * z2 * z, z2 * z2 * z2);
#endif
  OIT_TALLY(counters.generated, 1u)
}
