// Moment-based OIT's 16-bit storage, shared by its passes: a pixel's words, each at
// layered_index(pixel, word) (a plane per word, so neighbouring fragments touch neighbouring
// words): word 0 the zeroth moment b0 as a 32-bit float, words 1..N/2 the normalized moments in
// the storage basis (quantize.h for power moments; (b + 1) / 2 for trigonometric ones), two
// UNORM16 a word. coherent: the critical section's writes reach the pixel's next fragment.
#include "common/frame.glsl"

layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_MOMENTS_PACKED) coherent buffer PackedBlock {
  uint packed_moments[];
};

float load_b0(ivec2 p) { return uintBitsToFloat(packed_moments[layered_index(p, 0u)]); }

#ifdef OIT_MOMENTS
#include "moment_based/quantize.h"

void load_packed(ivec2 p, out float q[OIT_MOMENTS]) {
  [[unroll]] for (uint i = 0u; i < OIT_MOMENTS / 2; ++i) {
    const vec2 v = unpackUnorm2x16(packed_moments[layered_index(p, 1u + i)]);
    q[2u * i] = v.x;
    q[2u * i + 1u] = v.y;
  }
}

void store_packed(ivec2 p, float b0, float q[OIT_MOMENTS]) {
  packed_moments[layered_index(p, 0u)] = floatBitsToUint(b0);
  [[unroll]] for (uint i = 0u; i < OIT_MOMENTS / 2; ++i) packed_moments[layered_index(p, 1u + i)] =
      packUnorm2x16(vec2(q[2u * i], q[2u * i + 1u]));
}

// Normalized moments into the storage basis, before the offset (linear: sums stay sums).
void to_storage_basis(inout float b[OIT_MOMENTS]) {
#ifdef OIT_TRIGONOMETRIC
  [[unroll]] for (int i = 0; i < OIT_MOMENTS; ++i) b[i] *= 0.5;
#elif OIT_MOMENTS == 4
  quantize_power4(b);
#elif OIT_MOMENTS == 6
  quantize_power6(b);
#else
  quantize_power8(b);
#endif
}

void from_storage_basis(inout float b[OIT_MOMENTS]) {
#ifdef OIT_TRIGONOMETRIC
  [[unroll]] for (int i = 0; i < OIT_MOMENTS; ++i) b[i] *= 2.0;
#elif OIT_MOMENTS == 4
  dequantize_power4(b);
#elif OIT_MOMENTS == 6
  dequantize_power6(b);
#else
  dequantize_power8(b);
#endif
}

// sign 1: into [0, 1] for UNORM16; -1: back.
void storage_offset(inout float b[OIT_MOMENTS], float sign) {
#ifdef OIT_TRIGONOMETRIC
  [[unroll]] for (int i = 0; i < OIT_MOMENTS; ++i) b[i] += 0.5 * sign;
#elif OIT_MOMENTS == 4
  offset_power4(b, sign);
#elif OIT_MOMENTS == 6
  offset_power6(b, sign);
#else
  offset_power8(b, sign);
#endif
}
#endif
