#version 460
#extension GL_GOOGLE_include_directive : require
// PreCalc count at N samples: a fragment counts when any sample is covered and in front of the
// opaque depth (common/msaa.glsl), the same test the fill repeats.
#define OIT_MSAA
#include "common/msaa.glsl"
#include "precalc/precalc.glsl"

layout(location = 0) in vec3 in_normal;  // unused; declared to match the scene vertex shader
layout(location = 1) in vec3 in_world;   // unused; declared to match the scene vertex shader

void main() {
  if (msaa_coverage(opaque_depth, frame.extent.z) != 0u)
    imageAtomicAdd(counts, ivec2(gl_FragCoord.xy), 1u);
}
