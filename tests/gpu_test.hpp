// Test fixture: one Vulkan device per test process, validation layers with synchronization
// validation on. Any validation message during a test fails it.
#pragma once

#include <gtest/gtest.h>

#include <cctype>
#include <memory>
#include <string>

#include "harness/gpu.hpp"
#include "harness/run.hpp"

namespace oit::test {

const Gpu& gpu();

// A test's name from its scene: gtest takes letters, digits and '_' only ("layers:n=24" is
// layers_n_24).
inline std::string scene_test_name(const ::testing::TestParamInfo<const char*>& info) {
  std::string n = info.param;
  for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
}

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override { messages_before_ = gpu().validation_messages(); }
  void TearDown() override {
    EXPECT_EQ(gpu().validation_messages(), messages_before_)
        << "validation layers reported messages during this test (printed above)";
  }
  Runner& runner();

 private:
  uint32_t messages_before_ = 0;
};

}  // namespace oit::test
