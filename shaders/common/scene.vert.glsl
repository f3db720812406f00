#version 460
#extension GL_GOOGLE_include_directive : require
// Shared by every pass that draws scene geometry: positions are in world space (the loaders
// bake node transforms), so one view-projection matrix is all a draw needs.
#include "common/frame.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 0) out vec3 out_normal;
layout(location = 1) out vec3 out_world;  // palette=varied colors by position (shading.glsl)

void main() {
  out_normal = in_normal;
  out_world = in_position;
  gl_Position = frame.view_proj * vec4(in_position, 1.0);
}
