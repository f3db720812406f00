#version 460
#extension GL_GOOGLE_include_directive : require
// Unsorted blending: fixed-function "over" in draw order. Not order-independent; the
// speed-of-light baseline every technique's time is compared with.
#include "common/shading.glsl"

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out vec4 out_color;

void main() { out_color = shade(in_normal, in_world); }
