// Tail blending (the tail=1 knob of the bounded list and array techniques): past their capacity
// nothing is lost, every fragment is counted as stored or tail-blended, the image is nearer the
// reference than when the excess is dropped, and where nothing overflows it changes nothing.
#include <algorithm>

#include "tests/gpu_test.hpp"

namespace oit::test::technique_tail {
namespace {

const Extent kExtent{160, 120};

// Each technique with a tail knob, a capacity 8 layers overflow and one that holds them.
struct Bounded {
  std::string technique, knob;
  int overflowing, covering;
};
const std::vector<Bounded> kBounded = {{"linked-list", "nodes_per_pixel", 1, 8},
                                       {"linked-list-aggregated", "nodes_per_pixel", 1, 8},
                                       {"freepipe", "k", 2, 16}};

class TailTest : public GpuTest {
 protected:
  Result run(const Bounded& b, int capacity, int tail, uint32_t samples = 1) {
    return runner().run({.scene = "layers:n=8",
                         .technique = b.technique,
                         .knobs = {{b.knob, capacity}, {"tail", tail}},
                         .extent = {kExtent.width, kExtent.height, samples},
                         .warmup = 0,
                         .frames = 1});
  }
};

TEST_F(TailTest, EveryTechniqueWithATailIsTested) {
  for (const TechniqueInfo& t : technique_registry()) {
    const bool tail = has_knob(t, "tail");
    const bool listed = std::any_of(kBounded.begin(), kBounded.end(),
                                    [&](const Bounded& b) { return b.technique == t.name; });
    EXPECT_EQ(tail, listed) << t.name;
  }
}

TEST_F(TailTest, WhatDoesNotFitIsBlendedNotLost) {
  for (const Bounded& b : kBounded) {
    const Result dropping = run(b, b.overflowing, 0);
    const Result blending = run(b, b.overflowing, 1);
    ASSERT_GT(dropping.stats.dropped, 100u) << b.technique << ": the capacity must overflow";
    EXPECT_EQ(blending.stats.fragments, dropping.stats.fragments) << b.technique;
    EXPECT_EQ(blending.stats.dropped, 0u) << b.technique;
    EXPECT_EQ(blending.stats.stored, blending.stats.fragments) << b.technique;
    // The same fragments overflow (the count past the capacity does not depend on order); the
    // build counts them as it blends them.
    EXPECT_EQ(counter(blending, "tail_blended"), dropping.stats.dropped) << b.technique;
    // Composited unsorted, behind the rest: not in depth order, and said so.
    EXPECT_EQ(blending.stats.unordered, dropping.stats.dropped) << b.technique;
    ASSERT_TRUE(dropping.error && blending.error);
    EXPECT_LT(blending.error->rms, 0.75 * dropping.error->rms) << b.technique;
    EXPECT_LE(blending.error->fraction_over, dropping.error->fraction_over) << b.technique;
  }
}

TEST_F(TailTest, WhereEverythingFitsTheTailChangesNothing) {
  for (const Bounded& b : kBounded) {
    const Result without = run(b, b.covering, 0);
    const Result with = run(b, b.covering, 1);
    EXPECT_EQ(without.stats.dropped, 0u) << b.technique;
    EXPECT_EQ(counter(with, "tail_blended"), 0u) << b.technique;
    EXPECT_TRUE(with.image == without.image) << b.technique << ": an empty tail changed pixels";
  }
}

TEST_F(TailTest, MultisampledTailIsUnsupportedNotWrong) {
  for (const Bounded& b : kBounded) {
    try {
      run(b, b.overflowing, 1, 4);
      ADD_FAILURE() << b.technique << " ran tail=1 at 4 samples";
    } catch (const UnsupportedError& e) {
      EXPECT_TRUE(std::string(e.what()).starts_with("not supported at 4 samples")) << e.what();
    }
  }
}

}  // namespace
}  // namespace oit::test::technique_tail
