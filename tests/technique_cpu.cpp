// Every technique that claims exactness, checked directly against the independent CPU
// rasterizer (not through the GPU reference, whose resolve the array techniques share), on the
// talk's scenes and every stress scene but coplanar (equal depths: the CPU does not reproduce
// the GPU's depth rounding, reference_cpu.cpp says why). The rule: where a technique reports
// nothing lost, at least 99.9% of its pixels are within 2/255 of the CPU's and none is off by
// more than kMaxError; where its image departs further, it reports a loss.
#include <cctype>
#include <map>

#include "reference/cpu_rasterizer.hpp"
#include "scenes/catalog.hpp"
#include "tests/gpu_test.hpp"

namespace oit::test {
namespace {

const Extent kExtent{128, 96};
// The largest single-pixel difference measured here between an exact GPU image that lost
// nothing and the CPU's is 0.027 (silhouette pixels, where the rasterizers' coverage rounding
// differs); a wrong order or a lost layer spreads over many pixels and fails 99.9% instead.
constexpr double kMaxError = 0.1;

// Each technique at its lossless setting, as its own tests name it.
const std::pair<const char*, Knobs> kExact[] = {
    {"linked-list", reference_knobs()},
    {"linked-list-aggregated", reference_knobs()},
    {"precalc", {}},
    {"freepipe", {{"k", 64}}},
    {"depth-peeling", {{"max_passes", 512}}},
    {"dual-depth-peeling", {{"max_passes", 512}}},
    {"bucket-depth-peeling", {}},  // exact only where no two fragments share a bucket
    {"bucket-depth-peeling-adaptive", {}},
};

class CpuExactTest : public GpuTest, public ::testing::WithParamInterface<const char*> {};

INSTANTIATE_TEST_SUITE_P(Scenes, CpuExactTest,
                         ::testing::Values("quads", "teapot:tess=4", "layers:n=24", "clustered",
                                           "intersecting", "many-draws:count=300", "faint",
                                           "dense", "mecha:units=4", "particles:count=300",
                                           "foliage:count=60", "glass"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) c = std::isalnum(c) ? c : '_';
                           return n;
                         });

TEST_P(CpuExactTest, MatchesTheCpuRasterizerWhereNothingIsLost) {
  const CpuFrame cpu = render_cpu_reference(make_scene(GetParam()), kExtent.width, kExtent.height);
  uint64_t fragments = 0;
  for (uint32_t n : cpu.depth_complexity) fragments += n;
  for (const auto& [technique, knobs] : kExact) {
    const Result r = runner().run({.scene = GetParam(), .technique = technique, .knobs = knobs,
                                   .extent = kExtent, .warmup = 0, .frames = 1,
                                   .compare = false});
    const ImageError e = compare_images(r.image, cpu.image);
    std::cout << technique << ": " << e.pixels_over << " pixels over 2/255, max " << e.max
              << ", lost " << r.stats.dropped << "\n";
    // The technique's own count of what it saw agrees with the CPU's (within edge pixels).
    EXPECT_NEAR(double(r.stats.stored + r.stats.dropped), double(fragments),
                0.002 * double(fragments) + 2)
        << technique;
    const bool matches = e.fraction_over <= 0.001 && e.max <= kMaxError;
    EXPECT_TRUE(matches || r.stats.dropped > 0)
        << technique << " reports nothing lost but is off on " << e.pixels_over
        << " pixels, max " << e.max;
  }
}

}  // namespace
}  // namespace oit::test
