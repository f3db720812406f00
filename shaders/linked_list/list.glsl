// Resources of the per-pixel linked list (set 1), shared by its build and resolve passes.
#ifndef OIT_LIST_GLSL
#define OIT_LIST_GLSL
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "common/interface.h"

layout(buffer_reference, std430, buffer_reference_align = 4) buffer NodeArray { ListNode v[]; };

layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_LIST_HEADS, r32ui) uniform uimage2D heads;
layout(std140, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_LIST_PARAMS) uniform ParamBlock {
  ListParams list;
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_LIST_COUNTERS) buffer CounterBlock {
  ListCounters counters;
};

ListNode load_node(uint n) { return NodeArray(list.node_address).v[n]; }
void store_node(uint n, ListNode node) { NodeArray(list.node_address).v[n] = node; }
#endif
