// Moment-based OIT's 16-bit storage of power moments (Münstermann et al. 2018, from moment shadow
// mapping): normalized moments b1..bN (b_k / b0, the order z, z^2, ..., z^N) go through a linear
// map and an offset that spread every moment vector a distribution on [-1, 1] can have over
// [0, 1], where UNORM16 keeps them; dequantize undoes the map. The maps' entries are the
// paper's (its published shader code). Written in what C++ and GLSL share: the shaders and
// tests/moment_quantize.cpp compile this same text.
#ifndef OIT_MOMENT_QUANTIZE_H
#define OIT_MOMENT_QUANTIZE_H

#ifdef __cplusplus
#define OIT_QUANTIZE_INLINE inline
#define OIT_INOUT
namespace oit::shaderio {
#else
#define OIT_QUANTIZE_INLINE
#define OIT_INOUT inout
#endif

// Odd moments sit at b[0], b[2], ...; even ones at b[1], b[3], ....
OIT_QUANTIZE_INLINE void quantize_power4(OIT_INOUT float b[4]) {
  const float o0 = b[0], e0 = b[1], o1 = b[2], e1 = b[3];
  b[0] = 1.5f * o0 - 2.0f * o1;
  b[2] = 0.86602540378f * o0 - 0.38490017946f * o1;
  b[1] = 4.0f * e0 - 4.0f * e1;
  b[3] = 0.5f * e0 + 0.5f * e1;
}

OIT_QUANTIZE_INLINE void dequantize_power4(OIT_INOUT float b[4]) {
  const float o0 = b[0], e0 = b[1], o1 = b[2], e1 = b[3];
  b[0] = -0.33333333333f * o0 + 1.73205080757f * o1;
  b[2] = -0.75f * o0 + 1.29903810568f * o1;
  b[1] = 0.125f * e0 + e1;
  b[3] = -0.125f * e0 + e1;
}

// sign 1 after quantize_power4 (into [0, 1]), -1 before dequantize_power4.
OIT_QUANTIZE_INLINE void offset_power4(OIT_INOUT float b[4], float sign) {
  b[0] += 0.5f * sign;
  b[2] += 0.5f * sign;
}

OIT_QUANTIZE_INLINE void quantize_power6(OIT_INOUT float b[6]) {
  const float o0 = b[0], o1 = b[2], o2 = b[4], e0 = b[1], e1 = b[3], e2 = b[5];
  b[0] = 2.5f * o0 - 10.0f * o1 + 8.0f * o2;
  b[2] = -1.87499864450f * o0 + 4.20757543111f * o1 - 1.83257678661f * o2;
  b[4] = 1.26583039016f * o0 - 1.47644882902f * o1 + 0.71061660238f * o2;
  b[1] = 4.0f * e0 - 4.0f * e1;
  b[3] = 9.0f * e0 - 24.0f * e1 + 16.0f * e2;
  b[5] = -0.57759806484f * e0 + 4.61936647543f * e1 - 3.07953906655f * e2;
}

OIT_QUANTIZE_INLINE void dequantize_power6(OIT_INOUT float b[6]) {
  const float o0 = b[0], o1 = b[2], o2 = b[4], e0 = b[1], e1 = b[3], e2 = b[5];
  b[0] = -0.02877789192f * o0 + 0.47635550422f * o1 + 1.55242808973f * o2;
  b[2] = 0.09995235706f * o0 + 0.84532580931f * o1 + 1.05472570761f * o2;
  b[4] = 0.25893353755f * o0 + 0.90779616657f * o1 + 0.83327335647f * o2;
  b[1] = 0.00001253044f * e0 + 0.16668494186f * e1 + 0.86602540579f * e2;
  b[3] = -0.24998746956f * e0 + 0.16668494186f * e1 + 0.86602540579f * e2;
  b[5] = -0.37498825271f * e0 + 0.21876713299f * e1 + 0.81189881793f * e2;
}

OIT_QUANTIZE_INLINE void offset_power6(OIT_INOUT float b[6], float sign) {
  b[0] += 0.5f * sign;
  b[2] += 0.5f * sign;
  b[4] += 0.5f * sign;
  b[5] += 0.018888946f * sign;
}

OIT_QUANTIZE_INLINE void quantize_power8(OIT_INOUT float b[8]) {
  const float o0 = b[0], o1 = b[2], o2 = b[4], o3 = b[6];
  const float e0 = b[1], e1 = b[3], e2 = b[5], e3 = b[7];
  b[0] = 3.48044635732474f * o0 - 27.5760737514826f * o1 + 55.1267384344761f * o2 -
         31.5311110403183f * o3;
  b[2] = 1.26797185782836f * o0 - 0.928755808743913f * o1 - 2.07520453231032f * o2 +
         1.23598848322588f * o3;
  b[4] = -2.1671560004294f * o0 + 6.17950199592966f * o1 - 0.276515571579297f * o2 -
         4.23583042392097f * o3;
  b[6] = 0.974332879165755f * o0 - 0.443426830933027f * o1 - 0.360491648368785f * o2 +
         0.310149466050223f * o3;
  b[1] = 0.280504133158527f * e0 - 0.757633844606942f * e1 + 0.392179589334688f * e2 -
         0.887531871812237f * e3;
  b[3] = -2.01362265883247f * e0 + 0.221551373038988f * e1 - 1.06107954265125f * e2 +
         2.83887201588367f * e3;
  b[5] = -7.31010494985321f * e0 + 13.9855979699139f * e1 - 0.114305766176437f * e2 -
         7.4361899359832f * e3;
  b[7] = -15.8954215629556f * e0 + 79.6186327084103f * e1 - 127.457278992502f * e2 +
         63.7349456687829f * e3;
}

OIT_QUANTIZE_INLINE void dequantize_power8(OIT_INOUT float b[8]) {
  const float o0 = b[0], o1 = b[2], o2 = b[4], o3 = b[6];
  const float e0 = b[1], e1 = b[3], e2 = b[5], e3 = b[7];
  b[0] = -0.00482399708502382f * o0 - 0.423201508674231f * o1 + 0.0348312382605129f * o2 +
         1.67179208266592f * o3;
  b[2] = -0.0233402218644408f * o0 - 0.832829097046478f * o1 + 0.0193406040499625f * o2 +
         1.21021509068975f * o3;
  b[4] = -0.010888537031885f * o0 - 0.926393772997063f * o1 - 0.11723394414779f * o2 +
         0.983723301818275f * o3;
  b[6] = -0.0308713357806732f * o0 - 0.937989172670245f * o1 - 0.218033377677099f * o2 +
         0.845991731322996f * o3;
  b[1] = -0.976220278891035f * e0 - 0.456139260269401f * e1 - 0.0504335521016742f * e2 +
         0.000838800390651085f * e3;
  b[3] = -1.04828341778299f * e0 - 0.229726640510149f * e1 + 0.0259608334616091f * e2 -
         0.00133632693205861f * e3;
  b[5] = -1.03115268628604f * e0 - 0.077844420809897f * e1 + 0.00443408851014257f * e2 -
         0.0103744938457406f * e3;
  b[7] = -0.996038443434636f * e0 + 0.0175438624416783f * e1 - 0.0361414253243963f * e2 -
         0.00317839994022725f * e3;
}

OIT_QUANTIZE_INLINE void offset_power8(OIT_INOUT float b[8], float sign) {
  b[0] += 0.5f * sign;
  b[2] += 0.5f * sign;
  b[4] += 0.5f * sign;
  b[6] += 0.5f * sign;
  b[1] += 0.972481993925964f * sign;
  b[3] += 1.0f * sign;
  b[5] += 0.999179192513328f * sign;
  b[7] += 0.991778293073131f * sign;
}

#ifdef __cplusplus
}  // namespace oit::shaderio
#endif
#undef OIT_INOUT
#undef OIT_QUANTIZE_INLINE

#endif  // OIT_MOMENT_QUANTIZE_H
