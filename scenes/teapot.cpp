// teapot: the Utah teapot, tessellated from Newell's 32 bicubic Bezier patches (public domain
// data, scenes/assets/teapot.txt, embedded at build time). Transparent, over an opaque floor.
#include <charconv>
#include <sstream>
#include <stdexcept>

#include "scenes/catalog.hpp"
#include "scenes/geometry.hpp"
#include "scenes/palette.hpp"

namespace oit {

extern const char* const kTeapotPatches;  // generated from scenes/assets/teapot.txt

namespace {

struct Patches {
  std::vector<std::array<int, 16>> patches;  // 1-based control point indices
  std::vector<Vec3> points;
};

Patches parse_patches() {
  std::istringstream in(kTeapotPatches);
  Patches p;
  std::string line;
  auto numbers = [](const std::string& l) {
    std::vector<double> v;
    std::istringstream s(l);
    std::string item;
    while (std::getline(s, item, ',')) v.push_back(std::stod(item));
    return v;
  };
  std::getline(in, line);
  const int patch_count = std::stoi(line);
  for (int i = 0; i < patch_count && std::getline(in, line); ++i) {
    const auto v = numbers(line);
    std::array<int, 16> idx{};
    for (int k = 0; k < 16; ++k) idx[k] = int(v.at(k));
    p.patches.push_back(idx);
  }
  std::getline(in, line);
  const int point_count = std::stoi(line);
  for (int i = 0; i < point_count && std::getline(in, line); ++i) {
    const auto v = numbers(line);
    // Newell's data is z-up; oitbench is y-up.
    p.points.push_back({float(v.at(0)), float(v.at(2)), -float(v.at(1))});
  }
  return p;
}

Vec3 bezier(const Vec3 c[4], float t) {
  const float s = 1 - t;
  return c[0] * (s * s * s) + c[1] * (3 * s * s * t) + c[2] * (3 * s * t * t) + c[3] * (t * t * t);
}

Scene build_teapot(const SceneParams& params) {
  static const Patches data = parse_patches();
  const int n = int(params.at("tess"));
  Scene s;
  const uint32_t glass = add_material(
      s, {.name = "teapot", .color = {0.95f, 0.55f, 0.20f}, .alpha = 0.5f, .transparent = true});
  Mesh mesh{.name = "teapot", .material = glass};
  for (const auto& patch : data.patches) {
    const uint32_t base = uint32_t(mesh.vertices.size());
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        Vec3 rows[4];
        for (int r = 0; r < 4; ++r) {
          Vec3 c[4];
          for (int k = 0; k < 4; ++k) c[k] = data.points.at(size_t(patch[r * 4 + k] - 1));
          rows[r] = bezier(c, float(j) / float(n));
        }
        mesh.vertices.push_back({bezier(rows, float(i) / float(n)), {}});
      }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const uint32_t a = base + uint32_t(i * (n + 1) + j), b = a + uint32_t(n + 1);
        mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
      }
  }
  compute_smooth_normals(mesh);
  s.meshes.push_back(std::move(mesh));
  vary_material(s, glass, 0.08f, 0.45f, 0.25f);  // from its orange; palette=uniform undoes it
  const Bounds b = s.bounds();
  add_floor(s, b);
  frame_camera(s, b, {0.3f, 0.45f, 1.0f});
  return s;
}

}  // namespace

OIT_REGISTER_SCENE({.name = "teapot",
                    .summary = "the Utah teapot from Newell's Bezier patches, transparent",
                    .params = {{"tess", 10, 1, 64, "grid per patch: 64 x tess^2 triangles",
                                kInteger}},
                    .build = build_teapot,
                    .order = Order::kDraws});

}  // namespace oit
