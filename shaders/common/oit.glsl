// Fragment keys, the per-pixel sort and the front-to-back composite, shared by every technique
// that resolves a pixel's fragments in a fragment or compute shader.
#ifndef OIT_OIT_GLSL
#define OIT_OIT_GLSL
#extension GL_EXT_control_flow_attributes : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "common/interface.h"
#include "common/unroll.glsl"

// Adds N (one value per invocation) to the uint COUNTER with one atomic add per subgroup: what
// a resolve observed, tallied without an atomic per pixel. Helper invocations add nothing and
// are never the lane that adds (on NVIDIA they take part in subgroup operations, and their
// atomics have no effect). A shader using it asks for SPIR-V 1.5 ("// oit-spirv: 1.5"):
// llvmpipe (Mesa 22.3) cannot compile 1.6's volatile gl_HelperInvocation.
#define OIT_TALLY(COUNTER, N)                                                            \
  {                                                                                      \
    const bool real_ = !gl_HelperInvocation;                                             \
    const uint sum_ = subgroupAdd(real_ ? (N) : 0u);                                     \
    const uvec4 voters_ = subgroupBallot(real_);                                         \
    if (real_ && gl_SubgroupInvocationID == subgroupBallotFindLSB(voters_) && sum_ > 0u) \
      atomicAdd(COUNTER, sum_);                                                          \
  }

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
// OIT_RESOLVE walks a pixel's fragments through a cursor and composites them nearest first:
//   OIT_RESOLVE(n, head, n != kListEnd, make_key(nodes[n].depth, nodes[n].color, n),
//               nodes[n].next, limit, acc, dropped, composited)
// declares cursor n = FIRST, offers KEY while VALID holds, advancing with n = NEXT. A chunk keeps
// the kResolveChunk nearest fragments behind everything composited so far; when the walk ends,
// the chunk is composited, and if fragments were left behind the walk restarts for the next
// chunk. LIMIT caps the fragments composited (0: all); DROPPED gets those the walk saw and left
// out, COMPOSITED those composited: what the technique reports as stored (OIT_TALLY).
//
// The shape is chosen for llvmpipe: insertion is a branch-free compare-and-select network,
// unrolled by the preprocessor (common/unroll.glsl) so the chunk lives in registers; a chunk
// loop around the walk loop skipped later chunks in whole 8-lane groups. So there is one loop,
// the walk, and nothing inside it loops. A walk longer than kMaxResolveWalk ends the resolve
// (the rest is dropped), so no list hangs it. On llvmpipe every step of the walk, over every
// chunk, counts against its 65535 loop iterations an invocation: a pixel of d fragments takes
// about d * d / kResolveChunk, so past about 1000 fragments the driver ends the walk early
// (counted as dropped, like any fragment the resolve did not composite).
const uvec3 kKeyMax = uvec3(0xFFFFFFFFu);

// The chunk's steps, for kResolveChunk == 16 (interface.h checks it). The insert's clamped index
// only keeps glslang from rejecting CHUNK[-1] in the branch that never runs (at_ == 0).
#define OIT_CHUNK_CLEAR_(I, CHUNK, u0, u1, u2) CHUNK[I] = kKeyMax;
#define OIT_CHUNK_INSERT_(I, CHUNK, KEY, u1, u2)                                           \
  {                                                                                        \
    const uint at_ = kResolveChunk - 1u - (I); /* from the back, so each key moves once */ \
    if (at_ > 0u) {                                                                        \
      const uvec3 lo_ = CHUNK[at_ > 0u ? at_ - 1u : 0u], hi_ = CHUNK[at_];                 \
      CHUNK[at_] = key_less(KEY, lo_) ? lo_ : (key_less(KEY, hi_) ? KEY : hi_);            \
    }                                                                                      \
  }
#define OIT_CHUNK_TAKE_(I, CHUNK, TAKE, ACC, AFTER) \
  if ((I) < (TAKE)) {                               \
    OIT_COMPOSITE(ACC, CHUNK[I]);                   \
    AFTER = CHUNK[I];                               \
  }

// What a chunk's fragment does to the accumulation, and its type: by default one premultiplied
// color composited under the rest. Multisampled resolves define these before including this file
// (linked_list/resolve_ms.glsl: per-sample coverage).
// oit_output turns the accumulation into the pass's output; oit_tallies says whether this
// invocation counts the pixel's fragments (multisampled: one of several per pixel).
#ifndef OIT_COMPOSITE
#define OIT_ACC_TYPE vec4
#define OIT_ACC_ZERO vec4(0.0)
#define OIT_COMPOSITE(ACC, KEY) ACC = composite_front_to_back(ACC, unpackUnorm4x8((KEY).y))
vec4 oit_output(vec4 acc) { return acc; }
#ifdef OIT_CLASSIFY
bool oit_tallies() { return false; }  // sort=binned's classifying pass counts nothing
#else
bool oit_tallies() { return true; }
#endif
#endif

#define OIT_RESOLVE(CURSOR, FIRST, VALID, KEY, NEXT, LIMIT, ACC, DROPPED, COMPOSITED)       \
  {                                                                                         \
    const uint limit_ = (LIMIT) == 0u ? kMaxResolveArray : min(LIMIT, kMaxResolveArray);    \
    uvec3 chunk_[kResolveChunk];                                                            \
    OIT_REP16(OIT_CHUNK_CLEAR_, chunk_, 0, 0, 0)                                            \
    uvec3 after_ = uvec3(0u);                                                               \
    bool started_ = false;                                                                  \
    uint seen_ = 0u, done_ = 0u, count_ = 0u, steps_ = 0u;                                  \
    OIT_ACC_TYPE acc_ = OIT_ACC_ZERO;                                                       \
    uint CURSOR = (FIRST);                                                                  \
    for (;;) {                                                                              \
      if ((VALID) && steps_ < kMaxResolveWalk) {                                            \
        ++steps_;                                                                           \
        const uvec3 key_ = (KEY);                                                           \
        seen_ += started_ ? 0u : 1u;                                                        \
        if (!started_ || key_less(after_, key_)) {                                          \
          ++count_;                                                                         \
          OIT_REP16(OIT_CHUNK_INSERT_, chunk_, key_, 0, 0)                                  \
          if (key_less(key_, chunk_[0])) chunk_[0] = key_;                                  \
        }                                                                                   \
        CURSOR = (NEXT);                                                                    \
      } else {                                                                              \
        const uint take_ = min(min(count_, kResolveChunk), limit_ - done_);                 \
        OIT_REP16(OIT_CHUNK_TAKE_, chunk_, take_, acc_, after_)                             \
        started_ = true;                                                                    \
        done_ += take_;                                                                     \
        /* Fragments behind this chunk were offered past its capacity: walk again. */       \
        if (count_ <= kResolveChunk || done_ >= limit_ || steps_ >= kMaxResolveWalk) break; \
        count_ = 0u;                                                                        \
        steps_ = 0u;                                                                        \
        OIT_REP16(OIT_CHUNK_CLEAR_, chunk_, 0, 0, 0)                                        \
        CURSOR = (FIRST);                                                                   \
      }                                                                                     \
    }                                                                                       \
    ACC = acc_;                                                                             \
    DROPPED = seen_ - done_;                                                                \
    COMPOSITED = done_;                                                                     \
  }
#endif
