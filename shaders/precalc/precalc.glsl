// Resources of precalc (set 1), shared by its scan, fill and resolve passes.
#ifndef OIT_PRECALC_GLSL
#define OIT_PRECALC_GLSL
#include "common/frame.glsl"

layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_PRECALC_COUNTS,
       r32ui) uniform uimage2D counts;
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_PRECALC_OFFSETS) buffer OffsetBlock {
  uint offsets[];
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_PRECALC_BLOCKS) buffer BlockBlock {
  uint blocks[];
};
layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_PRECALC_FRAGMENTS) buffer FragmentBlock {
  FragmentSlot fragments[];
};
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_PRECALC_FILL, r32ui) uniform uimage2D fill;
layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_PRECALC_COUNTERS) buffer CounterBlock {
  PrecalcCounters counters;
};

#ifdef OIT_MSAA
layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_PRECALC_COVERAGE) buffer CoverageBlock {
  uint coverage[];
};
layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_PRECALC_OPAQUE_DEPTH) uniform sampler2DMS opaque_depth;
#endif

uint pixel_index(ivec2 p) { return uint(p.y) * frame.extent.x + uint(p.x); }
ivec2 pixel_of(uint i) { return ivec2(i % frame.extent.x, i / frame.extent.x); }
#endif
