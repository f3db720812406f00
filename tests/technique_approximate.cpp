// Every approximate technique, held to the error bounds its registration states: on each stated
// scene at the tests' extent its error against the reference is reported and within the bound.
// A technique that registers no bound cannot be
// approximate (registry.cpp refuses it), so none escapes this test.
#include <iostream>

#include "tests/gpu_test.hpp"

namespace oit::test {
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
      Result r;
      try {
        r = runner().run({.scene = b.scene,
                          .technique = t.name,
                          .knobs = b.knobs,
                          .extent = kExtent,
                          .warmup = 0,
                          .frames = 1});
      } catch (const DeviceError& e) {  // a feature this device lacks: said, as data
        ASSERT_TRUE(std::string(e.what()).starts_with("not supported"))
            << t.name << ": " << e.what();
        std::cout << t.name << ": " << e.what() << "\n";
        break;
      }
      const std::string what = t.name + " on " + b.scene + knobs_text(t, b.knobs);
      ASSERT_TRUE(r.error.has_value()) << what;
      EXPECT_LE(r.error->rms, b.rmse) << what;  // NaN fails too
      EXPECT_LE(r.error->fraction_over, b.over) << what;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0u);
}

}  // namespace
}  // namespace oit::test
