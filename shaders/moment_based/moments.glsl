// Moment-based OIT (Münstermann, Krumpen, Klein and Peters, I3D 2018): what its passes share.
// A pixel's transparent fragments are a distribution of absorbance over depth; the first pass
// adds its power moments (b0 = total absorbance, b_k = sum of absorbance * z^k, k = 1..N), the
// second estimates, for each fragment, the absorbance in front of it from them. OIT_MOMENTS is
// N (4 or 6). z: the window depth mapped to [-1, 1] (the paper warps the view depth
// logarithmically between the near and far planes; our cameras fit those around the scene, so
// the window depth spreads the scene over the range as well).
#include "common/frame.glsl"

layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_MOMENTS_COUNTERS) buffer CounterBlock {
  MomentCounters counters;
};

float warped_depth() { return 2.0 * gl_FragCoord.z - 1.0; }

// Absorbance of a fragment of coverage alpha; alpha 1 (opaque) is held just below, as the paper
// does, so the sums stay finite.
float absorbance(float alpha) { return -log(1.0 - min(alpha, 0.9999)); }
