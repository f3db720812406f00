#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_ARB_fragment_shader_interlock : require
// oit-spirv: 1.5
// Adaptive transparency (Salvi, Montgomery and Lefohn, HPG 2011), first pass: inside the pixel's
// critical section (ordered interlock) the fragment is inserted into the pixel's visibility
// function, a step function of nodes (depth, transmittance behind it): a node at its depth, and
// every node behind it attenuated by (1 - alpha). Past kNodes nodes, the node whose removal
// changes the area under the function least is removed (the method's approximation, counted).
#include "adaptive/adaptive.glsl"
#include "common/oit.glsl"
#include "common/shading.glsl"

layout(early_fragment_tests) in;
layout(pixel_interlock_ordered) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  const float alpha = shade(in_normal, in_world).a;
  const uint z = floatBitsToUint(gl_FragCoord.z);
  uint depth[OIT_MAX_ADAPTIVE_NODES + 1];
  float t[OIT_MAX_ADAPTIVE_NODES + 1];
  bool removed = false;
  beginInvocationInterlockARB();
  // The function with the fragment's node inserted: n + 1 nodes at most.
  uint n = 0u;
  float before = 1.0;
  bool placed = false;
  for (uint i = 0u; i < kNodes; ++i) {
    const uvec2 node = nodes[layered_index(pixel, i)];
    if (node.x == kEmpty) break;
    if (!placed && z < node.x) {
      depth[n] = z;
      t[n] = before * (1.0 - alpha);
      ++n;
      placed = true;
    }
    depth[n] = node.x;
    t[n] = uintBitsToFloat(node.y) * (placed ? 1.0 - alpha : 1.0);
    before = uintBitsToFloat(node.y);
    ++n;
  }
  if (!placed) {
    depth[n] = z;
    t[n] = before * (1.0 - alpha);
    ++n;
  }
  // One node too many: remove the one (never the first) whose step, held to the next node
  // (or the far plane), adds the least area.
  uint skip = n;
  if (n > kNodes) {
    float least = 3.4e38;
    for (uint i = 1u; i < n; ++i) {
      const float next = i + 1u < n ? uintBitsToFloat(depth[i + 1u]) : 1.0;
      const float area = (t[i - 1u] - t[i]) * (next - uintBitsToFloat(depth[i]));
      if (area < least) {
        least = area;
        skip = i;
      }
    }
    removed = true;
  }
  uint out_i = 0u;
  for (uint i = 0u; i < n; ++i) {
    if (i == skip) continue;
    nodes[layered_index(pixel, out_i)] = uvec2(depth[i], floatBitsToUint(t[i]));
    ++out_i;
  }
  endInvocationInterlockARB();
  OIT_TALLY(counters.arrived, 1u)
  OIT_TALLY(counters.removed, removed ? 1u : 0u)
}
