#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
// Unsorted blending: fixed-function "over" in draw order. Not order-independent; the
// speed-of-light baseline every technique's time is compared with. Early fragment tests: every
// invocation is a fragment in front of the opaque depth, and is counted as composited
// (OIT_TALLY: one atomic per subgroup; SPIR-V 1.5 for its gl_HelperInvocation).
#include "common/oit.glsl"
#include "common/shading.glsl"

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out vec4 out_color;
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_BLEND_COUNTERS) buffer CounterBlock {
  BlendCounters counters;
};

void main() {
  out_color = shade(in_normal, in_world);
  OIT_TALLY(counters.composited, 1u)
}
