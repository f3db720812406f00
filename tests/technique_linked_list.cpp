// linked-list: order independence, exact drop counts, and refusal of sizes past device limits.
#include "tests/gpu_test.hpp"

namespace oit::test {
namespace {

class LinkedListTest : public GpuTest {};

const Extent kExtent{256, 192};

Result run_linked_list(Runner& runner, Knobs knobs, bool reverse = false) {
  return runner.run({.scene = "quads", .technique = "linked-list", .knobs = std::move(knobs),
                     .extent = kExtent, .warmup = 0, .frames = 1, .reverse_order = reverse});
}

TEST_F(LinkedListTest, ReversedDrawOrderIsBitIdentical) {
  const Result forward = run_linked_list(runner(), {});
  const Result reversed = run_linked_list(runner(), {}, true);
  EXPECT_EQ(forward.stats.dropped, 0u);
  EXPECT_TRUE(forward.image == reversed.image) << "image depends on submission order";
}

TEST_F(LinkedListTest, DefaultKnobsMatchTheReference) {
  const Result r = run_linked_list(runner(), {});
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->max, 0.0);
  EXPECT_EQ(r.stats.stored, r.scene_stats.fragments);
}

TEST_F(LinkedListTest, TooSmallNodeBufferDropsExactlyTheExcess) {
  const DepthComplexity dc = runner().complexity("quads", kExtent);
  ASSERT_GT(dc.total, 1000u);
  const uint64_t capacity = dc.total / 10;  // 10% of the need
  const Result r = run_linked_list(runner(), {{"node_capacity", int(capacity)}});
  EXPECT_EQ(r.stats.fragments, dc.total);
  EXPECT_EQ(r.stats.dropped, dc.total - capacity);
  EXPECT_EQ(r.stats.stored, capacity);
  ASSERT_TRUE(r.error);
  EXPECT_GT(r.error->fraction_over, 0.01) << "losing 90% of the fragments must show";
}

TEST_F(LinkedListTest, SmallResolveArrayDropsTheFarthestFragments) {
  const DepthComplexity dc = runner().complexity("quads", kExtent);
  ASSERT_GT(dc.max, 3u);
  const Result r = run_linked_list(runner(), {{"array_size", 3}});
  // The resolve keeps each pixel's 3 nearest fragments: exactly what a 3-deep array must lose.
  EXPECT_EQ(r.stats.dropped, dc.excess_over(3));
  ASSERT_TRUE(r.error);
  EXPECT_GT(r.error->max, 0.0);
}

TEST_F(LinkedListTest, NodeBufferPastStorageBufferRangeWorksThroughItsAddress) {
  // 12 Mi nodes = 144 MiB, past lavapipe's 128 MiB maxStorageBufferRange.
  const Result r = run_linked_list(runner(), {{"node_capacity", 12 << 20}});
  EXPECT_EQ(r.stats.dropped, 0u);
  EXPECT_GT(r.memory.total(), uint64_t(gpu().limits().maxStorageBufferRange));
}

TEST_F(LinkedListTest, NodeBufferPastTheAllocationLimitIsRefused) {
  // 256 nodes per pixel at 8192x8192: 192 GiB, past any device's single allocation.
  EXPECT_THROW(runner().run({.scene = "quads", .technique = "linked-list",
                             .knobs = {{"nodes_per_pixel", 256}}, .extent = {8192, 8192},
                             .warmup = 0, .frames = 1, .compare = false}),
               DeviceError);
}

TEST_F(LinkedListTest, TimesEveryPass) {
  const Result r = runner().run({.scene = "quads", .technique = "linked-list", .extent = kExtent,
                                 .warmup = 1, .frames = 3});
  std::vector<std::string> names;
  for (const PassTime& p : r.passes) {
    names.push_back(p.name);
    EXPECT_GE(p.ms, 0.0);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"opaque", "clear", "build", "resolve"}));
  EXPECT_GT(r.gpu_ms, 0.0);
  // Memory: head image + 8 nodes of 12 bytes per pixel + counters.
  uint64_t nodes = 0;
  for (const auto& [purpose, bytes] : r.memory.items)
    if (purpose == "nodes") nodes = bytes;
  EXPECT_GE(nodes, kExtent.pixels() * 8 * 12);
}

}  // namespace
}  // namespace oit::test
