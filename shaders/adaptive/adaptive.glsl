// Adaptive transparency's bindings, shared by its passes.
#include "common/frame.glsl"

// coherent: a critical section's writes reach the next fragment of the pixel, not a stale cache.
layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_ADAPTIVE_NODES) coherent buffer NodeBlock {
  uvec2 nodes[];
};
layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_ADAPTIVE_COUNTERS) buffer CounterBlock {
  AdaptiveCounters counters;
};
layout(constant_id = OIT_SPEC_ADAPTIVE_NODES) const uint kNodes = 8;
const uint kEmpty = 0xFFFFFFFFu;
