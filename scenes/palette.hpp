// What every built-in scene takes besides its own parameters (the catalog adds them to each):
// the palette its transparent surfaces are colored with, and the order its transparent draws,
// and the triangles inside each, are submitted in.
#pragma once

#include <cstdint>

#include "scenes/scene.hpp"

namespace oit {

// uniform: one color and alpha for every transparent surface (the talk's pictures);
// varied: distinct colors and opacities that change through depth, so a wrong compositing order
// shows (meshes: hue and alpha over the object's space; stress scenes: their per-draw colors).
enum class Palette { kUniform = 0, kVaried = 1 };
// shuffled (seeded): the draws and the triangles inside each, an order a GPU could deliver,
// flattering no method; near-to-far and far-to-near from the scene's camera (draws by their
// center, triangles by their centroid); built: the order the builder made; draws (seeded): the
// draws shuffled, each mesh's triangles as authored (the triangle locality a real asset has,
// which rasterizing a fully shuffled mesh loses).
enum class Order { kShuffled = 0, kNearToFar = 1, kFarToNear = 2, kBuilt = 3, kDraws = 4 };

// Makes `material` vary over the space of the meshes that use it: the hue turns by `hue_turns`
// per half-size from `hue` at their center, and alpha swings by `alpha_swing` around its own.
void vary_material(Scene& scene, uint32_t material, float hue, float hue_turns, float alpha_swing);
void apply_palette(Scene& scene, Palette palette);
void apply_order(Scene& scene, Order order, uint64_t seed = 1);

}  // namespace oit
