// Resources of the paged list (linked-list page=2|4|8; common/interface.h describes the
// layout), shared by its build and resolve passes.
#ifndef OIT_PAGED_GLSL
#define OIT_PAGED_GLSL
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
#include "common/frame.glsl"

layout(buffer_reference, std430, buffer_reference_align = 4) buffer SlotArray { FragmentSlot v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer HeaderArray { PageHeader v[]; };
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_PAGED_HEADS) buffer HeadBlock {
  uint64_t heads[];
};
layout(std140, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_PAGED_PARAMS) uniform ParamBlock {
  PagedParams paged;
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_PAGED_COUNTERS) buffer CounterBlock {
  PagedCounters counters;
};
layout(constant_id = OIT_SPEC_PAGE_SIZE) const uint kPage = 4u;

uint paged_pixel(ivec2 p) { return uint(p.y) * frame.extent.x + uint(p.x); }
FragmentSlot load_slot(uint n) { return SlotArray(paged.slot_address).v[n]; }
PageHeader load_header(uint page) { return HeaderArray(paged.header_address).v[page]; }
#endif
