// Moment-based OIT, second pass: each fragment's transmittance T from the moments of its pixel
// (the lower bound of the absorbance in front of it from the canonical representation, biased
// and overestimated as the paper says), and T * premultiplied color added into the light
// target. The composite divides by the summed T * alpha and covers 1 - exp(-b0).
#include "common/oit.glsl"
#include "common/shading.glsl"
#include "moment_based/moments.glsl"

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out vec4 out_light;
#ifdef OIT_MOMENTS_16
#include "moment_based/packed.glsl"
#else
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_MOMENTS_B0) uniform sampler2D b0_tex;
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_MOMENTS_LOW) uniform sampler2D low_tex;
#if OIT_MOMENTS > 4
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_MOMENTS_HIGH) uniform sampler2D high_tex;
#endif
#endif
// The paper's bias (its supplementary material's values for 32- or 16-bit storage) as float bits.
layout(constant_id = OIT_SPEC_MOMENT_BIAS) const uint kBiasBits = 0x3506AD01u;  // 5e-7

// The Hankel (power) or Toeplitz (trigonometric) matrix is n x n; n points carry the canonical
// representation.
const int kN = OIT_MOMENTS / 2 + 1;
// Every loop here and in trigonometric.glsl counts up to a constant, with guards: llvmpipe left
// loops that count down or stop at another loop's counter as loops (common/unroll.glsl), and
// they cost this pass half its time there.
const float kOverestimation = 0.25;  // the share of the fragment's own absorbance in front of it

// The roots of the complex polynomial c0 + c1 t + ... + c_{kN-1} t^(kN-1), by Durand-Kerner's
// simultaneous iteration from points spread around the unit circle (where trigonometric
// moments' roots lie; power moments' roots are real and converge from there too).
void durand_kerner(vec2 c[kN], out vec2 r[kN - 1]) {
  vec2 a[kN];  // monic
  [[unroll]] for (int i = 0; i < kN; ++i) a[i] = cdiv(c[i], c[kN - 1]);
  vec2 start = vec2(1.0, 0.0);
  [[unroll]] for (int i = 0; i < kN - 1; ++i) {
    start = cmul(start, vec2(0.4, 0.9));
    r[i] = start;
  }
  for (int it = 0; it < 32; ++it) {
    [[unroll]] for (int i = 0; i < kN - 1; ++i) {
      vec2 v = a[kN - 1];  // Horner
      [[unroll]] for (int k = 1; k < kN; ++k) v = cmul(v, r[i]) + a[kN - 1 - k];
      vec2 den = vec2(1.0, 0.0);
      [[unroll]] for (int j = 0; j < kN - 1; ++j) den = j != i ? cmul(den, r[i] - r[j]) : den;
      if (dot(den, den) > 0.0) r[i] -= cdiv(v, den);
    }
  }
}

#ifdef OIT_TRIGONOMETRIC
#include "moment_based/trigonometric.glsl"
#else
// The paper's bias vectors: the moments of a distribution the estimate is pulled towards (its
// own for 16-bit storage, where the bias is stronger).
#if defined(OIT_MOMENTS_16) && OIT_MOMENTS == 4
const float kBiasVector[4] = float[4](0.0, 0.628, 0.0, 0.628);
#elif defined(OIT_MOMENTS_16) && OIT_MOMENTS == 6
const float kBiasVector[6] = float[6](0.0, 0.5566, 0.0, 0.489, 0.0, 0.47869382);
#elif defined(OIT_MOMENTS_16)
const float kBiasVector[8] =
    float[8](0.0, 0.42474916, 0.0, 0.22407803, 0.0, 0.15369231, 0.0, 0.12900441);
#elif OIT_MOMENTS == 4
const float kBiasVector[4] = float[4](0.0, 0.375, 0.0, 0.375);
#elif OIT_MOMENTS == 6
const float kBiasVector[6] = float[6](0.0, 0.48, 0.0, 0.451, 0.0, 0.45);
#else
const float kBiasVector[8] = float[8](0.0, 0.75, 0.0, 0.67666667, 0.0, 0.63, 0.0, 0.60030303);
#endif

// Real roots of c0 + c1 t + c2 t^2 (two), + c3 t^3 (three) or + c4 t^4 (four; the moment theory
// guarantees they are real). The cubic by the trigonometric method, the quartic by Durand-Kerner.
#if OIT_MOMENTS == 4
void roots(float c[kN], out float r[kN - 1]) {
  const float p = c[1] / c[2], q = c[0] / c[2];
  const float d = sqrt(max(0.25 * p * p - q, 0.0));
  r[0] = -0.5 * p - d;
  r[1] = -0.5 * p + d;
}
#elif OIT_MOMENTS == 6
void roots(float c[kN], out float r[kN - 1]) {
  const float a = c[2] / c[3], b = c[1] / c[3], d = c[0] / c[3];
  // t = s - a/3: s^3 + p s + q = 0
  const float p = b - a * a / 3.0;
  const float q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + d;
  const float m = 2.0 * sqrt(max(-p / 3.0, 0.0));
  const float arg = m > 0.0 ? clamp(3.0 * q / (p * m), -1.0, 1.0) : 0.0;
  const float theta = acos(arg) / 3.0;
  for (int k = 0; k < 3; ++k) r[k] = m * cos(theta - 2.0944 * float(k)) - a / 3.0;
}
#elif OIT_MOMENTS == 8
void roots(float c[kN], out float r[kN - 1]) {
  vec2 cc[kN], z[kN - 1];
  [[unroll]] for (int i = 0; i < kN; ++i) cc[i] = vec2(c[i], 0.0);
  durand_kerner(cc, z);
  [[unroll]] for (int i = 0; i < kN - 1; ++i) r[i] = z[i].x;
}
#endif

