#include "scenes/palette.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

#include "scenes/geometry.hpp"

namespace oit {

void vary_material(Scene& scene, uint32_t material, float hue, float hue_turns, float alpha_swing) {
  Bounds b;
  for (const Mesh& m : scene.meshes) {
    if (m.material != material) continue;
    const Bounds mb = mesh_bounds(m);
    b.lo = {std::min(b.lo.x, mb.lo.x), std::min(b.lo.y, mb.lo.y), std::min(b.lo.z, mb.lo.z)};
    b.hi = {std::max(b.hi.x, mb.hi.x), std::max(b.hi.y, mb.hi.y), std::max(b.hi.z, mb.hi.z)};
  }
  if (b.empty()) return;
  const Vec3 half = (b.hi - b.lo) * 0.5f;
  const float size = std::max({half.x, half.y, half.z});
  if (!(size > 0)) return;
  Material& mat = scene.materials.at(material);
  mat.center = b.center();
  mat.inv_half_size = 1.0f / size;
  mat.hue = hue;
  mat.hue_turns = hue_turns;
  mat.alpha_swing = alpha_swing;
}

void apply_palette(Scene& scene, Palette palette) {
  if (palette == Palette::kVaried) return;  // what the builders make
  const Material* first = nullptr;
  for (const Mesh& m : scene.meshes)
    if (scene.is_transparent(m)) {
      first = &scene.materials[m.material];
      break;
    }
  if (!first) return;
  const Vec3 color = first->color;
  const float alpha = first->alpha;
  for (Material& mat : scene.materials)
    if (mat.transparent) {
      mat.color = color;
      mat.alpha = alpha;
      mat.inv_half_size = 0;
    }
}

namespace {

float distance_to(Vec3 eye, Vec3 p) { return length(p - eye); }

// Permutes a mesh's triangles (index triples) into `order`.
void permute_triangles(Mesh& mesh, const std::vector<size_t>& order) {
  std::vector<uint32_t> out(mesh.indices.size());
  for (size_t i = 0; i < order.size(); ++i)
    std::copy_n(mesh.indices.begin() + 3 * order[i], 3, out.begin() + 3 * i);
  mesh.indices = std::move(out);
}

template <class T>
void shuffle(std::vector<T>& v, Random& rng) {
  for (size_t i = v.size(); i > 1; --i) {
    const size_t j = std::min(i - 1, size_t(rng.uniform() * float(i)));
    std::swap(v[i - 1], v[j]);
  }
}

}  // namespace

void apply_order(Scene& scene, Order order, uint64_t seed) {
  if (order == Order::kBuilt) return;
  // Opaque draws keep their place in front; only the transparent ones are reordered.
  auto mid = std::stable_partition(scene.meshes.begin(), scene.meshes.end(),
                                   [&](const Mesh& m) { return !scene.is_transparent(m); });
  std::vector<Mesh> transparent(std::make_move_iterator(mid),
                                std::make_move_iterator(scene.meshes.end()));
  scene.meshes.erase(mid, scene.meshes.end());
  const Vec3 eye = scene.camera.eye;
  const float sign = order == Order::kFarToNear ? -1.0f : 1.0f;
  Random rng(seed);
  // Triangles inside each draw; `draws` keeps them as authored.
  if (order != Order::kDraws) {
    for (Mesh& mesh : transparent) {
      std::vector<size_t> tris(mesh.triangles());
      std::iota(tris.begin(), tris.end(), size_t(0));
      if (order == Order::kShuffled) {
        shuffle(tris, rng);
      } else {
        std::vector<float> key(tris.size());
        for (size_t t = 0; t < tris.size(); ++t) {
          Vec3 c{};
          for (int k = 0; k < 3; ++k) c = c + mesh.vertices[mesh.indices[3 * t + k]].position;
          key[t] = sign * distance_to(eye, c * (1.0f / 3.0f));
        }
        std::stable_sort(tris.begin(), tris.end(),
                         [&](size_t a, size_t b) { return key[a] < key[b]; });
      }
      permute_triangles(mesh, tris);
    }
  }
  if (order == Order::kShuffled || order == Order::kDraws) {
    shuffle(transparent, rng);
  } else {
    std::vector<std::pair<float, size_t>> key;
    for (size_t i = 0; i < transparent.size(); ++i)
      key.push_back({sign * distance_to(eye, mesh_bounds(transparent[i]).center()), i});
    std::stable_sort(key.begin(), key.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Mesh> sorted;
    for (const auto& [k, i] : key) sorted.push_back(std::move(transparent[i]));
    transparent = std::move(sorted);
  }
  for (Mesh& m : transparent) scene.meshes.push_back(std::move(m));
}

}  // namespace oit
