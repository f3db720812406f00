#version 460
#extension GL_GOOGLE_include_directive : require
// One dual peel (Bavoil & Myers 2008): the fragment at the nearest depth left is blended under
// the front accumulation, the one at the farthest over the back accumulation, and the fragments
// between them write (-z, z) (MAX blending) for the next pass. Fragments outside [near, far]
// were peeled before and write nothing that blending keeps.
#include "common/shading.glsl"
#include "dual_depth_peeling/dual.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;
layout(location = 0) out vec2 out_minmax;  // MAX
layout(location = 1) out vec4 out_front;   // ONE_MINUS_DST_ALPHA, ONE: under
layout(location = 2) out vec4 out_back;    // ONE, ONE_MINUS_SRC_ALPHA: over

// Fragments that share the nearest (or farthest) depth all blend, in the order they arrive: the
// method cannot order them, so each fragment of such a group of two or more counts as unordered.
// The entry's tag is raised to this pass's first (MAX keeps a later pass's tag above any count
// of an earlier one), then the add returns how many of this pass came before.
void count_tie(uint slot) {
  const uint tag = (params.pass + 1u) << kDualTieBits;
  atomicMax(ties[slot], tag);
  const uint before = atomicAdd(ties[slot], 1u) - tag;
  if (before > 0u) atomicAdd(counters.unordered, before == 1u ? 2u : 1u);
}

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const float z = gl_FragCoord.z;
  if (z >= texelFetch(opaque_depth, p, 0).r) discard;
  const vec2 range = texelFetch(minmax, p, 0).rg;
  const float near = -range.x, far = range.y;
  out_minmax = vec2(-1.0);          // neutral under MAX
  out_front = vec4(0.0);            // neutral under "under"
  out_back = vec4(0.0);             // neutral under "over"
  if (z < near || z > far) return;  // peeled by an earlier pass
  if (z > near && z < far) {
    out_minmax = vec2(-z, z);  // still to peel
    return;
  }
  // Quantized to 8 bits like every technique's fragment color, so all composite the same values.
  const vec4 color = unpackUnorm4x8(packUnorm4x8(shade(in_normal, in_world)));
  if (z == near)
    out_front = color;  // near == far (the last layer) goes to the front
  else
    out_back = color;
  atomicAdd(counters.peeled[params.pass], 1u);
  count_tie(2u * (uint(p.y) * frame.extent.x + uint(p.x)) + (z == near ? 0u : 1u));
}
