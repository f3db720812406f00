// Fragment keys, the per-pixel sort and the front-to-back composite, shared by every technique
// that resolves a pixel's fragments in a fragment or compute shader.
#ifndef OIT_OIT_GLSL
#define OIT_OIT_GLSL
#extension GL_EXT_control_flow_attributes : require
#include "common/interface.h"

// A fragment as resolves order it: x = depth bits, y = packed premultiplied RGBA8, z = a unique
// id (node or slot index). Depths are in [0, 1], so their float bits order as unsigned integers
// do. Equal depths order by color, so the image does not depend on arrival order; the id only
// separates identical fragments, whose order cannot change the image.
uvec3 make_key(uint depth_bits, uint color, uint id) { return uvec3(depth_bits, color, id); }

bool key_less(uvec3 a, uvec3 b) {
  return a.x < b.x || (a.x == b.x && (a.y < b.y || (a.y == b.y && a.z < b.z)));
}

// Front-to-back "over" of premultiplied colors: acc += (1 - acc.a) * c.
vec4 composite_front_to_back(vec4 acc, vec4 premultiplied) {
  return acc + (1.0 - acc.a) * premultiplied;
}

// ---- Chunked resolve ------------------------------------------------------------------------
// A resolve walks its pixel's fragments once per chunk, offering each with OIT_OFFER; the chunk
// keeps the kResolveChunk nearest fragments behind everything composited so far, sorted.
// Usage:
//   OIT_RESOLVE_BEGIN(limit)        // most fragments to composite; 0: all
//     for (...each fragment...) OIT_OFFER(make_key(depth, color, id))
//   OIT_RESOLVE_END(acc, dropped)   // composite, and fragments left out
// Insertion is a branch-free compare-and-select network over a chunk padded with kKeyMax,
// unrolled so every index is constant and the chunk lives in registers. On llvmpipe, loops that
// write a private array at data-dependent indices ran 10-40x slower, and a gather-then-sort
// form gave wrong images along intersection lines. Macros, not functions: GLSL copies arrays.
const uvec3 kKeyMax = uvec3(0xFFFFFFFFu);

#define OIT_RESOLVE_BEGIN(LIMIT)                                              \
  {                                                                           \
    const uint limit_ = (LIMIT) == 0u ? 0xFFFFFFFFu : (LIMIT);                \
    uvec3 chunk_[kResolveChunk];                                              \
    uvec3 after_ = uvec3(0u);                                                 \
    bool started_ = false;                                                    \
    uint seen_ = 0u, done_ = 0u, count_, take_;                               \
    vec4 acc_ = vec4(0.0);                                                    \
    for (;;) {                                                                \
      count_ = 0u;                                                            \
      [[unroll]] for (uint i_ = 0u; i_ < kResolveChunk; ++i_) chunk_[i_] = kKeyMax;

#define OIT_OFFER(KEY)                                                        \
  {                                                                           \
    const uvec3 key_ = (KEY);                                                 \
    seen_ += started_ ? 0u : 1u;                                              \
    if (!started_ || key_less(after_, key_)) {                                \
      ++count_;                                                               \
      [[unroll]] for (uint i_ = kResolveChunk - 1u; i_ > 0u; --i_) {          \
        const uvec3 lo_ = chunk_[i_ - 1u], hi_ = chunk_[i_];                  \
        chunk_[i_] = key_less(key_, lo_) ? lo_ : (key_less(key_, hi_) ? key_ : hi_); \
      }                                                                       \
      if (key_less(key_, chunk_[0])) chunk_[0] = key_;                        \
    }                                                                         \
  }

#define OIT_RESOLVE_END(ACC, DROPPED)                                         \
      take_ = min(min(count_, kResolveChunk), limit_ - done_);                \
      for (uint i_ = 0u; i_ < take_; ++i_)                                    \
        acc_ = composite_front_to_back(acc_, unpackUnorm4x8(chunk_[i_].y));   \
      if (take_ > 0u) after_ = chunk_[take_ - 1u];                            \
      started_ = true;                                                        \
      done_ += take_;                                                         \
      /* More behind this chunk: fragments offered past its capacity. */      \
      if (count_ <= kResolveChunk || done_ >= limit_) break;                  \
    }                                                                         \
    ACC = acc_;                                                               \
    DROPPED = seen_ - done_;                                                  \
  }
#endif
