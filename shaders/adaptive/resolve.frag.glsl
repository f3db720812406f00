#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
// Adaptive transparency, second pass: each fragment's color weighted by the visibility just in
// front of it (the transmittance of the last node nearer than its depth), added into the light.
#include "adaptive/adaptive.glsl"
#include "common/oit.glsl"
#include "common/shading.glsl"

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out vec4 out_light;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  const uint z = floatBitsToUint(gl_FragCoord.z);
  float visibility = 1.0;
  for (uint i = 0u; i < kNodes; ++i) {
    const uvec2 node = nodes[layered_index(pixel, i)];
    if (node.x >= z) break;  // at or behind the fragment (empty nodes too)
    visibility = uintBitsToFloat(node.y);
  }
  out_light = shade(in_normal, in_world) * visibility;
  OIT_TALLY(counters.composited, 1u)
}
