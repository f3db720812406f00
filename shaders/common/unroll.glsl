// Loops unrolled by the preprocessor. llvmpipe (Mesa 22.3) leaves [[unroll]] loops as loops:
// an array indexed by their counter lives in memory rather than registers, and every iteration
// counts against the loop limit it shares across all loops of an invocation (65535), past which
// it leaves the loop without a word. OIT_REPn(M, A, B, C, D) expands to M(i, A, B, C, D) for the
// constants i = 0 .. n-1, so indices fold and no loop is left.
#ifndef OIT_UNROLL_GLSL
#define OIT_UNROLL_GLSL

#define OIT_REP4_AT_(M, O, A, B, C, D) \
  M((O) + 0u, A, B, C, D) M((O) + 1u, A, B, C, D) M((O) + 2u, A, B, C, D) M((O) + 3u, A, B, C, D)
#define OIT_REP8_AT_(M, O, A, B, C, D) \
  OIT_REP4_AT_(M, O, A, B, C, D) OIT_REP4_AT_(M, (O) + 4u, A, B, C, D)
#define OIT_REP16_AT_(M, O, A, B, C, D) \
  OIT_REP8_AT_(M, O, A, B, C, D) OIT_REP8_AT_(M, (O) + 8u, A, B, C, D)
#define OIT_REP8(M, A, B, C, D) OIT_REP8_AT_(M, 0u, A, B, C, D)
#define OIT_REP16(M, A, B, C, D) OIT_REP16_AT_(M, 0u, A, B, C, D)

#endif
