#version 460
#extension GL_GOOGLE_include_directive : require
// One peel (Everitt 2001): the nearest transparent fragment behind the previously peeled layer.
// The depth test (LESS, writes on) keeps the nearest of the fragments that survive the discards.
#include "common/shading.glsl"
#include "depth_peeling/peeling.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out vec4 out_color;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const float z = gl_FragCoord.z;
  // Behind the opaque surface, or already peeled. Equal depths count as peeled: two fragments at
  // exactly one depth cannot both be peeled (the method's limit; the loss is counted).
  if (z >= texelFetch(opaque_depth, p, 0).r || z <= texelFetch(previous_depth, p, 0).r) discard;
  // Quantized to 8 bits here, as every technique's fragment color is: the layer target's own
  // float-to-UNORM conversion may round differently (2/255 off on NVIDIA after a few layers).
  out_color = unpackUnorm4x8(packUnorm4x8(shade(in_normal, in_world)));
}
