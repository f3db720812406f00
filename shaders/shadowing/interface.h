// What the indirect-shadowing workload's C++ (shadowing/) and shaders share: its structs,
// bindings and limits, beside common/interface.h (whose types and conventions it uses).
#ifndef OIT_SHADOW_INTERFACE_H
#define OIT_SHADOW_INTERFACE_H
#include "../common/interface.h"  // relative: C++ and GLSL both find it

#ifdef __cplusplus
namespace oit::shaderio {
#endif

// ---- Indirect shadowing (shadowing/): a grid of triangle lists, ray-cast
// -------------------------- The talk's second half: each blocker triangle is inserted into the
// list of every cell its box overlaps, with the fragment lists' primitive (head per cell cleared to
// kListEnd, node buffer, one atomic counter); rays from G-buffer pixels to RSM samples walk the
// grid (3D DDA).
struct GridNode {
  uint triangle;  // index into the blocker triangles (three vec4 corners each)
  uint next;
};
struct ShadowParams {
  mat4 light_view_proj;  // the RSM's orthographic projection, world to clip
  vec4 eye;              // xyz: the camera (G-buffer normals face it); w: the RSM depth bias
  vec4 light;            // xyz: unit direction towards the light; w: ambient
  vec4 grid_lo;          // xyz: the grid's lower corner; w: cell size (cells are cubes)
  vec4 grid_hi;          // xyz: its upper corner; w: 1 / cell size
  uvec4 grid_dims;       // xyz: cells per axis; w: cells in all
  // x: irradiance per unit of an RSM sample's albedo * cosines / distance^2 (the RSM's area
  // over pi and the samples); y: least squared distance; z: the ray length bound (world
  // units); w: the offset of ray ends along their normals
  vec4 indirect;
  uvec4 counts;  // x: blocker triangles; y: node capacity; z: samples per pixel; w: RSM size
  uvec4 view;    // x: what the composite shows (kShadowView*); y: width; z: height
};
OIT_CONST kShadowViewFinal = 0u;       // direct + indirect with blocking
OIT_CONST kShadowViewDirect = 1u;      // direct light only
OIT_CONST kShadowViewIndirect = 2u;    // indirect light, nothing blocked
OIT_CONST kShadowViewBlocked = 3u;     // indirect light with blocking
OIT_CONST kShadowViewDifference = 4u;  // the indirect light the blockers took
OIT_CONST kShadowMaxSamples = 32u;     // a pixel's rays are the bits of one mask word
OIT_CONST kShadowSlots =
    32u;  // per-workgroup sums over 32 slots: each wraps past 2^32, 2^37 in all
struct ShadowCounters {
  uint nodes_asked;         // nodes taken from the pool (past the capacity by those in flight)
  uint nodes_dropped;       // entries past the capacity: lost, counted
  uint triangles_inserted;  // triangles whose every entry found a node
  uint rays_blocked;
  // Pixels whose rays did not all finish: a loop ended before its own exits (a cell list or the
  // DDA past its bound, or a driver's loop limit, as llvmpipe's); their results are not trusted.
  uint pixels_unfinished;
  uint rays_cast[kShadowSlots];  // summed over slots on the CPU
  uint tri_tests[kShadowSlots];
  uint cells_visited[kShadowSlots];
};
#define OIT_BINDING_SHADOW_PARAMS 0
#define OIT_BINDING_SHADOW_COUNTERS 1
#define OIT_BINDING_SHADOW_TRIANGLES 2
#define OIT_BINDING_SHADOW_HEADS 3
#define OIT_BINDING_SHADOW_NODES 4
#define OIT_BINDING_SHADOW_GBUFFER 5   // sampler2D[3]: position, normal, albedo
#define OIT_BINDING_SHADOW_RSM 6       // sampler2D[3]: position, normal, albedo
#define OIT_BINDING_SHADOW_INDIRECT 7  // vec4 per pixel: indirect irradiance, nothing blocked
#define OIT_BINDING_SHADOW_BLOCKED 8   // vec4 per pixel: the part of it blocked
#define OIT_BINDING_SHADOW_MASKS 9     // uint per pixel: bit i set when ray i was blocked
#define OIT_SHADOW_CONSTANT_RSM 0      // gbuffer.frag specialization: 1 renders the RSM

#ifdef __cplusplus
static_assert(sizeof(GridNode) == 8);
static_assert(sizeof(ShadowParams) == 192);
static_assert(sizeof(ShadowCounters) == 20 + 3 * 4 * kShadowSlots);
}  // namespace oit::shaderio
#endif

#endif  // OIT_SHADOW_INTERFACE_H
