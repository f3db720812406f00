#version 460
#extension GL_GOOGLE_include_directive : require
// The opaque pass, shared by every technique: shaded opaque geometry with depth writes.
#include "common/shading.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out vec4 out_color;

void main() { out_color = shade(in_normal, in_world); }
