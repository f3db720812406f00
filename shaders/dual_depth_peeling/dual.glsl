// Resources of dual depth peeling (set 1).
#ifndef OIT_DUAL_GLSL
#define OIT_DUAL_GLSL
#include "common/interface.h"

layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_DUAL_OPAQUE_DEPTH) uniform sampler2D opaque_depth;
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_DUAL_MINMAX) uniform sampler2D minmax;
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_DUAL_FRONT) uniform sampler2D front;
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_DUAL_BACK) uniform sampler2D back;
layout(std140, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_DUAL_PARAMS) uniform ParamBlock {
  PeelParams params;
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_DUAL_COUNTERS) buffer CounterBlock {
  PeelCounters counters;
};
// Per pixel, how many fragments of the current pass arrived at its nearest depth (2p) and at its
// farthest (2p + 1), tagged by pass so that no pass needs a clear: see count_tie in peel.frag.
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_DUAL_TIES) buffer TieBlock {
  uint ties[];
};
#endif
