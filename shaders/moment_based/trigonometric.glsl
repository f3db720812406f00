// Moment-based OIT with trigonometric moments (the paper's section 3.3): the transmittance in
// front of depth z from b0 and N/2 = kN - 1 complex moments, included by resolve.glsl. The same
// bound as the power moments' on the unit circle: the Toeplitz matrix of the moments in place
// of the Hankel matrix, the roots of the kernel polynomial on the circle, and each root
// weighted by whether it comes before z going round from the phase of depth -1 (with a linear
// ramp in the wrapping zone, where depths past 1 would meet those before -1).

// A parameter that grows monotonically with the angle of a point on the unit circle (not the
// angle itself: cheaper, and only the order matters). MomentBased::allocate's copy must match.
float circle_to_parameter(vec2 p) {
  float r = abs(p.y) - abs(p.x);
  r = p.x < 0.0 ? 2.0 - r : r;
  return p.y < 0.0 ? 6.0 - r : r;
}

// 1 for a root before the fragment, plus the wrapping zone's ramp.
float root_weight(float fragment, float root) {
  const float ramp = fma(root, uintBitsToFloat(kZoneScaleBits), uintBitsToFloat(kZoneOffsetBits));
  return (root < fragment ? 1.0 : 0.0) + clamp(ramp, 0.0, 1.0);
}

float transmittance(float b0, vec2 m[kN - 1], float z) {
  // The bias pulls the moments towards 0, the centre of the disk (the moments of a uniform
  // distribution on the circle).
  const float keep = 1.0 - uintBitsToFloat(kBiasBits);
  vec2 b[kN];
  b[0] = vec2(1.0, 0.0);
  [[unroll]] for (int k = 1; k < kN; ++k) b[k] = m[k - 1] * keep;
  // LDL^H of the Hermitian Toeplitz matrix T[i][j] = b[i - j], b[-k] = conj(b[k]).
  vec2 l[kN][kN];
  float d[kN];
  [[unroll]] for (int j = 0; j < kN; ++j) {
    float djj = 1.0;
    [[unroll]] for (int k = 0; k < kN; ++k) if (k < j) djj -= d[k] * dot(l[j][k], l[j][k]);
    d[j] = djj;
    [[unroll]] for (int i = 0; i < kN; ++i) {
      if (i > j) {
        vec2 lij = b[i - j];
        [[unroll]] for (int k = 0; k < kN; ++k) if (k < j) lij -=
            d[k] * cmul(l[i][k], conj(l[j][k]));
        l[i][j] = lij / djj;
      }
    }
  }
  // Solve T c = (1, w, w^2, ...) for the circle point w of z.
  const vec2 w = circle_point(z);
  vec2 c[kN];
  vec2 wk = vec2(1.0, 0.0);
  [[unroll]] for (int i = 0; i < kN; ++i) {
    vec2 v = wk;
    [[unroll]] for (int k = 0; k < kN; ++k) if (k < i) v -= cmul(l[i][k], c[k]);
    c[i] = v;
    wk = cmul(wk, w);
  }
  [[unroll]] for (int i = 0; i < kN; ++i) c[i] /= d[i];
  [[unroll]] for (int n = 0; n < kN; ++n) {
    const int i = kN - 1 - n;
    [[unroll]] for (int k = 0; k < kN; ++k) if (k > i) c[i] -= cmul(conj(l[k][i]), c[k]);
  }
  // The kernel polynomial's roots: the support of the canonical representation, with w.
  vec2 coeffs[kN], r[kN - 1];
  [[unroll]] for (int i = 0; i < kN; ++i) coeffs[i] = conj(c[i]);
  durand_kerner(coeffs, r);
  // The polynomial through (w, overestimation) and (root, its weight), by Newton's divided
  // differences in the complex plane; the real part of its dot product with the moments is the
  // absorbance in front of z, over b0.
  const float at = circle_to_parameter(w);
  vec2 x[kN], f[kN];
  x[0] = w;
  f[0] = vec2(kOverestimation, 0.0);
  [[unroll]] for (int i = 1; i < kN; ++i) {
    x[i] = r[i - 1];
    f[i] = vec2(root_weight(at, circle_to_parameter(normalize(r[i - 1]))), 0.0);
  }
  [[unroll]] for (int j = 1; j < kN; ++j) {
    [[unroll]] for (int n = 0; n < kN; ++n) {
      const int i = kN - 1 - n;
      if (i >= j) f[i] = cdiv(f[i] - f[i - 1], x[i] - x[i - j]);
    }
  }
  vec2 poly[kN];
  [[unroll]] for (int i = 0; i < kN; ++i) poly[i] = vec2(0.0);
  [[unroll]] for (int n = 0; n < kN; ++n) {
    const int i = kN - 1 - n;
    [[unroll]] for (int m = 1; m < kN; ++m) {
      const int k = kN - m;
      poly[k] = poly[k - 1] - cmul(x[i], poly[k]);
    }
    poly[0] = f[i] - cmul(x[i], poly[0]);
  }
  float absorbance_in_front = 0.0;
  [[unroll]] for (int k = 0; k < kN; ++k) absorbance_in_front += cmul(b[k], poly[k]).x;
  return clamp(exp(-b0 * absorbance_in_front), 0.0, 1.0);
}
