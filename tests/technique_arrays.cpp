// The array techniques and the aggregated counter against the linked-list reference.
#include "tests/gpu_test.hpp"

#include <cctype>

namespace oit::test {
namespace {

const Extent kExtent{256, 192};

// Every scene that exists, at a size validation layers keep quick.
const char* const kScenes[] = {"quads",        "teapot",     "dragon:res=4",
                               "mecha:units=4", "layers:n=24", "intersecting",
                               "many-draws:count=800", "coplanar", "faint", "dense"};

class ArrayTechniqueTest : public GpuTest, public ::testing::WithParamInterface<const char*> {
 protected:
  std::string scene() const { return GetParam(); }
  Result run(Runner& runner, const std::string& technique, Knobs knobs = {},
             bool reverse = false) const {
    return runner.run({.scene = scene(), .technique = technique, .knobs = std::move(knobs),
                       .extent = kExtent, .warmup = 0, .frames = 1, .reverse_order = reverse});
  }
};

INSTANTIATE_TEST_SUITE_P(Scenes, ArrayTechniqueTest, ::testing::ValuesIn(kScenes),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) c = std::isalnum(c) ? c : '_';
                           return n;
                         });

TEST_P(ArrayTechniqueTest, AggregatedCounterMatchesTheReference) {
  // Sized exactly, like the reference: the default 8 nodes per pixel cannot hold deep scenes.
  const Result r = run(runner(), "linked-list-aggregated", reference_knobs());
  ASSERT_TRUE(r.error);
  EXPECT_LE(r.error->max, 1.0 / 255.0);
  // Exactly the frame's fragments took nodes: no helper lane or lost atomic in the aggregation.
  EXPECT_EQ(r.stats.fragments, r.scene_stats.fragments);
  EXPECT_EQ(r.stats.dropped, 0u);
  EXPECT_TRUE(r.image == run(runner(), "linked-list-aggregated", reference_knobs(), true).image);
}

TEST_P(ArrayTechniqueTest, AggregatedCounterDropsExactlyTheExcess) {
  const uint64_t need = runner().complexity(scene(), kExtent).total;
  const Result r = run(runner(), "linked-list-aggregated", {{"node_capacity", int(need / 10)}});
  EXPECT_EQ(r.stats.dropped, need - need / 10);
}

TEST_P(ArrayTechniqueTest, FreePipeWithEnoughSlotsMatchesTheReference) {
  const DepthComplexity dc = runner().complexity(scene(), kExtent);
  const Result r = run(runner(), "freepipe", {{"k", int(dc.max)}});
  ASSERT_TRUE(r.error);
  EXPECT_LE(r.error->max, 1.0 / 255.0);
  EXPECT_EQ(r.stats.dropped, 0u);
  EXPECT_EQ(r.stats.stored, dc.total);
  EXPECT_TRUE(r.image == run(runner(), "freepipe", {{"k", int(dc.max)}}, true).image);
  // Memory is k x 8 bytes x pixels, whatever the scene.
  uint64_t arrays = 0;
  for (const auto& [purpose, bytes] : r.memory.items)
    if (purpose == "fragment arrays") arrays = bytes;
  EXPECT_GE(arrays, uint64_t(dc.max) * 8 * kExtent.pixels());
}

TEST_P(ArrayTechniqueTest, FreePipeBelowTheMaximumDropsExactlyTheExcess) {
  const DepthComplexity dc = runner().complexity(scene(), kExtent);
  if (dc.max < 2) GTEST_SKIP() << "no pixel deeper than one fragment";
  for (const uint32_t k : {dc.max - 1, 1u}) {
    const Result r = run(runner(), "freepipe", {{"k", int(k)}});
    EXPECT_EQ(r.stats.dropped, dc.excess_over(k)) << "k=" << k;
    EXPECT_GT(r.stats.dropped, 0u);
    ASSERT_TRUE(r.error);
    // Losing one far layer of a dense scene can vanish in 8 bits; keeping one layer cannot.
    if (k == 1) {
      EXPECT_GT(r.error->max, 0.0);
    }
  }
}

}  // namespace
}  // namespace oit::test

namespace oit::test {
namespace {

TEST_P(ArrayTechniqueTest, PreCalcIsExactAndOrderIndependent) {
  const Result r = run(runner(), "precalc");
  ASSERT_TRUE(r.error);
  EXPECT_LE(r.error->max, 1.0 / 255.0);
  EXPECT_EQ(r.stats.fragments, r.scene_stats.fragments);
  EXPECT_EQ(r.stats.stored, r.scene_stats.fragments);
  EXPECT_EQ(r.stats.dropped, 0u);
  EXPECT_TRUE(r.image == run(runner(), "precalc", {}, true).image);
  // Its three passes are timed separately, and the array is sized exactly.
  std::vector<std::string> names;
  for (const PassTime& p : r.passes) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"opaque", "count", "scan", "fill", "resolve"}));
  for (const auto& [purpose, bytes] : r.memory.items)
    if (purpose == "fragment array") {
      EXPECT_GE(bytes, r.scene_stats.fragments * 8);
    }
}

class PreCalcScanTest : public GpuTest {};
TEST_F(PreCalcScanTest, ScanIsRightAcrossManyBlocks) {
  // 640x480 has 1200 scan blocks: the block-sum phase runs several chunks with a carry.
  const Result r = runner().run({.scene = "quads", .technique = "precalc",
                                 .extent = {640, 480}, .warmup = 0, .frames = 1});
  ASSERT_TRUE(r.error);
  EXPECT_LE(r.error->max, 1.0 / 255.0);
  EXPECT_EQ(r.stats.fragments, r.scene_stats.fragments);
}

}  // namespace
}  // namespace oit::test
