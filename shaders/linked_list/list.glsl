// Resources of the per-pixel linked list (set 1), shared by its build and resolve passes.
#ifndef OIT_LIST_GLSL
#define OIT_LIST_GLSL
#include "common/interface.h"

layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_LIST_HEADS, r32ui) uniform uimage2D heads;
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_LIST_NODES) buffer NodeBlock {
  ListNode nodes[];
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_LIST_COUNTERS) buffer CounterBlock {
  ListCounters counters;
};
#endif
