// The k-buffer's bindings, shared by its build and resolve.
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
#include "common/frame.glsl"

layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_KBUFFER_SLOTS) buffer SlotBlock {
  uint64_t slots[];
};
layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_KBUFFER_COUNTERS) buffer CounterBlock {
  KBufferCounters counters;
};
layout(constant_id = OIT_SPEC_KBUFFER_K) const uint kSlots = 8;

const uint64_t kEmpty = 0xFFFFFFFFFFFFFFFFul;
