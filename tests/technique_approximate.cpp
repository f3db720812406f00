// Every approximate technique, held to the error bounds its registration states: on each stated
// scene at the tests' extent its error against the reference is reported and within the bound.
// A technique that registers no bound cannot be
// approximate (registry.cpp refuses it), so none escapes this test.
#include <fmt/format.h>

#include <iostream>

#include "tests/gpu_test.hpp"

namespace oit::test::technique_approximate {
namespace {

const Extent kExtent{160, 120};

std::string knobs_text(const TechniqueInfo& t, const Knobs& knobs) {
  std::string out;
  for (const auto& [name, value] : knobs) out += " " + name + "=" + knob_text(t, name, value);
  return out;
}

TEST_F(GpuTest, ApproximateTechniquesStayWithinTheirStatedErrorBounds) {
  size_t checked = 0;
  for (const TechniqueInfo& t : technique_registry()) {
    if (t.kind != TechniqueKind::kApproximate) continue;
    for (const ErrorBound& b : t.error_bounds) {
      const std::string what = t.name + " on " + b.scene + knobs_text(t, b.knobs);
      Result r;
      try {
        r = runner().run({.scene = b.scene,
                          .technique = t.name,
                          .knobs = b.knobs,
                          .extent = kExtent,
                          .warmup = 0,
                          .frames = 1});
      } catch (const DeviceError& e) {  // a feature this device lacks: said, as data
        const std::string why = e.what();
        ASSERT_TRUE(why.starts_with("not supported")) << what << ": " << why;
        // Only what the registration says this device lacks.
        EXPECT_NE(unmet_requirement(t, resolve_knobs(t, b.knobs), kExtent.samples, gpu()), nullptr)
            << what;
        std::cout << what << ": " << why << "\n";
        continue;  // the technique's other bounds may not need it (a knob's value may)
      }
      ASSERT_TRUE(r.error.has_value()) << what;
      EXPECT_LE(r.error->rms, b.rmse) << what;  // NaN fails too
      EXPECT_LE(r.error->fraction_over, b.over) << what;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0u);
}

// Moment-based OIT in 16 bits a moment, every moment set: where the device has no fragment shader
// interlock it says so; where it has, the image is as close to the reference as the 32-bit
// moments' but for what 16 bits and the paper's larger bias cost (twice the RMSE and 0.002 at
// most, a bound set before any GPU ran it: the GPU results say how close it comes).
TEST_F(GpuTest, MomentsIn16BitsNeedInterlockAndCostLittleAccuracy) {
  const TechniqueInfo& t = find_technique("moment-based");
  for (int basis : {0, 1})
    for (int moments : {4, 6, 8})
      for (const char* scene : {"teapot:tess=4", "dragon:res=4"}) {
        const auto run = [&](int bits) {
          return runner().run({.scene = scene,
                               .technique = t.name,
                               .knobs = {{"moments", moments}, {"basis", basis}, {"storage", bits}},
                               .extent = kExtent,
                               .warmup = 0,
                               .frames = 1});
        };
        const std::string what = fmt::format("{} moments={} basis={}", scene, moments, basis);
        if (!gpu().enabled(Feature::kPixelInterlock)) {
          try {
            run(16);
            ADD_FAILURE() << what << ": ran without interlock";
          } catch (const DeviceError& e) {
            EXPECT_TRUE(std::string(e.what()).starts_with("not supported")) << e.what();
            EXPECT_NE(std::string(e.what()).find("interlock"), std::string::npos) << e.what();
          }
          continue;
        }
        const Result half = run(16), full = run(32);
        ASSERT_TRUE(half.error && full.error) << what;
        std::cout << what << ": RMSE " << half.error->rms << " in 16 bits, " << full.error->rms
                  << " in 32\n";
        EXPECT_LE(half.error->rms, 2.0 * full.error->rms + 0.002) << what;  // NaN fails too
        EXPECT_EQ(half.stats.stored, full.stats.stored) << what;
      }
}

}  // namespace
}  // namespace oit::test::technique_approximate
