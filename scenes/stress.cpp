// Stress scenes, each aimed at a way OIT methods fail: depth complexity (layers), no primitive
// order at all (intersecting), many draws (many-draws), equal depths (coplanar), and the two
// ends of alpha (faint, dense).
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "scenes/catalog.hpp"
#include "scenes/geometry.hpp"

namespace oit {
namespace {

// n screen-filling planes facing the camera: exactly n fragments at every pixel. `spacing`
// scales the gaps between all but the farthest plane (clustered: packed in front of it). The
// nearest `tied` planes are drawn twice, as separate draws: exactly equal depths, on any device.
Scene build_planes(int n, float alpha, float spacing, int tied = 0) {
  Scene s;
  s.camera = {.eye = {0, 0, 0},
              .target = {0, 0, -1},
              .fov_y = 0.8f,
              .z_near = 0.5f,
              .z_far = 2.0f + 0.1f * float(n)};
  for (int i = 0; i < n; ++i) {
    const float d = 1.0f + 0.1f * (i == n - 1 ? float(i) : spacing * float(i));
    // Wide enough for aspect ratios up to 3:1 at this field of view.
    const float half = d * std::tan(0.4f) * 3.5f;
    const uint32_t m =
        add_material(s, {.name = "layer" + std::to_string(i),
                         .color = hue(float(i) * 0.618034f - std::floor(float(i) * 0.618034f)),
                         .alpha = alpha,
                         .transparent = true});
    for (int copy = 0; copy < (i < tied ? 2 : 1); ++copy)
      add_quad(s, m, {0, 0, -d}, {half, 0, 0}, {0, half, 0},
               "layer" + std::to_string(i) + (copy ? " again" : ""));
  }
  return s;
}

Scene build_layers(const SceneParams& p) {
  if (p.at("tied") > p.at("n"))
    throw std::invalid_argument(
        fmt::format("layers: tied={} is more than its n={} planes", p.at("tied"), p.at("n")));
  return build_planes(int(p.at("n")), float(p.at("alpha")), 1.0f, int(p.at("tied")));
}

Scene build_clustered(const SceneParams& p) {
  return build_planes(int(p.at("n")), float(p.at("alpha")), float(p.at("spacing")));
}

// Large triangles through a common volume: no order of primitives is right anywhere.
Scene build_intersecting(const SceneParams& p) {
  const int count = int(p.at("count"));
  Scene s;
  Random rng(7);
  const int groups = 8;
  for (int g = 0; g < groups; ++g) {
    const uint32_t m = add_material(s, {.name = "group" + std::to_string(g),
                                        .color = hue(float(g) / float(groups)),
                                        .alpha = 0.35f,
                                        .transparent = true});
    Mesh mesh{.name = "triangles" + std::to_string(g), .material = m};
    for (int t = g; t < count; t += groups) {
      const Vec3 c = rng.in_box({-0.3f, -0.3f, -0.3f}, {0.3f, 0.3f, 0.3f});
      for (int k = 0; k < 3; ++k)
        mesh.vertices.push_back({c + rng.in_box({-1, -1, -1}, {1, 1, 1}), {}});
      const uint32_t b = uint32_t(mesh.vertices.size() - 3);
      mesh.indices.insert(mesh.indices.end(), {b, b + 1, b + 2});
    }
    compute_smooth_normals(mesh);
    s.meshes.push_back(std::move(mesh));
  }
  const Bounds b = s.bounds();
  frame_camera(s, b, {0.2f, 0.3f, 1.0f});
  return s;
}

// Thousands of small boxes, one draw call each, in no particular order.
Scene build_many_draws(const SceneParams& p) {
  const int count = int(p.at("count"));
  Scene s;
  Random rng(11);
  for (int i = 0; i < count; ++i) {
    const uint32_t m = add_material(s, {.name = "box" + std::to_string(i),
                                        .color = hue(rng.uniform()),
                                        .alpha = 0.35f,
                                        .transparent = true});
    const Vec3 c = rng.in_box({-2, -1.2f, -2}, {2, 1.2f, 2});
    const float h = rng.uniform(0.04f, 0.12f);
    add_box(s, m, c - Vec3{h, h, h}, c + Vec3{h, h, h}, "box" + std::to_string(i));
  }
  const Bounds b = s.bounds();
  add_floor(s, b);
  frame_camera(s, b, {0.3f, 0.4f, 1.0f});
  return s;
}

// Overlapping quads in one plane: equal depths, ordered only by the techniques' tie-break.
Scene build_coplanar(const SceneParams& p) {
  const int count = int(p.at("count"));
  Scene s;
  Random rng(5);
  for (int i = 0; i < count; ++i) {
    const uint32_t m = add_material(s, {.name = "coplanar" + std::to_string(i),
                                        .color = hue(float(i) / float(count)),
                                        .alpha = 0.4f,
                                        .transparent = true});
    const Vec3 c{rng.uniform(-0.5f, 0.5f), rng.uniform(-0.3f, 0.3f), 0};
    add_quad(s, m, c, {rng.uniform(0.4f, 0.8f), 0, 0}, {0, rng.uniform(0.3f, 0.6f), 0},
             "coplanar" + std::to_string(i));
  }
  s.camera = {.eye = {1.2f, 0.8f, 2.2f},
              .target = {0, 0, 0},
              .fov_y = 0.9f,
              .z_near = 0.5f,
              .z_far = 10.0f};
  return s;
}

// Overlapping spheres and quads with one alpha: near 0 (faint) or near 1 (dense).
Scene scatter(float alpha, uint64_t seed) {
  Scene s;
  Random rng(seed);
  for (int i = 0; i < 24; ++i) {
    const uint32_t m = add_material(s, {.name = "m" + std::to_string(i),
                                        .color = hue(rng.uniform()),
                                        .alpha = alpha,
                                        .transparent = true});
    const Vec3 c = rng.in_box({-1, 0.2f, -1}, {1, 1.6f, 1});
    if (i % 3 == 0)
      add_quad(s, m, c,
               rotate({rng.uniform(-1, 1), 1, 0}, rng.uniform(0, 3)).transform_vector({0.6f, 0, 0}),
               {0, 0.5f, 0}, "quad" + std::to_string(i));
    else
      add_sphere(s, m, c, rng.uniform(0.25f, 0.5f), 16, 24, "sphere" + std::to_string(i));
  }
  const Bounds b = s.bounds();
  add_floor(s, b);
  frame_camera(s, b, {0.2f, 0.35f, 1.0f});
  return s;
}

}  // namespace

OIT_REGISTER_SCENE({.name = "layers",
                    .summary = "n screen-filling transparent planes: depth complexity exactly n",
                    .params = {{"n", 16, 1, 8192, "planes, and fragments per pixel", kInteger},
                               {"alpha", 0.2, 0, 1, "alpha of every plane"},
                               {"tied",
                                0,
                                0,
                                8192,
                                "the nearest planes drawn twice: equal "
                                "depths (fragments: n + tied)",
                                kInteger,
                                {},
                                false}},
                    .build = build_layers});
OIT_REGISTER_SCENE({.name = "clustered",
                    .summary = "layers with the nearer planes packed in front of a far one",
                    .params = {{"n", 8, 2, 256, "planes, and fragments per pixel", kInteger},
                               {"alpha", 0.2, 0, 1, "alpha of every plane"},
                               {"spacing", 0.05, 0.01, 1,
                                "gap between the nearer planes, "
                                "relative to layers' (1: no cluster)"}},
                    .build = build_clustered});
OIT_REGISTER_SCENE({.name = "intersecting",
                    .summary = "interpenetrating triangles: impossible to sort by primitive",
                    .params = {{"count", 96, 8, 100000, "triangles", kInteger}},
                    .build = build_intersecting});
OIT_REGISTER_SCENE({.name = "many-draws",
                    .summary = "thousands of small transparent boxes, one draw call each",
                    .params = {{"count", 4000, 1, 100000, "boxes (draw calls)", kInteger}},
                    .build = build_many_draws});
OIT_REGISTER_SCENE({.name = "coplanar",
                    .summary = "overlapping transparent quads in one plane: equal depths",
                    .params = {{"count", 8, 2, 1000, "quads", kInteger}},
                    .build = build_coplanar});
OIT_REGISTER_SCENE({.name = "faint",
                    .summary = "overlapping spheres and quads with alpha near 0",
                    .build = [](const SceneParams&) { return scatter(0.03f, 21); }});
OIT_REGISTER_SCENE({.name = "dense",
                    .summary = "overlapping spheres and quads with alpha near 1",
                    .build = [](const SceneParams&) { return scatter(0.95f, 21); }});

}  // namespace oit
