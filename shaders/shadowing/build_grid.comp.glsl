#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
// Pass 3: each blocker triangle goes into the list of every cell its bounding box overlaps (the
// box padded by a thousandth of a cell, so a ray the DDA walks within rounding of a cell edge
// still meets it). A node is taken from the one counter and exchanged into the cell's head: the
// fragment lists' primitive. Past the capacity an entry is dropped and counted: the entries
// asked for are the nodes taken (at most the capacity) and those dropped.
#include "shadowing/grid.glsl"

layout(local_size_x = 64) in;

void main() {
  const uint t = gl_GlobalInvocationID.x;
  bool inserted = false;
  if (t < params.counts.x) {
    const vec3 a = corners[3 * t].xyz, b = corners[3 * t + 1].xyz, c = corners[3 * t + 2].xyz;
    const float pad = 1e-3 * params.grid_lo.w;
    const ivec3 last = ivec3(params.grid_dims.xyz) - 1;
    const vec3 lo = (min(a, min(b, c)) - pad - params.grid_lo.xyz) * params.grid_hi.w;
    const vec3 hi = (max(a, max(b, c)) + pad - params.grid_lo.xyz) * params.grid_hi.w;
    const ivec3 c0 = clamp(ivec3(floor(lo)), ivec3(0), last);
    const ivec3 c1 = clamp(ivec3(floor(hi)), ivec3(0), last);
    inserted = true;
    for (int z = c0.z; z <= c1.z; ++z)
      for (int y = c0.y; y <= c1.y; ++y)
        for (int x = c0.x; x <= c1.x; ++x) {
          // Once the pool is full the counter is left alone, so it cannot wrap into nodes in
          // use however many entries are asked for.
          const uint n = counters.nodes_asked < params.counts.y
                             ? atomicAdd(counters.nodes_asked, 1u)
                             : params.counts.y;
          if (n >= params.counts.y) {
            atomicAdd(counters.nodes_dropped, 1u);
            inserted = false;
            continue;
          }
          nodes[n].triangle = t;
          nodes[n].next = atomicExchange(heads[grid_cell(uvec3(x, y, z))], n);
        }
  }
  const uint done = subgroupAdd(inserted ? 1u : 0u);
  if (subgroupElect() && done > 0u) atomicAdd(counters.triangles_inserted, done);
}
