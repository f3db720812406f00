#version 460
#extension GL_GOOGLE_include_directive : require
// Depth complexity: counts the transparent fragments that survive the opaque depth test, per
// pixel. The exact numbers that sizing, drop counts and tests are checked against.
#include "common/interface.h"

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;  // unused; declared to match the scene vertex shader
layout(location = 1) in vec3 in_world;   // unused; declared to match the scene vertex shader
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_COMPLEXITY_COUNTS,
       r32ui) uniform uimage2D counts;

void main() { imageAtomicAdd(counts, ivec2(gl_FragCoord.xy), 1u); }
