// Resources of FreePipe (Liu et al., I3D 2010): a fixed array of k slots per pixel and a
// per-pixel counter; set 1, shared by its build and resolve passes.
#ifndef OIT_FREEPIPE_GLSL
#define OIT_FREEPIPE_GLSL
#include "common/frame.glsl"

layout(constant_id = OIT_SPEC_ARRAY_K) const uint kSlots = 16u;
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_ARRAY_COUNTS, r32ui) uniform uimage2D counts;
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_ARRAY_SLOTS) buffer SlotBlock {
  FragmentSlot slots[];
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_ARRAY_COUNTERS) buffer CounterBlock {
  ArrayCounters counters;
};

#ifdef OIT_MSAA
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_ARRAY_COVERAGE) buffer CoverageBlock {
  uint coverage[];
};
layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_ARRAY_OPAQUE_DEPTH) uniform sampler2DMS opaque_depth;
#endif

uint first_slot(ivec2 pixel) { return (uint(pixel.y) * frame.extent.x + uint(pixel.x)) * kSlots; }
#endif
