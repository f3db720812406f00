#include <gtest/gtest.h>

#include "tests/gpu_test.hpp"

namespace oit::test {

const Gpu& gpu() {
  // Validation is part of every test run; OITBENCH_DEVICE picks another device for local runs.
  static const Gpu instance(
      {.device = std::getenv("OITBENCH_DEVICE") ? std::getenv("OITBENCH_DEVICE") : "",
       .validation = true});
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
