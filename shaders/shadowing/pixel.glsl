// Per-pixel inputs of the indirect and ray passes: the G-buffer and the RSM, texel by texel.
#ifndef OIT_SHADOW_PIXEL_GLSL
#define OIT_SHADOW_PIXEL_GLSL
#include "shadowing/shadow.glsl"

layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_SHADOW_GBUFFER) uniform sampler2D gbuffer[3];
layout(set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_SHADOW_RSM) uniform sampler2D rsm[3];
layout(std430, set = OIT_SET_TECHNIQUE,
       binding = OIT_BINDING_SHADOW_INDIRECT) buffer IndirectBlock {
  vec4 indirect[];
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_SHADOW_BLOCKED) buffer BlockedBlock {
  vec4 blocked[];
};
layout(std430, set = OIT_SET_TECHNIQUE, binding = OIT_BINDING_SHADOW_MASKS) buffer MaskBlock {
  uint masks[];
};

uint pixel_index(uvec2 p) { return p.y * params.view.y + p.x; }
#endif
