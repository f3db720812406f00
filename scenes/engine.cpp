// Transparency that engines meet and the other scenes do not cover, modeled no more than the
// comparison needs: a particle cloud (heavy overdraw of faint quads), foliage or hair cards
// (thin strips crossing each other) and a glass case (a few large, nearly opaque layers over
// colored content). In each, layers differ in color, so the order they are composited in shows.
#include <algorithm>
#include <cmath>
#include <string>

#include "scenes/catalog.hpp"
#include "scenes/geometry.hpp"

namespace oit {
namespace {

constexpr int kGroups = 8;  // draws per scene: one color each

// Camera-facing quads in a cloud, denser at its core, in kGroups colors from fire to smoke.
Scene build_particles(const SceneParams& p) {
  const int count = int(p.at("count"));
  const float alpha = float(p.at("alpha")), size = float(p.at("size"));
  Scene s;
  s.camera = {.eye = {0, 0.4f, 4.0f},
              .target = {0, 0.2f, 0},
              .fov_y = 0.8f,
              .z_near = 0.1f,
              .z_far = 20.0f};
  const Vec3 forward = normalize(s.camera.target - s.camera.eye);
  const Vec3 right = normalize(cross(forward, s.camera.up)), up = cross(right, forward);
  Random rng(31);
  std::vector<Mesh> groups(kGroups);
  for (int g = 0; g < kGroups; ++g) {
    const uint32_t m = add_material(s, {.name = "particles" + std::to_string(g),
                                        .color = hue(0.02f + 0.6f * float(g) / kGroups),
                                        .alpha = alpha,
                                        .transparent = true});
    groups[size_t(g)] = {.name = "particles" + std::to_string(g), .material = m};
  }
  for (int i = 0; i < count; ++i) {
    // The product of two uniforms leans towards the center: a core and a thinner halo.
    Vec3 c = rng.in_box({-1, -1, -1}, {1, 1, 1}) * rng.uniform(0.2f, 1.0f);
    c.y = c.y * 0.8f + 0.2f;
    const float h = size * rng.uniform(0.5f, 1.5f);
    const int g = std::min(kGroups - 1, int(length(c) * kGroups));  // hotter at the core
    // Each particle rolled at random about the view axis, as particle systems draw them.
    const float roll = rng.uniform(0, 1.5708f);
    const Vec3 u = right * std::cos(roll) + up * std::sin(roll);
    const Vec3 v = up * std::cos(roll) - right * std::sin(roll);
    append_quad(groups[size_t(g)], c, u * h, v * h);
  }
  for (Mesh& m : groups)
    if (!m.indices.empty()) s.meshes.push_back(std::move(m));
  return s;
}

// Long thin strips leaning out of a tuft, crossing each other, over an opaque ground.
Scene build_foliage(const SceneParams& p) {
  const int count = int(p.at("count"));
  const float alpha = float(p.at("alpha"));
  Scene s;
  Random rng(17);
  std::vector<Mesh> groups(kGroups);
  for (int g = 0; g < kGroups; ++g) {
    const uint32_t m = add_material(s, {.name = "cards" + std::to_string(g),
                                        .color = hue(0.12f + 0.25f * float(g) / kGroups),
                                        .alpha = alpha,
                                        .transparent = true});
    groups[size_t(g)] = {.name = "cards" + std::to_string(g), .material = m};
  }
  for (int i = 0; i < count; ++i) {
    const float yaw = rng.uniform(0, 6.2832f), lean = rng.uniform(0.1f, 0.7f);
    const Vec3 base{rng.uniform(-0.4f, 0.4f), 0, rng.uniform(-0.4f, 0.4f)};
    const Vec3 along =
        normalize({std::sin(lean) * std::cos(yaw), std::cos(lean), std::sin(lean) * std::sin(yaw)});
    const Vec3 across = normalize(cross(along, {std::cos(yaw + 1.3f), 0, std::sin(yaw + 1.3f)}));
    const float length = rng.uniform(0.8f, 1.6f), width = rng.uniform(0.03f, 0.08f);
    append_quad(groups[size_t(i % kGroups)], base + along * (0.5f * length), across * width,
                along * (0.5f * length));
  }
  for (Mesh& m : groups)
    if (!m.indices.empty()) s.meshes.push_back(std::move(m));
  const Bounds b = s.bounds();
  add_floor(s, b);
  frame_camera(s, b, {0.2f, 0.25f, 1.0f});
  return s;
}

// A case of six nearly opaque panes around transparent colored spheres on an opaque stand.
Scene build_glass(const SceneParams& p) {
  const int count = int(p.at("count"));
  const float alpha = float(p.at("alpha"));
  Scene s;
  Random rng(23);
  const uint32_t pane = add_material(
      s, {.name = "glass", .color = {0.75f, 0.88f, 0.95f}, .alpha = alpha, .transparent = true});
  add_box(s, add_material(s, {.name = "stand", .color = {0.35f, 0.25f, 0.2f}}),
          {-1.1f, -0.1f, -0.7f}, {1.1f, 0.0f, 0.7f}, "stand");
  for (int i = 0; i < count; ++i) {
    const uint32_t m = add_material(s, {.name = "content" + std::to_string(i),
                                        .color = hue(float(i) / float(count)),
                                        .alpha = 0.5f,
                                        .transparent = true});
    const Vec3 c = rng.in_box({-0.7f, 0.35f, -0.3f}, {0.7f, 0.8f, 0.3f});
    add_sphere(s, m, c, rng.uniform(0.2f, 0.35f), 24, 32, "content" + std::to_string(i));
  }
  // The panes as separate quads (one draw), so each face is its own layer.
  Mesh glass{.name = "case", .material = pane};
  const Vec3 c{0, 0.6f, 0}, h{1.0f, 0.6f, 0.6f};
  append_quad(glass, c + Vec3{0, 0, h.z}, {h.x, 0, 0}, {0, h.y, 0});
  append_quad(glass, c - Vec3{0, 0, h.z}, {h.x, 0, 0}, {0, h.y, 0});
  append_quad(glass, c + Vec3{h.x, 0, 0}, {0, 0, h.z}, {0, h.y, 0});
  append_quad(glass, c - Vec3{h.x, 0, 0}, {0, 0, h.z}, {0, h.y, 0});
  append_quad(glass, c + Vec3{0, h.y, 0}, {h.x, 0, 0}, {0, 0, h.z});
  append_quad(glass, c - Vec3{0, h.y - 0.01f, 0}, {h.x, 0, 0}, {0, 0, h.z});
  s.meshes.push_back(std::move(glass));
  const Bounds b = s.bounds();
  add_floor(s, b);
  frame_camera(s, b, {0.45f, 0.35f, 1.0f});
  return s;
}

}  // namespace

OIT_REGISTER_SCENE({.name = "particles",
                    .summary = "a cloud of small camera-facing quads at low alpha: heavy overdraw",
                    .params = {{"count", 2000, 1, 200000, "particles", kInteger},
                               {"alpha", 0.15, 0, 1, "alpha of every particle"},
                               {"size", 0.08, 0.005, 1, "half-size of a particle"}},
                    .build = build_particles});
OIT_REGISTER_SCENE({.name = "foliage",
                    .summary = "thin alpha-blended cards (foliage, hair) crossing each other",
                    .params = {{"count", 300, 1, 100000, "cards", kInteger},
                               {"alpha", 0.6, 0, 1, "alpha of every card"}},
                    .build = build_foliage});
OIT_REGISTER_SCENE({.name = "glass",
                    .summary = "a case of six nearly opaque panes over transparent colored content",
                    .params = {{"count", 5, 0, 64, "spheres inside the case", kInteger},
                               {"alpha", 0.7, 0, 1, "alpha of the panes"}},
                    .build = build_glass});

}  // namespace oit
