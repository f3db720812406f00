// The grid's storage: a head per cell and the node pool, as the build and the rays use them.
#ifndef OIT_GRID_GLSL
#define OIT_GRID_GLSL
#include "shadowing/shadow.glsl"

layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_SHADOW_TRIANGLES) readonly buffer TriangleBlock {
  vec4 corners[];  // three per blocker triangle
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_SHADOW_HEADS) buffer HeadBlock {
  uint heads[];  // per cell: its first node, kListEnd when empty
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_SHADOW_NODES) buffer NodeBlock {
  GridNode nodes[];
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_SHADOW_COUNTERS) buffer CounterBlock {
  ShadowCounters counters;
};

uint grid_cell(uvec3 c) { return (c.z * params.grid_dims.y + c.y) * params.grid_dims.x + c.x; }
#endif
