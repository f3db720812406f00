// The resolve's sort, chosen by the `sort` knob (OIT_SPEC_RESOLVE_SORT) for every array and list
// technique: OIT_RESOLVE_SORTED takes OIT_RESOLVE's arguments. The constants fold, so each
// pipeline holds one form.
//   0 network: OIT_RESOLVE, the chunked insertion network (common/oit.glsl).
//   1 register: count the pixel's fragments, load them into registers (8, 16, 32 or 64: the
//     smallest tier that holds them) and sort them once with a bitonic network; deeper pixels
//     take the network.
//   2 binned (techniques/resolve_pass.hpp): a classifying pass (OIT_CLASSIFY) writes each
//     pixel's bin as its depth, then one pass per bin (kResolveBin, 1-4: the tier of 8 << (bin
//     - 1) registers; 5: the network), depth-tested EQUAL, shades only that bin's pixels.
// Why binned: llvmpipe runs a SIMD group through every branch of a shader under a mask (a loop
// no lane enters costs its body once), so in one pass every pixel pays for every tier; pixels
// the depth test rejects are never shaded. Keys are compared by depth, then color: fragments
// equal in both composite alike in either order (their coverage too), so no id is needed.
#ifndef OIT_REGISTER_SORT_GLSL
#define OIT_REGISTER_SORT_GLSL
#include "common/oit.glsl"

layout(constant_id = OIT_SPEC_RESOLVE_SORT) const uint kResolveSort = 0u;
layout(constant_id = OIT_SPEC_RESOLVE_BIN) const uint kResolveBin = 0u;
#ifndef OIT_CLASSIFY
// The bins' depth test must reject before the shader runs, its atomics notwithstanding.
layout(early_fragment_tests) in;
#endif

