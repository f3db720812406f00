// Multi-layer alpha blending's bindings, shared by its blend and resolve passes.
#include "common/frame.glsl"

// coherent: a critical section's writes reach the next fragment of the pixel, not a stale cache
// line.
layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_MLAB_LAYERS) coherent buffer LayerBlock {
  uvec2 layers[];
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_MLAB_COUNTERS) buffer CounterBlock {
  MlabCounters counters;
};
layout(constant_id = OIT_SPEC_MLAB_LAYERS) const uint kLayers = 4;
const uint kEmpty = 0xFFFFFFFFu;
