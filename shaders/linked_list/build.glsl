// Build pass of the talk's per-pixel linked list: every transparent fragment that survives the
// opaque depth test takes a node from one global counter and pushes itself onto its pixel's list.
// Its stages are variants (variants.txt): build.frag (one atomic per fragment) and
// build_aggregated.frag (one atomic per subgroup, OIT_AGGREGATED_COUNTER), each also _ms, _tail.
#include "common/shading.glsl"
#include "linked_list/list.glsl"
#ifdef OIT_TAIL
#define OIT_TAIL_BUILD
#include "common/oit.glsl"
#include "common/tail.glsl"
#endif

// The opaque depth test runs before this shader, so hidden fragments never take a node.
// Multisampled (OIT_MSAA), there is no depth attachment: the shader tests each sample itself
// and stores the coverage mask of those in front in the top bits of the node's `next`.
layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
#ifdef OIT_MSAA
#include "common/msaa.glsl"
layout(constant_id = OIT_SPEC_SAMPLES) const uint kSamples = 4u;
layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_LIST_OPAQUE_DEPTH) uniform sampler2DMS opaque_depth;
#endif

#ifdef OIT_AGGREGATED_COUNTER
// The Vulkan counterpart of the DX11 append counter: the subgroup's fragments take their nodes
// with one atomic add by an elected lane, and each adds its rank among the voting lanes.
// Helper invocations stay out of the vote: on NVIDIA they are active in subgroup operations,
// and a helper elected to do the add would get nothing back (its atomics have no effect),
// handing duplicate nodes to the others and so cycles to the lists.
uint take_node() {
  const bool real = !gl_HelperInvocation;
  const uvec4 voters = subgroupBallot(real);
  const uint leader = subgroupBallotFindLSB(voters);
  const uint mine = gl_SubgroupInvocationID == leader
                        ? atomicAdd(counters.allocated, subgroupBallotBitCount(voters))
                        : 0u;
  // Only the (real) leader holds a base; the others hold 0, so the maximum is the base.
  const uint base = subgroupMax(mine);
  return base + subgroupBallotExclusiveBitCount(voters);
}
#else
// One atomic per fragment on the global counter, as in the talk.
uint take_node() { return atomicAdd(counters.allocated, 1u); }
#endif

void main() {
#ifdef OIT_MSAA
  const uint coverage = msaa_coverage(opaque_depth, kSamples);
  if (coverage == 0u) return;  // every sample hidden: no node
#endif
  const uint node = take_node();
#ifdef OIT_TAIL
  // tail=1: past the capacity the fragment goes to the tail (its color as a node would hold it),
  // counted there.
  const uint color = packUnorm4x8(shade(in_normal, in_world));
  const bool fits = node < list.capacity;
  tail_blend(fits ? vec4(0.0) : unpackUnorm4x8(color));
  OIT_TALLY(counters.tail_blended, fits ? 0u : 1u)
  if (!fits) return;
#else
  // The talk's FRAGMENT_LIST_NULL check: past the capacity the fragment is dropped. The drop is
  // counted after the frame as allocated - capacity, so no second atomic is needed here.
  if (node >= list.capacity) {
    return;
  }
  const uint color = packUnorm4x8(shade(in_normal, in_world));
#endif
  // Note that this is thread-safe: the order in which invocations reach this exchange decides
  // the order of the list; the resolve sorts, so the image does not depend on it.
  const uint next = imageAtomicExchange(heads, ivec2(gl_FragCoord.xy), node);
#ifdef OIT_MSAA
  store_node(node, ListNode(color, floatBitsToUint(gl_FragCoord.z),
                            (coverage << kNodeIndexBits) | (next & kNodeIndexEnd)));
#else
  store_node(node, ListNode(color, floatBitsToUint(gl_FragCoord.z), next));
#endif
}
