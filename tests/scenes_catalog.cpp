#include <gtest/gtest.h>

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

TEST(SceneCatalogTest, ValidateRejectsBadIndices) {
  Scene s = make_scene("quads");
  s.meshes[0].indices[0] = 99999;
  EXPECT_THROW(s.validate(), std::runtime_error);
}

}  // namespace
}  // namespace oit
