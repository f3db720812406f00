// Resources of depth peeling (set 1).
#ifndef OIT_PEELING_GLSL
#define OIT_PEELING_GLSL
#include "common/interface.h"

layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_PEEL_OPAQUE_DEPTH) uniform sampler2D opaque_depth;
layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_PEEL_PREVIOUS) uniform sampler2D previous_depth;
layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_PEEL_LAYER_COLOR) uniform sampler2D layer_color;
layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_PEEL_LAYER_DEPTH) uniform sampler2D layer_depth;
layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_PEEL_ACCUMULATION) uniform sampler2D accumulation;
layout(std140, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_PEEL_PARAMS) uniform ParamBlock {
  PeelParams params;
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_PEEL_COUNTERS) buffer CounterBlock {
  PeelCounters counters;
};
#endif
