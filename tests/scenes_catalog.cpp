#include <gtest/gtest.h>

#include <algorithm>

#include "scenes/catalog.hpp"

namespace oit {
namespace {

TEST(SceneCatalogTest, BuildsQuads) {
  const Scene s = make_scene("quads");
  EXPECT_EQ(s.name, "quads");
  EXPECT_GT(s.triangles(true), 10u);
  EXPECT_GT(s.triangles(false), 0u);
}

TEST(SceneCatalogTest, UnknownNamesAndParametersAreErrors) {
  EXPECT_THROW(make_scene("no-such-scene"), std::invalid_argument);
  EXPECT_THROW(make_scene("quads:nope=1"), std::invalid_argument);
}

TEST(SceneCatalogTest, ReverseDrawOrderKeepsGeometry) {
  Scene a = make_scene("quads");
  Scene b = a;
  b.reverse_draw_order();
  EXPECT_EQ(a.triangles(true), b.triangles(true));
  EXPECT_NE(a.meshes.back().name, b.meshes.back().name);
  b.reverse_draw_order();
  for (size_t i = 0; i < a.meshes.size(); ++i) EXPECT_EQ(a.meshes[i].indices, b.meshes[i].indices);
}

// Every built-in scene takes palette and order; the default order is a seeded shuffle of the
// transparent draws and of the triangles inside each, keeping the geometry.
TEST(SceneCatalogTest, OrdersKeepTheGeometryAndSortByDistance) {
  const Scene built = make_scene("intersecting:order=built");
  const Scene shuffled = make_scene("intersecting");
  const Scene near = make_scene("intersecting:order=near-to-far");
  EXPECT_EQ(built.triangles(true), shuffled.triangles(true));
  const Scene again = make_scene("intersecting");  // seeded: the same order every time
  for (size_t i = 0; i < shuffled.meshes.size(); ++i)
    EXPECT_EQ(shuffled.meshes[i].indices, again.meshes[i].indices);
  bool moved = false;
  for (size_t i = 0; i < built.meshes.size(); ++i)
    moved |= built.meshes[i].indices != shuffled.meshes[i].indices;
  EXPECT_TRUE(moved);
  auto first_depth = [](const Scene& s, const Mesh& m) {
    Vec3 c{};
    for (int k = 0; k < 3; ++k) c = c + m.vertices[m.indices[k]].position;
    return length(c * (1.0f / 3.0f) - s.camera.eye);
  };
  for (const Mesh& m : near.meshes) {
    Vec3 c{};
    const size_t last = m.indices.size() - 3;
    for (int k = 0; k < 3; ++k) c = c + m.vertices[m.indices[last + k]].position;
    EXPECT_LE(first_depth(near, m), length(c * (1.0f / 3.0f) - near.camera.eye)) << m.name;
  }
}

// order=draws shuffles the transparent draws and keeps each one's triangles as built; it is the
// default of the authored meshes (teapot, dragon), so their names leave it out.
TEST(SceneCatalogTest, DrawsOrderShufflesDrawsAndKeepsTheirTriangles) {
  const Scene built = make_scene("many-draws:count=20,order=built");
  const Scene draws = make_scene("many-draws:count=20,order=draws");
  ASSERT_EQ(built.meshes.size(), draws.meshes.size());
  bool moved = false;
  for (size_t i = 0; i < draws.meshes.size(); ++i) {
    moved |= built.meshes[i].name != draws.meshes[i].name;
    auto same = std::find_if(built.meshes.begin(), built.meshes.end(),
                             [&](const Mesh& m) { return m.name == draws.meshes[i].name; });
    ASSERT_NE(same, built.meshes.end());
    EXPECT_EQ(same->indices, draws.meshes[i].indices) << same->name;
  }
  EXPECT_TRUE(moved);
  EXPECT_EQ(make_scene("teapot:tess=2").name, "teapot:tess=2");
  EXPECT_EQ(make_scene("teapot:tess=2,order=shuffled").name, "teapot:order=shuffled,tess=2");
  const Scene teapot = make_scene("teapot:tess=2");
  const Scene authored = make_scene("teapot:tess=2,order=built");
  for (size_t i = 0; i < teapot.meshes.size(); ++i)
    if (teapot.is_transparent(teapot.meshes[i])) {
      auto same = std::find_if(authored.meshes.begin(), authored.meshes.end(),
                               [&](const Mesh& m) { return m.name == teapot.meshes[i].name; });
      ASSERT_NE(same, authored.meshes.end());
      EXPECT_EQ(same->indices, teapot.meshes[i].indices);
    }
  EXPECT_NE(make_scene("teapot:tess=2,order=shuffled").meshes.back().indices,
            authored.meshes.back().indices);
}

TEST(SceneCatalogTest, UniformPaletteIsOneColor) {
  const Scene s = make_scene("many-draws:count=20,palette=uniform");
  for (const Material& m : s.materials)
    if (m.transparent) {
      EXPECT_EQ(m.color, s.materials[s.meshes.back().material].color);
      EXPECT_EQ(m.inv_half_size, 0.0f);
    }
  EXPECT_GT(make_scene("teapot:tess=2").materials[0].inv_half_size, 0.0f);  // varied
}

TEST(SceneCatalogTest, ValidateRejectsBadIndices) {
  Scene s = make_scene("quads");
  s.meshes[0].indices[0] = 99999;
  EXPECT_THROW(s.validate(), std::runtime_error);
}

}  // namespace
}  // namespace oit