bool sort_less(uvec3 a, uvec3 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// Sorts K[0..N) ascending, N = 2^LOG: every loop has constant bounds, so it unrolls into
// compare-and-swaps on registers (no private-array indexing survives).
#define OIT_BITONIC(K, N, LOG)                                              \
  [[unroll]] for (uint p_ = 0u; p_ < (LOG); ++p_) {                         \
    [[unroll]] for (uint q_ = 0u; q_ < (LOG); ++q_) {                       \
      if (q_ <= p_) {                                                       \
        const uint block_ = 2u << p_, span_ = 1u << (p_ - q_);              \
        [[unroll]] for (uint i_ = 0u; i_ < (N); ++i_) {                     \
          const uint l_ = i_ ^ span_;                                       \
          if (l_ > i_) {                                                    \
            const uvec3 a_ = K[i_], b_ = K[l_];                             \
            const bool up_ = (i_ & block_) == 0u;                           \
            const bool swap_ = up_ ? sort_less(b_, a_) : sort_less(a_, b_); \
            K[i_] = swap_ ? b_ : a_;                                        \
            K[l_] = swap_ ? a_ : b_;                                        \
          }                                                                 \
        }                                                                   \
      }                                                                     \
    }                                                                       \
  }

// One tier, for a pixel of COUNT <= N fragments: walk them into N registers, sort, composite the
// nearest TAKE.
#define OIT_SORT_TIER(N, LOG, CURSOR, FIRST, KEY, NEXT, COUNT, TAKE, ACC) \
  {                                                                       \
    uvec3 keys_[N];                                                       \
    uint CURSOR = (FIRST);                                                \
    [[unroll]] for (uint i_ = 0u; i_ < (N); ++i_) {                       \
      keys_[i_] = kKeyMax;                                                \
      if (i_ < (COUNT)) {                                                 \
        keys_[i_] = (KEY);                                                \
        CURSOR = (NEXT);                                                  \
      }                                                                   \
    }                                                                     \
    OIT_BITONIC(keys_, N, LOG)                                            \
    [[unroll]] for (uint i_ = 0u; i_ < (N); ++i_) {                       \
      if (i_ < (TAKE)) OIT_COMPOSITE(ACC, keys_[i_]);                     \
    }                                                                     \
  }
#define OIT_SORT_TIER_IF(N, LOG, LOW, CURSOR, FIRST, KEY, NEXT, COUNT, TAKE, ACC)       \
  if (kResolveSort == 1u ? (COUNT) > (LOW) && (COUNT) <= (N) : kResolveBin == LOG - 2u) \
  OIT_SORT_TIER(N, LOG, CURSOR, FIRST, KEY, NEXT, COUNT, TAKE, ACC)

// The pixel's fragment count, walked (bounded by kMaxResolveWalk).
#define OIT_COUNT_WALK(CURSOR, FIRST, VALID, NEXT, COUNT) \
  {                                                       \
    uint CURSOR = (FIRST);                                \
    while ((VALID) && COUNT < kMaxResolveWalk) {          \
      ++COUNT;                                            \
      CURSOR = (NEXT);                                    \
    }                                                     \
  }

// The bin of a pixel of COUNT fragments (0: none, never shaded), and its depth.
uint resolve_bin(uint count) {
  return count == 0u    ? 0u
         : count <= 8u  ? 1u
         : count <= 16u ? 2u
         : count <= 32u ? 3u
         : count <= 64u ? 4u
                        : 5u;
}

#define OIT_RESOLVE_TIERS(CURSOR, FIRST, VALID, KEY, NEXT, LIMIT, ACC, DROPPED, COMPOSITED) \
  {                                                                                         \
    uint count_ = 0u;                                                                       \
    OIT_COUNT_WALK(CURSOR, FIRST, VALID, NEXT, count_)                                      \
    if (kResolveSort == 1u ? count_ > 64u : kResolveBin == 5u) {                            \
      OIT_RESOLVE(CURSOR, FIRST, VALID, KEY, NEXT, LIMIT, ACC, DROPPED, COMPOSITED)         \
    } else {                                                                                \
      const uint limit_ = (LIMIT) == 0u ? kMaxResolveArray : min(LIMIT, kMaxResolveArray);  \
      const uint take_ = min(count_, limit_);                                               \
      OIT_ACC_TYPE acc_ = OIT_ACC_ZERO;                                                     \
      OIT_SORT_TIER_IF(8, 3, 0u, CURSOR, FIRST, KEY, NEXT, count_, take_, acc_)             \
      OIT_SORT_TIER_IF(16, 4, 8u, CURSOR, FIRST, KEY, NEXT, count_, take_, acc_)            \
      OIT_SORT_TIER_IF(32, 5, 16u, CURSOR, FIRST, KEY, NEXT, count_, take_, acc_)           \
      OIT_SORT_TIER_IF(64, 6, 32u, CURSOR, FIRST, KEY, NEXT, count_, take_, acc_)           \
      ACC = acc_;                                                                           \
      DROPPED = count_ - take_;                                                             \
      COMPOSITED = take_;                                                                   \
    }                                                                                       \
  }

#ifdef OIT_CLASSIFY
// The classifying pass: the bin as depth; nothing composited, nothing counted.
#define OIT_RESOLVE_SORTED(CURSOR, FIRST, VALID, KEY, NEXT, LIMIT, ACC, DROPPED, COMPOSITED) \
  {                                                                                          \
    uint count_ = 0u;                                                                        \
    OIT_COUNT_WALK(CURSOR, FIRST, VALID, NEXT, count_)                                       \
    if (count_ == 0u) discard;                                                               \
    gl_FragDepth = float(resolve_bin(count_)) * kResolveBinDepth;                            \
    ACC = OIT_ACC_ZERO;                                                                      \
    DROPPED = 0u;                                                                            \
    COMPOSITED = 0u;                                                                         \
  }
#else
#define OIT_RESOLVE_SORTED(CURSOR, FIRST, VALID, KEY, NEXT, LIMIT, ACC, DROPPED, COMPOSITED) \
  if (kResolveSort >= 1u) {                                                                  \
    OIT_RESOLVE_TIERS(CURSOR, FIRST, VALID, KEY, NEXT, LIMIT, ACC, DROPPED, COMPOSITED)      \
  } else {                                                                                   \
    OIT_RESOLVE(CURSOR, FIRST, VALID, KEY, NEXT, LIMIT, ACC, DROPPED, COMPOSITED)            \
  }
#endif
#endif
