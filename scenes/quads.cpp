// quads: overlapping and mutually intersecting transparent quads of different colors and alphas
// over an opaque ground, some behind an opaque pillar. Small, and hard enough to need sorting:
// draw order is not depth order, and intersecting quads have no correct primitive order at all.
#include "scenes/catalog.hpp"

namespace oit {
namespace {

Scene build_quads(const SceneParams&) {
  Scene s;
  s.camera = {.eye = {0.0f, 1.7f, 5.2f},
              .target = {0.0f, 0.9f, 0.0f},
              .fov_y = 0.9f,
              .z_near = 0.5f,
              .z_far = 40.0f};
  const uint32_t ground = add_material(s, {.name = "ground", .color = {0.55f, 0.52f, 0.48f}});
  const uint32_t pillar = add_material(s, {.name = "pillar", .color = {0.35f, 0.40f, 0.55f}});
  add_quad(s, ground, {0, 0, 0}, {12, 0, 0}, {0, 0, -12}, "ground");
  add_box(s, pillar, {0.9f, 0.0f, 0.2f}, {1.5f, 2.2f, 0.8f}, "pillar");

  struct Q {
    Vec3 color;
    float alpha;
    Vec3 center;
    Vec3 axis;
    float angle;
    float w, h;
  };
  // Listed far to near and back again, so draw order is not depth order.
  const Q quads[] = {
      {{0.95f, 0.20f, 0.15f}, 0.55f, {-0.6f, 1.0f, -1.2f}, {0, 1, 0}, 0.35f, 1.2f, 0.8f},
      {{0.15f, 0.85f, 0.25f}, 0.45f, {0.3f, 1.1f, 0.4f}, {0, 1, 0}, -0.5f, 1.0f, 0.7f},
      {{0.20f, 0.35f, 0.95f}, 0.60f, {0.0f, 0.9f, -0.4f}, {0, 1, 0}, 0.9f, 1.3f, 0.6f},
      {{0.95f, 0.85f, 0.10f}, 0.35f, {-0.9f, 0.8f, 0.9f}, {1, 0, 0}, 0.6f, 0.7f, 0.7f},
      {{0.80f, 0.20f, 0.90f}, 0.50f, {0.7f, 1.4f, -2.0f}, {0, 0, 1}, 0.3f, 1.1f, 0.9f},
      {{0.10f, 0.90f, 0.90f}, 0.40f, {-0.2f, 1.6f, 1.5f}, {1, 1, 0}, 0.7f, 0.8f, 0.5f},
      {{0.95f, 0.55f, 0.10f}, 0.65f, {1.3f, 0.7f, -0.9f}, {0, 1, 0}, -1.1f, 0.9f, 0.6f},
      {{0.60f, 0.95f, 0.30f}, 0.30f, {-1.4f, 1.3f, -0.3f}, {0, 1, 1}, 0.5f, 0.9f, 0.9f},
      {{0.95f, 0.95f, 0.95f}, 0.25f, {0.1f, 0.6f, 0.8f}, {1, 0, 0}, -1.2f, 1.6f, 0.9f},
  };
  int i = 0;
  for (const Q& q : quads) {
    const uint32_t m = add_material(s, {.name = "glass" + std::to_string(i),
                                        .color = q.color,
                                        .alpha = q.alpha,
                                        .transparent = true});
    const Mat4 r = rotate(q.axis, q.angle);
    add_quad(s, m, q.center, r.transform_vector({q.w, 0, 0}), r.transform_vector({0, q.h, 0}),
             "quad" + std::to_string(i));
    ++i;
  }
  return s;
}

}  // namespace

OIT_REGISTER_SCENE({.name = "quads",
                    .summary = "intersecting transparent quads over a ground, behind a pillar",
                    .build = build_quads});

}  // namespace oit