float transmittance(float b0, float m[OIT_MOMENTS], float z) {
  const float kBias = uintBitsToFloat(kBiasBits);
  float b[2 * kN - 1];  // b[0] = 1, then the biased normalized moments
  b[0] = 1.0;
  [[unroll]] for (int k = 0; k < OIT_MOMENTS; ++k) b[k + 1] = mix(m[k], kBiasVector[k], kBias);
  // LDL^T of the Hankel matrix H[i][j] = b[i + j].
  float l[kN][kN], d[kN];
  [[unroll]] for (int j = 0; j < kN; ++j) {
    float djj = b[2 * j];
    [[unroll]] for (int k = 0; k < kN; ++k) if (k < j) djj -= l[j][k] * l[j][k] * d[k];
    d[j] = djj;
    [[unroll]] for (int i = 0; i < kN; ++i) {
      if (i > j) {
        float lij = b[i + j];
        [[unroll]] for (int k = 0; k < kN; ++k) if (k < j) lij -= l[i][k] * l[j][k] * d[k];
        l[i][j] = lij / djj;
      }
    }
  }
  // Solve H c = (1, z, z^2, ...): the polynomial whose roots with z support the canonical
  // distribution.
  float c[kN];
  float zk = 1.0;
  [[unroll]] for (int i = 0; i < kN; ++i) {
    float v = zk;
    [[unroll]] for (int k = 0; k < kN; ++k) if (k < i) v -= l[i][k] * c[k];
    c[i] = v;
    zk *= z;
  }
  [[unroll]] for (int i = 0; i < kN; ++i) c[i] /= d[i];
  [[unroll]] for (int n = 0; n < kN; ++n) {
    const int i = kN - 1 - n;
    [[unroll]] for (int k = 0; k < kN; ++k) if (k > i) c[i] -= l[k][i] * c[k];
  }
  float r[kN - 1];
  roots(c, r);
  // The polynomial through (z, overestimation) and (root, root < z ? 1 : 0), by Newton's divided
  // differences; its dot product with the moments is the absorbance in front of z, over b0.
  float x[kN], f[kN];
  x[0] = z;
  f[0] = kOverestimation;
  [[unroll]] for (int i = 1; i < kN; ++i) {
    x[i] = r[i - 1];
    f[i] = r[i - 1] < z ? 1.0 : 0.0;
  }
  [[unroll]] for (int j = 1; j < kN; ++j) {
    [[unroll]] for (int n = 0; n < kN; ++n) {
      const int i = kN - 1 - n;
      if (i >= j) f[i] = (f[i] - f[i - 1]) / (x[i] - x[i - j]);
    }
  }
  float poly[kN];  // monomial coefficients, from the Newton form by Horner
  [[unroll]] for (int i = 0; i < kN; ++i) poly[i] = 0.0;
  [[unroll]] for (int n = 0; n < kN; ++n) {
    const int i = kN - 1 - n;
    [[unroll]] for (int m = 1; m < kN; ++m) {
      const int k = kN - m;
      poly[k] = poly[k - 1] - x[i] * poly[k];
    }
    poly[0] = f[i] - x[i] * poly[0];
  }
  float absorbance_in_front = 0.0;
  [[unroll]] for (int k = 0; k < kN; ++k) absorbance_in_front += poly[k] * b[k];
  return clamp(exp(-b0 * absorbance_in_front), 0.0, 1.0);
}

#endif

// The pixel's zeroth moment and its normalized moments b_k / b0, in the order z, z^2, ... (power)
// or (re, im) of exp(i k phase), k = 1, 2, ... (trigonometric).
float load_moments(ivec2 p, out float b[OIT_MOMENTS]) {
#ifdef OIT_MOMENTS_16
  load_packed(p, b);
  storage_offset(b, -1.0);
  from_storage_basis(b);
  return load_b0(p);
#else
  const float b0 = texelFetch(b0_tex, p, 0).r;
  const vec4 low = texelFetch(low_tex, p, 0) / b0;
  b[0] = low.x;
  b[1] = low.y;
  b[2] = low.z;
  b[3] = low.w;
#if OIT_MOMENTS > 4
  const vec4 high = texelFetch(high_tex, p, 0) / b0;
  b[4] = high.x;
  b[5] = high.y;
#endif
#if OIT_MOMENTS > 6
  b[6] = high.z;
  b[7] = high.w;
#endif
  return b0;
#endif
}

void main() {
  float b[OIT_MOMENTS];
  const float b0 = load_moments(ivec2(gl_FragCoord.xy), b);
#ifdef OIT_TRIGONOMETRIC
  vec2 m[OIT_MOMENTS / 2];
  [[unroll]] for (int k = 0; k < OIT_MOMENTS / 2; ++k) m[k] = vec2(b[2 * k], b[2 * k + 1]);
  out_light = shade(in_normal, in_world) * transmittance(b0, m, warped_depth());
#else
  out_light = shade(in_normal, in_world) * transmittance(b0, b, warped_depth());
#endif
  OIT_TALLY(counters.composited, 1u)
}
