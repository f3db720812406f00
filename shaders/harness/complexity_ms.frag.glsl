#version 460
#extension GL_GOOGLE_include_directive : require
// Depth complexity at N samples: a fragment counts when any of its samples is covered and in
// front of the opaque depth, by the same test the multisampled captures use (common/msaa.glsl).
#include "common/frame.glsl"
#include "common/interface.h"
#include "common/msaa.glsl"

layout(location = 0) in vec3 in_normal;  // unused; declared to match the scene vertex shader
layout(location = 1) in vec3 in_world;   // unused; declared to match the scene vertex shader
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_COMPLEXITY_COUNTS,
       r32ui) uniform uimage2D counts;
layout(set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_COMPLEXITY_DEPTH) uniform sampler2DMS opaque_depth;

void main() {
  if (msaa_coverage(opaque_depth, frame.extent.z) != 0u)
    imageAtomicAdd(counts, ivec2(gl_FragCoord.xy), 1u);
}
