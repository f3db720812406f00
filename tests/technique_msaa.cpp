// Anti-aliasing: the linked list at 4 samples against the CPU rasterizer at the standard sample
// positions, per-pixel against per-sample resolve (linked list, precalc, freepipe), every
// technique either exact against the 4-sample reference or saying it is not supported, and what
// coverage costs the node.
#include <algorithm>

#include "reference/cpu_rasterizer.hpp"
#include "scenes/catalog.hpp"
#include "tests/gpu_test.hpp"

namespace oit::test::technique_msaa {
namespace {

const Extent kExtent{256, 192, 4};

class MsaaTest : public GpuTest, public ::testing::WithParamInterface<const char*> {
 protected:
  Result run(const std::string& technique, Knobs knobs = {}, bool compare = true) {
    return runner().run({.scene = GetParam(),
                         .technique = technique,
                         .knobs = std::move(knobs),
                         .extent = kExtent,
                         .warmup = 0,
                         .frames = 1,
                         .compare = compare});
  }
};

// Scenes with edges against the background, against the opaque floor and between layers.
INSTANTIATE_TEST_SUITE_P(Scenes, MsaaTest,
                         ::testing::Values("quads", "teapot:tess=4", "intersecting", "dense"),
                         scene_test_name);

TEST_P(MsaaTest, PerSampleResolveMatchesTheCpuRasterizerAtFourSamples) {
  const CpuFrame cpu =
      render_cpu_reference(make_scene(GetParam()), kExtent.width, kExtent.height, kExtent.samples);
  const ImageRGBA8& gpu_image = runner().reference(GetParam(), kExtent);
  const ImageError e = compare_images(gpu_image, cpu.image);
  std::cout << GetParam() << " at 4 samples, GPU reference vs CPU: max " << e.max * 255 << "/255, "
            << 100 * e.fraction_over << "% pixels over 2/255\n";
  EXPECT_LE(e.fraction_over, 0.005) << "at least 99.5% of pixels within 2/255";
  // Anti-aliased: edges blend, so the image differs from the one-sample one along them.
  const ImageRGBA8& one = runner().reference(GetParam(), {kExtent.width, kExtent.height, 1});
  EXPECT_GT(compare_images(gpu_image, one).pixels_over, 0u);
  if (HasFailure()) {
    write_image(gpu_image, "msaa_gpu.png");
    write_image(cpu.image, "msaa_cpu.png");
  }
}

TEST_P(MsaaTest, DepthComplexityCountsFragmentsWithAVisibleSample) {
  const CpuFrame cpu =
      render_cpu_reference(make_scene(GetParam()), kExtent.width, kExtent.height, kExtent.samples);
  const DepthComplexity dc = runner().complexity(GetParam(), kExtent);
  uint64_t cpu_total = 0, differing = 0;
  for (size_t i = 0; i < cpu.depth_complexity.size(); ++i) {
    cpu_total += cpu.depth_complexity[i];
    differing += cpu.depth_complexity[i] != dc.counts[i];
  }
  EXPECT_LE(double(differing), 0.002 * double(kExtent.pixels()));
  EXPECT_NEAR(double(dc.total), double(cpu_total), 0.002 * double(cpu_total));
}

TEST_P(MsaaTest, PerPixelResolveIsWithinItsToleranceOfPerSample) {
  // Per pixel composites the averaged transparency over the averaged opaque color, which equals
  // per sample except where coverage and the opaque color both change inside a pixel (edges of
  // transparent surfaces over opaque edges): stated tolerance, 1% of pixels over 2/255.
  // Every technique with the knob (the resolve family), lossless.
  for (const TechniqueInfo& info : techniques_with_knob("per_pixel_resolve")) {
    const std::string& technique = info.name;
    Knobs knobs = info.lossless.value_or(Knobs{});
    knobs["per_pixel_resolve"] = 1;
    const Result per_pixel = run(technique, knobs);
    ASSERT_TRUE(per_pixel.error);
    std::cout << GetParam() << " " << technique << ": per-pixel vs per-sample resolve: max "
              << per_pixel.error->max * 255 << "/255, " << 100 * per_pixel.error->fraction_over
              << "% pixels over 2/255\n";
    EXPECT_LE(per_pixel.error->fraction_over, 0.01) << technique;
    EXPECT_EQ(per_pixel.stats.dropped, 0u) << technique;
    EXPECT_EQ(per_pixel.stats.fragments, per_pixel.scene_stats.fragments) << technique;
  }
}

// Every exact technique at its lossless setting: those registered for 4 samples must match the
// 4-sample reference, the others must say they are not supported.
TEST_P(MsaaTest, EveryTechniqueIsExactOrSaysItIsNotSupported) {
  for (const TechniqueInfo& t : technique_registry()) {
    if (t.kind != TechniqueKind::kExact) continue;
    const bool registered = t.runs_at(kExtent.samples);
    try {
      const Result r = run(t.name, t.lossless.value_or(Knobs{}));
      EXPECT_TRUE(registered) << t.name << " runs at 4 samples but does not register them";
      ASSERT_TRUE(r.error) << t.name;
      EXPECT_LE(r.error->max, 1.0 / 255.0) << t.name;
      EXPECT_EQ(r.stats.dropped, 0u) << t.name;
      std::cout << t.name << ": exact at 4 samples\n";
    } catch (const UnsupportedError& e) {
      EXPECT_FALSE(registered) << t.name << " registers 4 samples but: " << e.what();
      EXPECT_NE(std::string(e.what()).find("not supported at 4 samples"), std::string::npos);
      std::cout << t.name << ": " << e.what() << "\n";
    }
  }
}

class MsaaLimitsTest : public GpuTest {};

TEST_F(MsaaLimitsTest, CoverageCostsTheNodeIndexItsTopByte) {
  try {
    runner().run({.scene = "quads",
                  .technique = "linked-list",
                  .knobs = {{"node_capacity", 1 << 24}},
                  .extent = kExtent,
                  .frames = 1,
                  .compare = false});
    FAIL() << "a list past 24-bit node indices ran at 4 samples";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("top 8 bits"), std::string::npos) << e.what();
  }
}

// The register sort composites each sample as the network does, per sample and per pixel:
// the same image to the bit. Binned is one-sample only and says so.
TEST_F(MsaaLimitsTest, RegisterSortMatchesTheNetworkAndBinnedSaysNotSupported) {
  const auto run = [&](const char* technique, Knobs knobs) {
    return runner().run({.scene = "intersecting",
                         .technique = technique,
                         .knobs = std::move(knobs),
                         .extent = kExtent,
                         .warmup = 0,
                         .frames = 1,
                         .compare = false});
  };
  // One technique (compiling each multisampled register resolve takes llvmpipe seconds): the
  // others share the macro, which CpuSortTest checks for each of them at one sample.
  for (int per_pixel : {0, 1}) {
    const Result network = run("linked-list", {{"per_pixel_resolve", per_pixel}});
    const Result registers = run("linked-list", {{"per_pixel_resolve", per_pixel}, {"sort", 1}});
    EXPECT_EQ(compare_images(registers.image, network.image).max, 0.0)
        << "per_pixel_resolve=" << per_pixel;
    EXPECT_EQ(registers.stats.stored, network.stats.stored);
  }
  for (const TechniqueInfo& info : techniques_with_knob("sort"))  // binned: one sample only
    EXPECT_THROW(run(info.name.c_str(), {{"sort", 2}}), UnsupportedError) << info.name;
}

TEST_F(MsaaLimitsTest, UnavailableSampleCountsAreAClearError) {
  for (uint32_t samples : {3u, 16u}) {
    EXPECT_THROW(runner().run({.scene = "quads",
                               .technique = "unsorted-blend",
                               .extent = {64, 48, samples},
                               .frames = 1,
                               .compare = false}),
                 DeviceError);
  }
}

}  // namespace
}  // namespace oit::test::technique_msaa
