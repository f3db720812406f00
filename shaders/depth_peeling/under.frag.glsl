#version 460
#extension GL_GOOGLE_include_directive : require
// Blends the layer just peeled under the accumulation (blend: ONE_MINUS_DST_ALPHA, ONE), where
// a layer was peeled, and counts those pixels for the pass.
#include "depth_peeling/peeling.glsl"

layout(location = 0) out vec4 out_color;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  if (texelFetch(layer_depth, p, 0).r == 1.0) discard;  // nothing peeled here
  atomicAdd(counters.peeled[params.pass], 1u);
  out_color = texelFetch(layer_color, p, 0);
}
