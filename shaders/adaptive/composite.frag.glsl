#version 460
#extension GL_GOOGLE_include_directive : require
// Adaptive transparency, composite: the visibility-weighted light over the opaque color, which
// shows through the pixel's final transmittance (its last node's).
#include "adaptive/adaptive.glsl"

layout(location = 0) out vec4 out_color;
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_ADAPTIVE_LIGHT) uniform sampler2D light;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  float transmittance = 1.0;
  for (uint i = 0u; i < kNodes; ++i) {
    const uvec2 node = nodes[layered_index(pixel, i)];
    if (node.x == kEmpty) break;
    transmittance = uintBitsToFloat(node.y);
  }
  if (transmittance >= 1.0) discard;
  out_color = vec4(texelFetch(light, pixel, 0).rgb, 1.0 - transmittance);
}
