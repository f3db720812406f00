#version 460
#extension GL_GOOGLE_include_directive : require
// Scene geometry seen from the light, for the reflective shadow map (orthographic).
#include "shadowing/shadow.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 0) out vec3 out_normal;
layout(location = 1) out vec3 out_world;

void main() {
  out_normal = in_normal;
  out_world = in_position;
  gl_Position = params.light_view_proj * vec4(in_position, 1.0);
}
