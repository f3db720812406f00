// Moment-based OIT, composite: the light the resolve pass added, normalized by its summed
// transmittance-weighted alpha, covering 1 - exp(-b0) of the pixel, over the opaque color.
#include "common/blended.glsl"
#include "common/interface.h"

layout(location = 0) out vec4 out_color;
#ifdef OIT_MOMENTS_16
#include "moment_based/packed.glsl"
#else
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_MOMENTS_B0) uniform sampler2D b0_tex;
float load_b0(ivec2 p) { return texelFetch(b0_tex, p, 0).r; }
#endif
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_MOMENTS_LIGHT) uniform sampler2D light_tex;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const float b0 = load_b0(p);
  if (b0 <= 0.0) discard;  // no transparent fragment here
  const vec4 light = texelFetch(light_tex, p, 0);
  out_color = average_covering(light, 1.0 - exp(-b0));
}
