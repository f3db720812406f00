#version 460
#extension GL_GOOGLE_include_directive : require
// Build pass of the talk's per-pixel linked list: every transparent fragment that survives the
// opaque depth test takes a node from one global counter and pushes itself onto its pixel's list.
#include "common/shading.glsl"
#include "linked_list/list.glsl"

// The opaque depth test runs before this shader, so hidden fragments never take a node.
layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;

// One atomic per fragment on the global counter, as in the talk.
uint take_node() {
  return atomicAdd(counters.allocated, 1u);
}

void main() {
  const uint node = take_node();
  // The talk's FRAGMENT_LIST_NULL check: past the capacity the fragment is dropped. The drop is
  // counted after the frame as allocated - capacity, so no second atomic is needed here.
  if (node >= uint(nodes.length())) {
    return;
  }
  const uint color = packUnorm4x8(shade(in_normal));
  // Note that this is thread-safe: the order in which invocations reach this exchange decides
  // the order of the list; the resolve sorts, so the image does not depend on it.
  const uint next = imageAtomicExchange(heads, ivec2(gl_FragCoord.xy), node);
  nodes[node] = ListNode(color, floatBitsToUint(gl_FragCoord.z), next);
}
