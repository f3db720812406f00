#version 460
#extension GL_GOOGLE_include_directive : require
// The G-buffer from the camera, or (OIT_SHADOW_CONSTANT_RSM) the reflective shadow map from the
// light: world position (w = 1 where a surface is), the normal turned towards the viewer, and
// the material's albedo. Every surface is opaque here: transparency plays no part in shadowing.
#include "common/shading.glsl"
#include "shadowing/shadow.glsl"

layout(constant_id = OIT_SHADOW_CONSTANT_RSM) const bool kRsm = false;

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out vec4 out_position;
layout(location = 1) out vec4 out_normal;
layout(location = 2) out vec4 out_albedo;

void main() {
  vec3 n = normalize(in_normal);
  const vec3 towards = kRsm ? params.light.xyz : params.eye.xyz - in_world;
  if (dot(n, towards) < 0.0) n = -n;  // two-sided surfaces, lit and seen from either side
  out_position = vec4(in_world, 1.0);
  out_normal = vec4(n, 0.0);
  out_albedo = vec4(material_color(in_world).rgb, 1.0);
}
