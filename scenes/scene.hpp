// The scene model: no more than the comparison needs. Geometry in world space, a color and an
// alpha per material, one directional light, one camera, a background color.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenes/math.hpp"

namespace oit {

struct Material {
  std::string name;
  Vec3 color{0.8f, 0.8f, 0.8f};
  float alpha = 1.0f;        // straight coverage alpha
  bool transparent = false;  // opaque materials write depth in the opaque pass
  // palette=varied (scenes/palette.hpp): hue and alpha change through the object's space, as
  // shaders/common/shading.glsl's material_color() computes; inv_half_size = 0 is `color`.
  Vec3 center{};
  float inv_half_size = 0, hue = 0, hue_turns = 0, alpha_swing = 0;
};

struct Vertex {
  Vec3 position;  // world space
  Vec3 normal;
};
static_assert(sizeof(Vertex) == 24);

// One mesh is one draw call with one material.
struct Mesh {
  std::string name;
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // triangle list
  uint32_t material = 0;
  size_t triangles() const { return indices.size() / 3; }
};

struct Camera {
  Vec3 eye{0, 0, 5};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  float fov_y = 0.8f;  // radians
  float z_near = 0.1f;
  float z_far = 100.0f;
  Mat4 view_proj(float aspect) const;
  // The same camera turned about the `up` axis through its target by `radians` (an orbit).
  Camera orbited(float radians) const;
  friend bool operator==(const Camera&, const Camera&) = default;
};

struct Light {
  Vec3 direction = normalize(Vec3{0.4f, 1.0f, 0.6f});  // towards the light
  float ambient = 0.3f;
};

struct Bounds {
  Vec3 lo{1e30f, 1e30f, 1e30f};
  Vec3 hi{-1e30f, -1e30f, -1e30f};
  bool empty() const { return lo.x > hi.x; }
  Vec3 center() const { return (lo + hi) * 0.5f; }
};

struct Scene {
  std::string name;  // the spec it was made from, e.g. "layers:n=64"
  std::vector<Material> materials;
  std::vector<Mesh> meshes;
  Camera camera;
  Light light;
  Vec4 background{0.15f, 0.17f, 0.20f, 1.0f};

  bool is_transparent(const Mesh& mesh) const { return materials.at(mesh.material).transparent; }
  size_t triangles(bool transparent) const;
  size_t draws(bool transparent) const;
  Bounds bounds() const;
  // Reverses the order of transparent draws and of the triangles inside each, to prove that a
  // technique's image does not depend on submission order.
  void reverse_draw_order();
  // Reorders the transparent draws, and the triangles inside each, by a permutation drawn from
  // `seed` (the same on every platform): an order a GPU could deliver. Opaque draws stay first.
  void shuffle_draw_order(uint64_t seed);
  // Throws std::runtime_error naming the problem when indices, materials or positions are bad.
  void validate() const;
};

// Building blocks for procedural scenes; each appends one mesh and returns its index.
uint32_t add_material(Scene& scene, Material material);
size_t add_quad(Scene& scene, uint32_t material, Vec3 center, Vec3 half_u, Vec3 half_v,
                std::string name);
size_t add_box(Scene& scene, uint32_t material, Vec3 lo, Vec3 hi, std::string name);

}  // namespace oit
