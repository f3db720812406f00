#include "scenes/scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace oit {

Camera Camera::orbited(float radians) const {
  // Rodrigues' rotation of the eye about the unit axis through the target.
  const Vec3 k = normalize(up), v = eye - target;
  const float c = std::cos(radians), s = std::sin(radians);
  Camera out = *this;
  out.eye = target + v * c + cross(k, v) * s + k * (dot(k, v) * (1 - c));
  return out;
}

Mat4 Camera::view_proj(float aspect) const {
  return perspective(fov_y, aspect, z_near, z_far) * look_at(eye, target, up);
}

size_t Scene::triangles(bool transparent) const {
  size_t n = 0;
  for (const Mesh& m : meshes)
    if (is_transparent(m) == transparent) n += m.triangles();
  return n;
}

size_t Scene::draws(bool transparent) const {
  return std::count_if(meshes.begin(), meshes.end(),
                       [&](const Mesh& m) { return is_transparent(m) == transparent; });
}

Bounds Scene::bounds() const {
  Bounds b;
  for (const Mesh& m : meshes)
    for (const Vertex& v : m.vertices) b.lo = min(b.lo, v.position), b.hi = max(b.hi, v.position);
  return b;
}

void Scene::reverse_draw_order() {
  // Stable partition keeps opaque draws first in their order; transparent ones are reversed.
  auto mid = std::stable_partition(meshes.begin(), meshes.end(),
                                   [&](const Mesh& m) { return !is_transparent(m); });
  std::reverse(mid, meshes.end());
  for (auto it = mid; it != meshes.end(); ++it) {
    std::vector<uint32_t>& idx = it->indices;
    for (size_t i = 0, j = idx.size() / 3; i + 1 < j; ++i, --j)
      std::swap_ranges(idx.begin() + 3 * i, idx.begin() + 3 * i + 3, idx.begin() + 3 * (j - 1));
  }
}

namespace {
// splitmix64: a small generator whose sequence is the same everywhere (std::shuffle's is not).
uint64_t next_random(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
// Fisher-Yates over n items; swap(i, j) exchanges two of them.
template <class Swap>
void shuffle_items(size_t n, uint64_t& state, Swap swap) {
  for (size_t i = n; i > 1; --i) swap(i - 1, size_t(next_random(state) % i));
}
}  // namespace

void Scene::shuffle_draw_order(uint64_t seed) {
  auto mid = std::stable_partition(meshes.begin(), meshes.end(),
                                   [&](const Mesh& m) { return !is_transparent(m); });
  uint64_t state = seed;
  shuffle_items(size_t(meshes.end() - mid), state,
                [&](size_t i, size_t j) { std::swap(mid[i], mid[j]); });
  for (auto it = mid; it != meshes.end(); ++it) {
    std::vector<uint32_t>& idx = it->indices;
    shuffle_items(idx.size() / 3, state, [&](size_t i, size_t j) {
      if (i != j)
        std::swap_ranges(idx.begin() + 3 * i, idx.begin() + 3 * i + 3, idx.begin() + 3 * j);
    });
  }
}

void Scene::validate() const {
  for (const Mesh& m : meshes) {
    if (m.material >= materials.size())
      throw std::runtime_error(
          fmt::format("mesh '{}' uses material {} of {}", m.name, m.material, materials.size()));
    if (m.indices.size() % 3 != 0)
      throw std::runtime_error(
          fmt::format("mesh '{}' has {} indices, not a multiple of 3", m.name, m.indices.size()));
    for (uint32_t i : m.indices)
      if (i >= m.vertices.size())
        throw std::runtime_error(fmt::format("mesh '{}' has index {} past its {} vertices", m.name,
                                             i, m.vertices.size()));
    for (const Vertex& v : m.vertices) {
      const Vec3& p = v.position;
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw std::runtime_error(fmt::format("mesh '{}' has a non-finite position", m.name));
    }
  }
  for (const Material& mat : materials)
    if (!(mat.alpha >= 0.0f && mat.alpha <= 1.0f))
      throw std::runtime_error(
          fmt::format("material '{}' has alpha {} outside [0, 1]", mat.name, mat.alpha));
}

uint32_t add_material(Scene& scene, Material material) {
  scene.materials.push_back(std::move(material));
  return static_cast<uint32_t>(scene.materials.size() - 1);
}

size_t add_quad(Scene& scene, uint32_t material, Vec3 c, Vec3 u, Vec3 v, std::string name) {
  Mesh mesh{.name = std::move(name), .material = material};
  Vec3 n = normalize(cross(u, v));
  mesh.vertices = {{c - u - v, n}, {c + u - v, n}, {c + u + v, n}, {c - u + v, n}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  scene.meshes.push_back(std::move(mesh));
  return scene.meshes.size() - 1;
}

size_t add_box(Scene& scene, uint32_t material, Vec3 lo, Vec3 hi, std::string name) {
  Mesh mesh{.name = std::move(name), .material = material};
  const Vec3 c = (lo + hi) * 0.5f, h = (hi - lo) * 0.5f;
  const Vec3 axes[3] = {{h.x, 0, 0}, {0, h.y, 0}, {0, 0, h.z}};
  for (int a = 0; a < 3; ++a)
    for (float s : {-1.0f, 1.0f}) {
      Vec3 n = axes[a] * s, u = axes[(a + 1) % 3], v = axes[(a + 2) % 3] * s;
      Vec3 fc = c + n;
      Vec3 nn = normalize(n);
      uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
      mesh.vertices.insert(
          mesh.vertices.end(),
          {{fc - u - v, nn}, {fc + u - v, nn}, {fc + u + v, nn}, {fc - u + v, nn}});
      mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  scene.meshes.push_back(std::move(mesh));
  return scene.meshes.size() - 1;
}

}  // namespace oit
