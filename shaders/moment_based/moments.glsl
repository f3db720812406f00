// Moment-based OIT (Münstermann, Krumpen, Klein and Peters, I3D 2018): what its passes share.
// A pixel's transparent fragments are a distribution of absorbance over depth; the first pass
// adds its moments (b0 = total absorbance, then absorbance-weighted functions of depth), the
// second estimates, for each fragment, the absorbance in front of it from them. OIT_MOMENTS is
// the number of real moments past b0 (4, 6 or 8): power moments z^1..z^N, or, with
// OIT_TRIGONOMETRIC, N/2 trigonometric moments exp(i k phase(z)), k = 1..N/2, as (re, im) pairs.
// z: the window depth mapped to [-1, 1] (the paper warps the view depth logarithmically between
// the near and far planes; our cameras fit those around the scene, so the window depth spreads
// the scene over the range as well).
#include "common/frame.glsl"

layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_MOMENTS_COUNTERS) buffer CounterBlock {
  MomentCounters counters;
};

float warped_depth() { return 2.0 * gl_FragCoord.z - 1.0; }

// Absorbance of a fragment of coverage alpha; alpha 1 (opaque) is held just below, as the paper
// does, so the sums stay finite.
float absorbance(float alpha) { return -log(1.0 - min(alpha, 0.9999)); }

// Complex numbers as (re, im).
vec2 cmul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }
vec2 conj(vec2 a) { return vec2(a.x, -a.y); }
vec2 cdiv(vec2 a, vec2 b) { return cmul(a, conj(b)) / dot(b, b); }

#ifdef OIT_TRIGONOMETRIC
// The wrapping zone (the paper's wrapping_zone_parameters y, z, w; MomentBased::allocate
// computes them for its angle of 0.1 pi): depth -1..1 maps to the phase angle/2 .. 2 pi - angle/2.
layout(constant_id = OIT_SPEC_MOMENT_PHASE) const uint kPhaseBits = 0x4042D97Cu;
layout(constant_id = OIT_SPEC_MOMENT_ZONE_SCALE) const uint kZoneScaleBits = 0u;
layout(constant_id = OIT_SPEC_MOMENT_ZONE_OFFSET) const uint kZoneOffsetBits = 0u;

// The point of the unit circle that stands for depth z.
vec2 circle_point(float z) {
  const float half_span = uintBitsToFloat(kPhaseBits);
  const float phase = fma(z, half_span, half_span);
  return vec2(cos(phase), sin(phase));
}
#endif

#ifdef OIT_MOMENTS
// This fragment's moments of depth, weight 1, in the order both storages keep them: z, z^2, ...,
// z^N (power), or (re, im) of w, w^2, ..., w^(N/2) for w = circle_point(z) (trigonometric).
void fragment_moments(out float m[OIT_MOMENTS]) {
#ifdef OIT_TRIGONOMETRIC
  const vec2 w = circle_point(warped_depth());
  const vec2 w2 = cmul(w, w);
  m[0] = w.x;
  m[1] = w.y;
  m[2] = w2.x;
  m[3] = w2.y;
#if OIT_MOMENTS > 4
  const vec2 w3 = cmul(w2, w);
  m[4] = w3.x;
  m[5] = w3.y;
#endif
#if OIT_MOMENTS > 6
  const vec2 w4 = cmul(w2, w2);
  m[6] = w4.x;
  m[7] = w4.y;
#endif
#else
  const float z = warped_depth();
  const float z2 = z * z, z4 = z2 * z2;
  m[0] = z;
  m[1] = z2;
  m[2] = z2 * z;
  m[3] = z4;
#if OIT_MOMENTS > 4
  m[4] = z4 * z;
  m[5] = z4 * z2;
#endif
#if OIT_MOMENTS > 6
  m[6] = z4 * z2 * z;
  m[7] = z4 * z4;
#endif
#endif
}
#endif
