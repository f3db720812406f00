// The shadowing scene: the catalog's scene, its floor swapped for a room that bounces light, and
// the blockers (every other mesh) that animation turns.
#include <algorithm>
#include <cmath>

#include "scenes/geometry.hpp"
#include "shadowing/session.hpp"

namespace oit {

const std::vector<Knob>& shadow_knobs() {
  static const std::vector<Knob> knobs = {
      {"grid", 64, 4, 256, "cells along the grid's longest side (cubic cells)", {16, 32, 64, 128}},
      {"rsm", 512, 16, 4096, "reflective shadow map texels a side", {128, 256, 512, 1024}},
      {"samples",
       16,
       1,
       int(shaderio::kShadowMaxSamples),
       "RSM samples (shadow rays) per pixel",
       {4, 8, 16, 32}},
      {"ray",
       100,
       1,
       100,
       "ray length bound, percent of the scene's diagonal (100: none)",
       {10, 25, 50, 100}},
      {"nodes", 0, 1, 1 << 20, "node pool in thousands of cell entries", {}, {{"auto", 0}}},
  };
  return knobs;
}

const std::vector<std::string>& shadow_passes() {
  static const std::vector<std::string> passes = {"gbuffer",  "rsm",  "grid build",
                                                  "indirect", "rays", "composite"};
  return passes;
}

size_t ShadowScene::blocker_triangles() const {
  size_t n = 0;
  for (size_t i : blockers) n += scene.meshes[i].triangles();
  return n;
}

ShadowScene make_shadow_scene(Scene scene, bool animated) {
  ShadowScene s;
  std::erase_if(scene.meshes, [](const Mesh& m) { return m.name == "floor"; });
  if (scene.meshes.empty()) throw std::invalid_argument("shadow: the scene has no blockers");
  const Bounds b = scene.bounds();
  for (size_t i = 0; i < scene.meshes.size(); ++i) s.blockers.push_back(i);
  // The room: a floor under the blockers and walls behind them and to their left (the light
  // comes from +x, +y, +z), each lit and bouncing its color onto the blockers and the floor.
  const Vec3 size = b.hi - b.lo;
  const float reach = 0.6f * std::fmax(size.x, std::fmax(size.y, size.z));
  const Vec3 lo{b.lo.x - reach, b.lo.y - 0.01f * size.y, b.lo.z - reach};
  const Vec3 hi{b.hi.x + reach, b.hi.y + 0.6f * size.y, b.hi.z + reach};
  const Vec3 c = (lo + hi) * 0.5f, half = (hi - lo) * 0.5f;
  const uint32_t floor = add_material(scene, {.name = "floor", .color = {0.60f, 0.58f, 0.55f}});
  const uint32_t red = add_material(scene, {.name = "wall", .color = {0.85f, 0.25f, 0.20f}});
  const uint32_t blue = add_material(scene, {.name = "wall", .color = {0.25f, 0.45f, 0.85f}});
  add_quad(scene, floor, {c.x, lo.y, c.z}, {half.x, 0, 0}, {0, 0, half.z}, "floor");
  add_quad(scene, red, {c.x, c.y, lo.z}, {half.x, 0, 0}, {0, half.y, 0}, "wall");
  add_quad(scene, blue, {lo.x, c.y, c.z}, {0, 0, half.z}, {0, half.y, 0}, "wall");
  s.pivot = b.center();
  s.grid = b;
  if (animated) {  // the cylinder about the pivot's vertical that the blockers sweep
    float r = 0;
    for (size_t i : s.blockers)
      for (const Vertex& v : scene.meshes[i].vertices)
        r = std::fmax(r, std::hypot(v.position.x - s.pivot.x, v.position.z - s.pivot.z));
    s.grid.lo = {s.pivot.x - r, b.lo.y, s.pivot.z - r};
    s.grid.hi = {s.pivot.x + r, b.hi.y, s.pivot.z + r};
  }
  for (size_t i : s.blockers) s.resting.push_back(scene.meshes[i]);
  s.scene = std::move(scene);
  return s;
}

void turn_blockers(ShadowScene& s, float radians) {
  const Mat4 m = translate(s.pivot) * rotate({0, 1, 0}, radians) * translate(-s.pivot);
  for (size_t k = 0; k < s.blockers.size(); ++k) {
    Mesh mesh = s.resting[k];
    transform_mesh(mesh, m);
    s.scene.meshes[s.blockers[k]] = std::move(mesh);
  }
}

std::vector<shaderio::vec4> blocker_corners(const ShadowScene& s) {
  std::vector<shaderio::vec4> out;
  out.reserve(s.blocker_triangles() * 3);
  for (size_t i : s.blockers)
    for (uint32_t index : s.scene.meshes[i].indices) {
      const Vec3 p = s.scene.meshes[i].vertices[index].position;
      out.push_back({p.x, p.y, p.z, 1.0f});
    }
  return out;
}

double ShadowResult::pass_ms(const std::string& name) const {
  for (const PassTime& p : passes)
    if (p.name == name) return p.ms;
  return 0;
}

double ShadowResult::rays_per_s() const {
  const double ms = pass_ms("rays");
  return ms > 0 ? double(rays_cast) / (ms * 1e-3) : 0.0;
}

double ShadowResult::triangles_per_s() const {
  const double ms = pass_ms("grid build");
  return ms > 0 ? double(triangles_inserted) / (ms * 1e-3) : 0.0;
}

std::vector<std::pair<std::string, double>> ShadowResult::counters() const {
  std::vector<std::pair<std::string, double>> c = {
      {"gpu_ms", gpu_ms},
      {"fps", gpu_ms > 0 ? 1000.0 / gpu_ms : 0.0},
      {"cpu_ms", cpu_ms},
      {"grid", double(knobs.at("grid"))},
      {"grid_x", double(grid_dims[0])},
      {"grid_y", double(grid_dims[1])},
      {"grid_z", double(grid_dims[2])},
      {"rsm_size", double(knobs.at("rsm"))},
      {"samples", double(knobs.at("samples"))},
      {"ray_bound", double(knobs.at("ray"))},
      {"animate_degrees", double(animate_degrees)},
      {"rays_cast", double(rays_cast)},
      {"rays_blocked", double(rays_blocked)},
      {"pixels_unfinished", double(pixels_unfinished)},
      {"rays_per_s", rays_per_s()},
      {"tri_tests", double(tri_tests)},
      {"cells_visited", double(cells_visited)},
      {"triangles", double(triangles)},
      {"blocker_triangles", double(blocker_triangles)},
      {"triangles_inserted", double(triangles_inserted)},
      {"triangles_per_s", triangles_per_s()},
      {"cell_entries", double(cell_entries)},
      {"node_capacity", double(node_capacity)},
      {"nodes_dropped", double(nodes_dropped)},
      {"cells", double(lists.cells)},
      {"cells_occupied", double(lists.occupied)},
      {"list_mean", lists.mean},
      {"list_max", double(lists.max)},
      {"bytes", double(memory.total())},
  };
  for (const PassTime& p : passes) c.emplace_back("pass_" + counter_name(p.name) + "_ms", p.ms);
  c.emplace_back("pass_untimed_ms", untimed_ms);
  for (size_t i = 0; i < lists.histogram.size(); ++i)
    c.emplace_back("list_hist_" + std::to_string(i == 0 ? 0 : 1u << (i - 1)),
                   double(lists.histogram[i]));
  for (const auto& [purpose, bytes] : memory.items)
    c.emplace_back("bytes_" + counter_name(purpose), double(bytes));
  return c;
}

}  // namespace oit
