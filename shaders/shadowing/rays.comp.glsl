#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
// Pass 5: for each (pixel, RSM sample) pair that carries light, a shadow ray through the grid
// (Amanatides and Woo's 3D DDA over the cells the segment crosses, clipped to the grid), tested
// against the triangles of each cell's list until one blocks it. Blocked light is summed per
// pixel and each blocked ray's bit set; rays, triangle tests and cells are counted. A loop can end
// without reaching one of its own exits (its bound, or a driver's limit on loop iterations:
// llvmpipe stops every loop of an invocation after 65535 iterations in all and goes on after
// it): each function says so (kUnfinished) and such pixels are counted, never taken as clear.
const int kClear = 0, kBlocked = 1, kUnfinished = 2;
#include "shadowing/grid.glsl"
#include "shadowing/pixel.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

uint g_tests = 0u, g_cells = 0u;

// A list is walked at most `capacity` nodes deep: a cycle (which a correct build never makes)
// cannot hang the pass.
int list_blocks(uint cell, vec3 o, vec3 d, float tmax) {
  uint n = heads[cell];
  for (uint k = 0u; n != kListEnd && k < params.counts.y; ++k, n = nodes[n].next) {
    const uint t = nodes[n].triangle;
    ++g_tests;
    if (shadow_hits(o, d, corners[3 * t].xyz, corners[3 * t + 1].xyz, corners[3 * t + 2].xyz, 0.0,
                    tmax))
      return kBlocked;
  }
  return n == kListEnd ? kClear : kUnfinished;
}

int blocked_ray(vec3 o, vec3 d, float tmax) {
  // The part of the segment inside the grid (slabs); outside it there are no blockers. An axis
  // the ray does not move along is decided by one test (d == 0), never by 0 * inf.
  float t0 = 0.0, t1 = tmax;
  vec3 inv = vec3(0.0);
  ivec3 step = ivec3(0);
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < params.grid_lo[a] || o[a] > params.grid_hi[a]) return kClear;
      continue;
    }
    inv[a] = 1.0 / d[a];
    step[a] = d[a] > 0.0 ? 1 : -1;
    const float ta = (params.grid_lo[a] - o[a]) * inv[a], tb = (params.grid_hi[a] - o[a]) * inv[a];
    t0 = max(t0, min(ta, tb));
    t1 = min(t1, max(ta, tb));
  }
  if (!(t0 <= t1)) return kClear;
  const ivec3 last = ivec3(params.grid_dims.xyz) - 1;
  const vec3 start = (o + d * t0 - params.grid_lo.xyz) * params.grid_hi.w;
  ivec3 cell = clamp(ivec3(floor(start)), ivec3(0), last);
  // t at the next cell boundary along each axis, and between boundaries (none where step = 0).
  vec3 t_next = vec3(1e30), t_delta = vec3(1e30);
  for (int a = 0; a < 3; ++a) {
    if (step[a] == 0) continue;
    const float next = float(cell[a] + max(step[a], 0)) * params.grid_lo.w + params.grid_lo[a];
    t_next[a] = (next - o[a]) * inv[a];
    t_delta[a] = abs(params.grid_lo.w * inv[a]);
  }
  // A segment crosses at most one cell per boundary it passes, dims.x + dims.y + dims.z - 2 in
  // all; the bound only keeps rounding from looping.
  const int most = last.x + last.y + last.z + 3;
  for (int i = 0; i < most; ++i) {
    ++g_cells;
    const int hit = list_blocks(grid_cell(uvec3(cell)), o, d, tmax);
    if (hit != kClear) return hit;
    // Into the neighbour across the nearest boundary, until past the segment's end.
    int axis = t_next.x < t_next.y ? (t_next.x < t_next.z ? 0 : 2) : (t_next.y < t_next.z ? 1 : 2);
    if (t_next[axis] > t1) return kClear;
    cell[axis] += step[axis];
    if (cell[axis] < 0 || cell[axis] > last[axis]) return kClear;
    t_next[axis] += t_delta[axis];
  }
  return kUnfinished;
}

void main() {
  const uvec2 p = gl_GlobalInvocationID.xy;
  const bool inside = p.x < params.view.y && p.y < params.view.z;
  uint rays = 0u, hits = 0u, mask = 0u, samples_done = 0u;
  bool unfinished = false;
  vec3 sum = vec3(0.0);
  const vec4 x = inside ? texelFetch(gbuffer[0], ivec2(p), 0) : vec4(0.0);
  if (x.w != 0.0) {
    const vec3 n = texelFetch(gbuffer[1], ivec2(p), 0).xyz;
    for (uint i = 0u; i < params.counts.z; ++i) {
      const ivec2 s = ivec2(shadow_sample_texel(p, i));
      const vec4 xp = texelFetch(rsm[0], s, 0);
      const vec3 np = texelFetch(rsm[1], s, 0).xyz;
      const float k = xp.w == 0.0 ? 0.0 : shadow_bounce(x.xyz, n, xp.xyz, np);
      if (k != 0.0) {
        vec3 o, d;
        float tmax;
        shadow_ray(x.xyz, n, xp.xyz, np, o, d, tmax);
        ++rays;
        const int hit = blocked_ray(o, d, tmax);
        unfinished = unfinished || hit == kUnfinished;
        if (hit == kBlocked) {
          ++hits;
          mask |= 1u << i;
          sum += k * texelFetch(rsm[2], s, 0).rgb;
        }
      }
      ++samples_done;  // last in the body: a loop cut short leaves it behind
    }
    unfinished = unfinished || samples_done != params.counts.z;
  }
  if (inside) {
    blocked[pixel_index(p)] = vec4(sum, 0.0);
    masks[pixel_index(p)] = mask;
  }
  const uint slot = (gl_WorkGroupID.x + gl_WorkGroupID.y * 7u) % kShadowSlots;
  const uvec4 sums = subgroupAdd(uvec4(rays, hits, g_tests, g_cells));
  const uint cut = subgroupAdd(unfinished ? 1u : 0u);
  if (subgroupElect()) {
    if (cut > 0u) atomicAdd(counters.pixels_unfinished, cut);
    if (sums.x > 0u) atomicAdd(counters.rays_cast[slot], sums.x);
    if (sums.y > 0u) atomicAdd(counters.rays_blocked, sums.y);
    if (sums.z > 0u) atomicAdd(counters.tri_tests[slot], sums.z);
    if (sums.w > 0u) atomicAdd(counters.cells_visited[slot], sums.w);
  }
}
