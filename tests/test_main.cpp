#include <gtest/gtest.h>

#include "techniques/registration.hpp"
#include "tests/gpu_test.hpp"

namespace oit::test {

GpuOptions gpu_options(std::vector<Feature> features) {
  // Validation is part of every test run; OITBENCH_DEVICE picks another device for local runs.
  return {.device = std::getenv("OITBENCH_DEVICE") ? std::getenv("OITBENCH_DEVICE") : "",
          .validation = true,
          .features = std::move(features)};
}

const Gpu& gpu() {
  static const Gpu instance(gpu_options(technique_features()));
  return instance;
}

Runner& GpuTest::runner() {
  static Runner instance(gpu());
  return instance;
}

}  // namespace oit::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
