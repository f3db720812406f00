#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_ARB_fragment_shader_interlock : require
// oit-spirv: 1.5
// Multi-layer alpha blending (Salvi and Vaidyanathan, I3D 2014): inside the pixel's critical
// section (fragment shader interlock, ordered: fragments enter in primitive order, so the
// result is stable frame to frame), the fragment is inserted by depth into the pixel's k
// layers; what falls past the k-th is merged into the last (color += T * color', T *= T'), the
// method's one approximation. A layer stores premultiplied color and its transmittance.
#include "common/oit.glsl"
#include "common/shading.glsl"
#include "mlab/mlab.glsl"

layout(early_fragment_tests) in;
layout(pixel_interlock_ordered) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;

uvec2 merge(uvec2 near, uvec2 far) {
  const vec4 a = unpackUnorm4x8(near.x), b = unpackUnorm4x8(far.x);
  return uvec2(packUnorm4x8(vec4(a.rgb + a.a * b.rgb, a.a * b.a)), near.y);
}

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  const vec4 c = shade(in_normal, in_world);  // premultiplied
  uvec2 carry = uvec2(packUnorm4x8(vec4(c.rgb, 1.0 - c.a)), floatBitsToUint(gl_FragCoord.z));
  bool merged = false;
  beginInvocationInterlockARB();
  for (uint i = 0u; i < kLayers; ++i) {
    const uint at = layered_index(pixel, i);
    const uvec2 layer = layers[at];
    if (layer.y == kEmpty) {  // the first free layer: the walk ends
      layers[at] = carry;
      carry.y = kEmpty;
      break;
    }
    if (carry.y < layer.y) {  // nearer: takes the place, the layer moves on
      layers[at] = carry;
      carry = layer;
    }
  }
  if (carry.y != kEmpty) {  // k full layers and one more: the farthest two become one
    const uint last = layered_index(pixel, kLayers - 1u);
    layers[last] = merge(layers[last], carry);
    merged = true;
  }
  endInvocationInterlockARB();
  OIT_TALLY(counters.arrived, 1u)
  OIT_TALLY(counters.merged, merged ? 1u : 0u)
}
