// Geometry helpers shared by the procedural scenes and the loaders.
#pragma once

#include <cstdint>

#include "scenes/scene.hpp"

namespace oit {

// A saturated color around the hue circle, h in [0, 1) (the wheel of palette=varied too).
Vec3 hue(float h);

// Appends the quad c +- u +- v (two triangles) to a mesh: for scenes of many quads in one draw.
void append_quad(Mesh& mesh, Vec3 c, Vec3 u, Vec3 v);

// Area-weighted vertex normals from the triangles; degenerate vertices get +y.
void compute_smooth_normals(Mesh& mesh);
void transform_mesh(Mesh& mesh, const Mat4& m);
Bounds mesh_bounds(const Mesh& mesh);

// Tessellated solids, appended as one mesh each (one draw call).
size_t add_sphere(Scene& scene, uint32_t material, Vec3 center, float radius, int stacks,
                  int slices, std::string name);
size_t add_cylinder(Scene& scene, uint32_t material, Vec3 base, float radius, float height,
                    int slices, int rings, std::string name);

// An opaque floor under the bounds, and a camera that frames them from the front and above.
void add_floor(Scene& scene, const Bounds& bounds, Vec3 color = {0.55f, 0.52f, 0.48f});
void frame_camera(Scene& scene, const Bounds& bounds, Vec3 direction = {0.0f, 0.35f, 1.0f},
                  float fov_y = 0.8f);

// A small deterministic generator (PCG-style LCG), so procedural scenes are the same everywhere.
class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed * 6364136223846793005ull + 1442695040888963407ull) {}
  float uniform(float lo = 0.0f, float hi = 1.0f);
  Vec3 in_box(Vec3 lo, Vec3 hi) {
    return {uniform(lo.x, hi.x), uniform(lo.y, hi.y), uniform(lo.z, hi.z)};
  }

 private:
  uint64_t state_;
};

}  // namespace oit
