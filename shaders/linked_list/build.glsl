// Build pass of the talk's per-pixel linked list: every transparent fragment that survives the
// opaque depth test takes a node from one global counter and pushes itself onto its pixel's list.
// Included by build.frag.glsl (one atomic per fragment) and build_aggregated.frag.glsl (one
// atomic per subgroup, OIT_AGGREGATED_COUNTER).
#include "common/shading.glsl"
#include "linked_list/list.glsl"

// The opaque depth test runs before this shader, so hidden fragments never take a node.
layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;

#ifdef OIT_AGGREGATED_COUNTER
// The Vulkan counterpart of the DX11 append counter: the subgroup's fragments take their nodes
// with one atomic add by an elected lane, and each adds its rank among the active lanes.
// gl_HelperInvocation would keep helper lanes out, but llvmpipe 22.3 crashes compiling it; this
// build shader takes no derivatives, and tests check that exactly the frame's fragments took
// nodes (a helper lane in the ballot would inflate the count; the capacity check keeps writes
// in bounds either way).
uint take_node() {
  const uvec4 ballot = subgroupBallot(true);
  uint base = 0u;
  if (subgroupElect()) base = atomicAdd(counters.allocated, subgroupBallotBitCount(ballot));
  return subgroupBroadcastFirst(base) + subgroupBallotExclusiveBitCount(ballot);
}
#else
// One atomic per fragment on the global counter, as in the talk.
uint take_node() {
  return atomicAdd(counters.allocated, 1u);
}
#endif

void main() {
  const uint node = take_node();
  // The talk's FRAGMENT_LIST_NULL check: past the capacity the fragment is dropped. The drop is
  // counted after the frame as allocated - capacity, so no second atomic is needed here.
  if (node >= list.capacity) {
    return;
  }
  const uint color = packUnorm4x8(shade(in_normal));
  // Note that this is thread-safe: the order in which invocations reach this exchange decides
  // the order of the list; the resolve sorts, so the image does not depend on it.
  const uint next = imageAtomicExchange(heads, ivec2(gl_FragCoord.xy), node);
  store_node(node, ListNode(color, floatBitsToUint(gl_FragCoord.z), next));
}
