// The linked list's multisampled resolve: common/msaa_resolve.glsl over the list, whose node
// keeps its coverage in the top bits of `next` (24-bit node indices).
#include "common/msaa_resolve.glsl"
#include "linked_list/list.glsl"

layout(constant_id = OIT_SPEC_RESOLVE_ARRAY) const uint kArraySize = 64u;
layout(location = 0) out vec4 out_color;

void main() {
  const uint head = imageLoad(heads, ivec2(gl_FragCoord.xy)).r & kNodeIndexEnd;
  OIT_ACC_TYPE acc;
  uint dropped;
  OIT_RESOLVE(n, head, n != kNodeIndexEnd,
              make_key(load_node(n).depth, load_node(n).color,
                       key_id(load_node(n).next >> kNodeIndexBits, n)),
              load_node(n).next & kNodeIndexEnd, kArraySize, acc, dropped)
  if (dropped > 0u && msaa_tallies()) atomicAdd(counters.resolve_overflow, dropped);
  out_color = msaa_result(acc);
}
