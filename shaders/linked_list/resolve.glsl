// Resolve pass: walk the pixel's list, keep its fragments sorted nearest first, composite front
// to back. Blending (ONE, ONE_MINUS_SRC_ALPHA) lays the result over the opaque color.
// Multisampled (OIT_MSAA: resolve_sample, resolve_pixel): common/msaa_resolve.glsl, each node's
// coverage read from the top bits of its `next` (24-bit node indices).
#ifdef OIT_MSAA
#include "common/msaa_resolve.glsl"
#else
#include "common/oit.glsl"
#endif
#include "common/register_sort.glsl"
#include "linked_list/list.glsl"
#ifdef OIT_TAIL
#include "common/tail.glsl"  // tail=1: what the build could not store, behind the list
#endif

// Most fragments composited per pixel (the array_size knob); 0: all of them (the reference).
layout(constant_id = OIT_SPEC_RESOLVE_ARRAY) const uint kArraySize = 64u;
layout(location = 0) out vec4 out_color;

#ifdef OIT_MSAA
const uint kEnd = kNodeIndexEnd;
uint stored_next(uint n) { return load_node(n).next & kNodeIndexEnd; }
uint id_of(uint n) { return key_id(load_node(n).next >> kNodeIndexBits, n); }
#else
const uint kEnd = kListEnd;
uint stored_next(uint n) { return load_node(n).next; }
uint id_of(uint n) { return n; }
#endif
// A node that points at itself ends the walk. No list has one, but on llvmpipe some lanes of a
// SIMD group run the loop with loads that read zeros (lanes no pixel of the pass needs, as far
// as we can tell): node 0 "points at" node 0, and each such lane walked to kMaxResolveWalk and
// restarted up to the cap. That was 95 ms of a 96 ms resolve at 64x64 (with a walk bound of 64
// instead of 4096 it fell to 5 ms), and 390 of the teapot's 420 ms at 1024x768.
uint next_of(uint n) {
  const uint next = stored_next(n);
  return next == n ? kEnd : next;
}

void main() {
  const uint head = imageLoad(heads, ivec2(gl_FragCoord.xy)).r & kEnd;
  OIT_ACC_TYPE acc;
  uint dropped, composited;
  OIT_RESOLVE_SORTED(n, head, n != kEnd, make_key(load_node(n).depth, load_node(n).color, id_of(n)),
                     next_of(n), kArraySize, acc, dropped, composited)
  if (dropped > 0u && oit_tallies()) atomicAdd(counters.resolve_overflow, dropped);
  // What reached the image: stored. Past the walk's bound a list's tail is never seen, so only
  // this count, not nodes minus overflow, says what was kept.
  OIT_TALLY(counters.composited, oit_tallies() ? composited : 0u)
#ifdef OIT_TAIL
  acc = with_tail(acc, ivec2(gl_FragCoord.xy));
#endif
  out_color = oit_output(acc);
}
