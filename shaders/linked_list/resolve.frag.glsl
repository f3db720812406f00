#version 460
#extension GL_GOOGLE_include_directive : require
// Resolve pass: walk the pixel's list, keep its fragments sorted nearest first, composite front
// to back. Blending (ONE, ONE_MINUS_SRC_ALPHA) lays the result over the opaque color.
#include "common/oit.glsl"
#include "linked_list/list.glsl"

// Most fragments composited per pixel (the array_size knob); 0: all of them (the reference).
layout(constant_id = OIT_SPEC_RESOLVE_ARRAY) const uint kArraySize = 64u;
layout(location = 0) out vec4 out_color;

void main() {
  const uint head = imageLoad(heads, ivec2(gl_FragCoord.xy)).r;
  vec4 acc;
  uint dropped;
  OIT_RESOLVE(n, head, n != kListEnd, make_key(load_node(n).depth, load_node(n).color, n),
              load_node(n).next, kArraySize, acc, dropped)
  if (dropped > 0u) atomicAdd(counters.resolve_overflow, dropped);
  out_color = acc;
}
