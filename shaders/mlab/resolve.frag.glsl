#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
// Multi-layer alpha blending, resolve: the layers front to back (C += T * color, T *= T'),
// premultiplied out and blended over the opaque color.
#include "common/oit.glsl"
#include "mlab/mlab.glsl"

layout(location = 0) out vec4 out_color;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 color = vec3(0.0);
  float transmittance = 1.0;
  uint composited = 0u;
  for (uint i = 0u; i < kLayers; ++i) {
    const uvec2 layer = layers[layered_index(pixel, i)];
    if (layer.y == kEmpty) break;
    const vec4 l = unpackUnorm4x8(layer.x);
    color += transmittance * l.rgb;
    transmittance *= l.a;
    ++composited;
  }
  OIT_TALLY(counters.composited, composited)
  out_color = vec4(color, 1.0 - transmittance);
}
