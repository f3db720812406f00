// The shadowing workload against its CPU reference: the same shadow rays (from the GPU's own
// G-buffer and RSM) tested against every blocker triangle without a grid agree with the grid's
// answer on at least 99.9% of rays, and every ray that disagrees passes within kEdgeEpsilon of
// a triangle's edge (floating-point tests differ there: llvmpipe fuses multiply-adds); the
// lighting image is within 2/255 on 99.9% of pixels. Also: overflow of the node pool is counted,
// the counters are observed, animation rebuilds the grid.
#include <bit>
#include <cmath>
#include <iostream>
#include <numbers>

#include "reference/visibility.hpp"
#include "scenes/catalog.hpp"
#include "scenes/geometry.hpp"
#include "shadowing/session.hpp"
#include "tests/gpu_test.hpp"

namespace oit::test::shadow_visibility {
namespace {

// Boxes over a floor, none touching another or the room: three square to the room and one
// turned about an oblique axis (sloped faces, whose bounding boxes span several cells). Their
// faces meet the light and the rays at angles: no grazing rays.
Scene boxes() {
  Scene s;
  const uint32_t m = add_material(s, {.name = "box", .color = {0.8f, 0.8f, 0.7f}});
  add_box(s, m, {-0.9f, 0.1f, -0.4f}, {-0.3f, 0.9f, 0.2f}, "box");
  add_box(s, m, {0.2f, 0.3f, -0.2f}, {0.7f, 0.6f, 0.5f}, "box");
  add_box(s, m, {-0.2f, 1.0f, 0.3f}, {0.3f, 1.2f, 0.6f}, "box");
  const size_t turned = add_box(s, m, {-0.2f, -0.2f, -0.2f}, {0.2f, 0.2f, 0.2f}, "box");
  transform_mesh(s.meshes[turned],
                 translate({0.9f, 1.0f, -0.3f}) * rotate(normalize({1.0f, 2.0f, 0.5f}), 0.7f));
  const Bounds b = s.bounds();
  add_floor(s, b);
  frame_camera(s, b, {0.3f, 0.5f, 1.0f});
  return s;
}

// In world units: a ten-thousandth of the test room's size (about 4 units).
constexpr float kEdgeEpsilon = 4e-4f;

struct Agreement {
  uint64_t rays = 0, disagree = 0, far_from_edges = 0, blocked = 0;
  float worst = 0;  // the largest edge margin among disagreeing rays
};

Agreement compare(const ShadowCapture& c, const std::vector<uint32_t>& cpu) {
  Agreement a;
  for (uint32_t y = 0; y < c.params.view.z; ++y)
    for (uint32_t x = 0; x < c.params.view.y; ++x) {
      const size_t p = size_t(y) * c.params.view.y + x;
      for (uint32_t i = 0; i < c.params.counts.z; ++i) {
        ShadowRay ray;
        const bool cast = cpu_shadow_ray(c, x, y, i, ray);
        const bool gpu_bit = c.masks[p] >> i & 1u, cpu_bit = cpu[p] >> i & 1u;
        if (!cast) {
          if (gpu_bit) ++a.disagree, ++a.far_from_edges;  // a ray the reference never cast
          continue;
        }
        ++a.rays;
        a.blocked += cpu_bit;
        if (gpu_bit == cpu_bit) continue;
        ++a.disagree;
        const float margin = edge_margin(c, ray);
        a.worst = std::max(a.worst, margin);
        if (margin > kEdgeEpsilon) ++a.far_from_edges;
      }
    }
  return a;
}

double fraction_within(const ImageRGBA8& a, const ImageRGBA8& b, int tolerance) {
  size_t ok = 0;
  for (size_t i = 0; i < a.pixels.size(); i += 4) {
    bool within = true;
    for (int k = 0; k < 3; ++k)
      within &= std::abs(int(a.pixels[i + k]) - int(b.pixels[i + k])) <= tolerance;
    ok += within;
  }
  return double(ok) / double(a.pixels.size() / 4);
}

uint64_t popcount(const std::vector<uint32_t>& masks) {
  uint64_t n = 0;
  for (uint32_t m : masks) n += uint64_t(std::popcount(m));
  return n;
}

// (grid, ray): cells a side, and the ray length bound (100: none).
class ShadowTest : public GpuTest, public ::testing::WithParamInterface<std::pair<int, int>> {};

INSTANTIATE_TEST_SUITE_P(Grids, ShadowTest,
                         ::testing::Values(std::pair{4, 100}, std::pair{16, 100},
                                           std::pair{64, 100}, std::pair{16, 25}),
                         [](const auto& info) {
                           return "grid" + std::to_string(info.param.first) + "_ray" +
                                  std::to_string(info.param.second);
                         });

TEST_P(ShadowTest, RaysAgreeWithEveryTriangleTestedWithoutAGrid) {
  const Extent extent{96, 72};
  const auto [grid, ray] = GetParam();
  ShadowSession session(gpu(), make_shadow_scene(boxes(), false),
                        {{"grid", grid}, {"ray", ray}, {"rsm", 128}, {"samples", 16}}, extent);
  const ShadowFrame frame = session.render(true);
  const ShadowResult r = session.finish({frame});
  const ShadowCapture c = session.capture();
  const std::vector<uint32_t> cpu = cpu_blocked_masks(c);
  const Agreement a = compare(c, cpu);
  ASSERT_GT(a.rays, 20000u);
  EXPECT_GT(a.blocked, a.rays / 50) << "the boxes block too little for the test to mean much";
  EXPECT_LE(a.disagree, a.rays / 1000) << a.disagree << " of " << a.rays << " rays disagree";
  EXPECT_EQ(a.far_from_edges, 0u) << "disagreeing rays far from any edge; the worst passes "
                                  << a.worst << " away";
  // The counters are the GPU's own: every ray it cast, every triangle it inserted.
  std::cout << "shadow: grid " << grid << ", ray " << ray << ": " << a.disagree << " of " << a.rays
            << " rays disagree (worst margin " << a.worst << "), " << a.blocked << " blocked, "
            << r.tri_tests << " triangle tests, " << r.cells_visited << " cells visited\n";
  EXPECT_NEAR(double(r.rays_cast), double(a.rays), double(a.rays) / 1000);
  EXPECT_EQ(r.rays_blocked, popcount(c.masks));
  EXPECT_EQ(r.pixels_unfinished, 0u);
  EXPECT_EQ(r.triangles_inserted, r.blocker_triangles);
  EXPECT_EQ(r.blocker_triangles, 48u);
  EXPECT_GT(r.cells_visited, r.rays_cast);
  // The grid culls: a fine one tests a ray against a few triangles, not all 48.
  if (grid >= 16) {
    EXPECT_LT(r.tri_tests, r.rays_cast * 8);
  }
  EXPECT_EQ(r.nodes_dropped, 0u);
  EXPECT_GT(r.rays_blocked, 0u);
  EXPECT_GT(r.tri_tests, 0u);
  EXPECT_NEAR(r.lists.mean * double(r.lists.occupied), double(r.cell_entries), 0.5);
  // The lighting image, composited on the CPU from the reference's rays.
  const Vec4 bg = boxes().background;
  const ImageRGBA8 lit = cpu_lighting(c, cpu, {bg.x, bg.y, bg.z});
  EXPECT_GE(fraction_within(lit, c.image, 2), 0.999);
  // One frame, so its pass times are its own: each pass took time, and the passes with the
  // stamp intervals no pass covers make up the frame clock.
  double passes_ms = 0;
  for (const PassTime& p : r.passes) {
    EXPECT_GT(p.ms, 0.0) << p.name;
    passes_ms += p.ms;
  }
  EXPECT_NEAR(passes_ms + r.untimed_ms, r.gpu_ms, 1e-6 * r.gpu_ms + 1e-9);
  ASSERT_EQ(r.passes.size(), 6u);
  EXPECT_EQ(r.passes[2].name, "grid build");
}

TEST_F(GpuTest, ShadowNodePoolOverflowIsCountedNeverSilent) {
  // Every (triangle, cell) entry the grid needs, from a pool that holds them all.
  ShadowSession ample(gpu(), make_shadow_scene(boxes(), false), {{"grid", 128}, {"samples", 4}},
                      Extent{64, 48});
  const ShadowResult all = ample.finish({ample.render(true)});
  ASSERT_EQ(all.nodes_dropped, 0u);
  ShadowSession session(gpu(), make_shadow_scene(boxes(), false),
                        {{"grid", 128}, {"nodes", 1}, {"samples", 4}}, Extent{64, 48});
  const ShadowResult r = session.finish({session.render(true)});
  EXPECT_EQ(r.node_capacity, 1000u);
  ASSERT_GT(all.cell_entries, r.node_capacity);
  EXPECT_EQ(r.nodes_dropped, all.cell_entries - r.node_capacity);
  EXPECT_LT(r.triangles_inserted, r.blocker_triangles);
  EXPECT_NEAR(r.lists.mean * double(r.lists.occupied), double(r.node_capacity), 0.5);
}

TEST_F(GpuTest, ShadowAnimationRebuildsTheGridEveryFrame) {
  ShadowSession session(gpu(), make_shadow_scene(boxes(), true), {{"grid", 32}, {"samples", 4}},
                        Extent{64, 48}, 10);
  const ShadowResult first = session.finish({session.render(true)});
  std::vector<std::string> recorded;  // what results files' context says of the frame
  for (const PassTime& p : first.passes) recorded.push_back(p.name);
  EXPECT_EQ(recorded, shadow_passes());
  session.animate(0.5f);
  const ShadowResult turned = session.finish({session.render(true)});
  EXPECT_FALSE(first.image == turned.image);
  EXPECT_EQ(turned.triangles_inserted, turned.blocker_triangles);
  EXPECT_EQ(turned.nodes_dropped, 0u);
  // The rays meet the turned blockers: the grid was built from them, not left from before.
  const ShadowCapture c = session.capture();
  const Agreement a = compare(c, cpu_blocked_masks(c));
  EXPECT_GT(a.blocked, 0u);
  EXPECT_LE(a.disagree, a.rays / 1000);
  EXPECT_EQ(a.far_from_edges, 0u);
  const auto views = session.views();
  ASSERT_EQ(views.size(), 4u);
  EXPECT_EQ(views[0].first, "direct");
  EXPECT_FALSE(views[0].second == views[1].second);
  const ShadowResult again = session.finish({session.render(true)});  // views restored the frame
  EXPECT_TRUE(again.image == turned.image);
}

// A coarse grid makes long lists: the dragon at 4 cells a side tests about 2000 triangles a ray.
// Every ray either finishes, and then the coarse grid's rays are the fine grid's, or its pixel
// is counted as unfinished (llvmpipe stops an invocation's loops after 65535 iterations in all,
// and did here before they were counted: rays went missing without a word).
TEST_F(GpuTest, ShadowRaysCutShortAreCountedNeverTakenAsClear) {
  const Extent e{64, 48};
  const uint32_t samples = 8;
  auto run = [&](int grid) {
    ShadowSession session(gpu(), make_shadow_scene(make_scene("dragon:res=3"), false),
                          {{"grid", grid}, {"samples", int(samples)}}, e);
    return session.finish({session.render(true)});
  };
  const ShadowResult fine = run(64), coarse = run(4);
  ASSERT_EQ(fine.pixels_unfinished, 0u);
  ASSERT_GT(fine.rays_cast, 1000u);
  EXPECT_GT(coarse.tri_tests, coarse.rays_cast * 100) << "the lists are not long";
  std::cout << "shadow: grid 4: " << coarse.rays_cast << " of " << fine.rays_cast << " rays cast, "
            << coarse.pixels_unfinished << " pixels unfinished\n";
  const double cut = double(coarse.pixels_unfinished) * samples;
  const double tolerance = double(fine.rays_cast) / 1000;  // rays grazing an edge
  EXPECT_LE(coarse.rays_cast, fine.rays_cast);
  EXPECT_LE(double(fine.rays_cast - coarse.rays_cast), cut);
  EXPECT_LE(std::abs(double(fine.rays_blocked) - double(coarse.rays_blocked)), cut + tolerance);
}

TEST_F(GpuTest, ShadowBadInputIsAClearError) {
  EXPECT_THROW(
      ShadowSession(gpu(), make_shadow_scene(boxes(), false), {{"samples", 33}}, Extent{64, 48}),
      std::invalid_argument);
  EXPECT_THROW(
      ShadowSession(gpu(), make_shadow_scene(boxes(), false), {{"bogus", 1}}, Extent{64, 48}),
      std::invalid_argument);
  EXPECT_THROW(ShadowSession(gpu(), make_shadow_scene(boxes(), false), {}, Extent{64, 48, 4}),
               std::invalid_argument);
}

}  // namespace
}  // namespace oit::test::shadow_visibility
