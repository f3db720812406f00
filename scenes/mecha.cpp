// mecha: a procedural stand-in for the talk's "Mecha" demo at its scale: about 602K triangles,
// about 254K of them transparent, over hundreds of meshes and draw calls. Each of 32 robots is
// built from simple solids and teapots; canopies, shields and tanks interpenetrate the opaque
// hulls. Deterministic.
#include <algorithm>

#include "scenes/catalog.hpp"
#include "scenes/geometry.hpp"

namespace oit {
namespace {

Scene build_mecha(const SceneParams& params) {
  const int units = int(params.at("units"));
  Scene s;
  Scene teapot_opaque = make_scene("teapot:tess=6");
  Scene teapot_glass = make_scene("teapot:tess=5");
  Random rng(1234);
  const uint32_t hull = add_material(s, {.name = "hull", .color = {0.55f, 0.58f, 0.62f}});
  const uint32_t joint = add_material(s, {.name = "joint", .color = {0.30f, 0.30f, 0.34f}});
  const uint32_t canopy = add_material(
      s, {.name = "canopy", .color = {0.30f, 0.70f, 0.95f}, .alpha = 0.45f, .transparent = true});
  const uint32_t shield = add_material(
      s, {.name = "shield", .color = {0.95f, 0.45f, 0.20f}, .alpha = 0.30f, .transparent = true});
  const uint32_t tank = add_material(
      s, {.name = "tank", .color = {0.50f, 0.95f, 0.40f}, .alpha = 0.55f, .transparent = true});
  auto add_teapot = [&](const Scene& src, uint32_t material, const Mat4& m, std::string name) {
    auto teapot = std::find_if(src.meshes.begin(), src.meshes.end(),
                               [&](const Mesh& m) { return src.is_transparent(m); });
    Mesh mesh = *teapot;  // the floor is not taken
    transform_mesh(mesh, m);
    mesh.material = material;
    mesh.name = std::move(name);
    s.meshes.push_back(std::move(mesh));
  };
  const int columns = 8;
  for (int u = 0; u < units; ++u) {
    const Vec3 at{float(u % columns) * 2.2f - 7.7f + rng.uniform(-0.3f, 0.3f), 0.0f,
                  -float(u / columns) * 2.6f + rng.uniform(-0.3f, 0.3f)};
    const std::string id = std::to_string(u);
    // Opaque: torso, head, legs, arms, and a teapot "weapon".
    add_sphere(s, hull, at + Vec3{0, 1.6f, 0}, 0.55f, 40, 48, "torso" + id);
    add_sphere(s, hull, at + Vec3{0, 2.35f, 0}, 0.25f, 24, 32, "head" + id);
    for (float side : {-1.0f, 1.0f}) {
      add_cylinder(s, joint, at + Vec3{side * 0.28f, 0, 0}, 0.14f, 1.2f, 32, 16, "leg" + id);
      add_cylinder(s, joint, at + Vec3{side * 0.7f, 1.0f, 0}, 0.09f, 0.9f, 24, 12, "arm" + id);
    }
    add_teapot(teapot_opaque, hull,
               translate(at + Vec3{0.85f, 1.3f, 0.25f}) * rotate({0, 1, 0}, rng.uniform(0, 6.28f)) *
                   scale({0.12f, 0.12f, 0.12f}),
               "weapon" + id);
    // Transparent, interpenetrating the hull: canopy over the torso, two shields, a tank.
    add_sphere(s, canopy, at + Vec3{0, 1.95f, 0.2f}, 0.5f, 36, 48, "canopy" + id);
    add_sphere(s, shield, at + Vec3{-0.6f, 1.4f, 0.35f}, 0.45f, 24, 32, "shield" + id);
    add_sphere(s, shield, at + Vec3{0.6f, 1.4f, 0.35f}, 0.45f, 24, 32, "shield" + id);
    add_teapot(teapot_glass, tank,
               translate(at + Vec3{0, 1.5f, -0.45f}) * rotate({0, 1, 0}, rng.uniform(0, 6.28f)) *
                   scale({0.2f, 0.2f, 0.2f}),
               "tank" + id);
  }
  const Bounds b = s.bounds();
  add_floor(s, b);
  frame_camera(s, b, {0.0f, 0.45f, 1.0f});
  return s;
}

}  // namespace

OIT_REGISTER_SCENE(
    {.name = "mecha",
     .summary = "procedural robots at the talk's Mecha scale (602K tris, 254K transparent)",
     .params = {{"units", 32, 1, 256, "robots; 32 gives the talk's triangle counts", kInteger}},
     .build = build_mecha});

}  // namespace oit
