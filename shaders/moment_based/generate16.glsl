// Moment-based OIT, first pass with 16-bit storage (the paper's variant on rasterizer-ordered
// views): a pixel keeps its moments normalized by b0, in a basis where UNORM16 can hold them
// (packed.glsl). Each fragment, inside the pixel's critical section (fragment shader interlock,
// ordered: the same sums every frame), reads them, adds its own absorbance-weighted moments and
// renormalizes by the new b0: a read-modify-write that additive blending cannot do.
#extension GL_ARB_fragment_shader_interlock : require
#include "common/oit.glsl"
#include "common/shading.glsl"
#include "moment_based/moments.glsl"
#include "moment_based/packed.glsl"

layout(early_fragment_tests) in;
layout(pixel_interlock_ordered) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const float a = absorbance(shade(in_normal, in_world).a);
  float fresh[OIT_MOMENTS];  // this fragment's moments, weight 1, then in the storage basis
  fragment_moments(fresh);
  to_storage_basis(fresh);
  // The interlock's calls may not sit in control flow: the test for a fragment that adds
  // (next to) nothing is inside. Alpha 0 would divide by zero when renormalizing a pixel's first
  // fragment, and a tiny one could flush fresh * a to zero while b0 grows.
  beginInvocationInterlockARB();
  if (a > 1e-7) {
    const float b0 = load_b0(p), total = b0 + a;
    float q[OIT_MOMENTS];
    load_packed(p, q);
    storage_offset(q, -1.0);
    [[unroll]] for (int k = 0; k < OIT_MOMENTS; ++k) q[k] = (q[k] * b0 + fresh[k] * a) / total;
    storage_offset(q, 1.0);
    store_packed(p, total, q);
  }
  endInvocationInterlockARB();
  OIT_TALLY(counters.generated, 1u)
}
