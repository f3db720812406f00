// Test fixture: one Vulkan device per test process, validation layers with synchronization
// validation on. Any validation message during a test fails it.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <optional>
#include <string>

#include "harness/gpu.hpp"
#include "run/run.hpp"
#include "techniques/registration.hpp"

namespace oit::test {

const Gpu& gpu();
// The options it was made with: validation on, the device OITBENCH_DEVICE names, and `features`
// (the tests' device: every feature a registered technique needs).
GpuOptions gpu_options(std::vector<Feature> features);

// A test's name from its scene: gtest takes letters, digits and '_' only ("layers:n=24" is
// layers_n_24).
inline std::string scene_test_name(const ::testing::TestParamInfo<const char*>& info) {
  std::string n = info.param;
  for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
}

// A technique's counter by name (TechniqueStats::counters), if it reported one.
inline std::optional<uint64_t> find_counter(const Result& r, const std::string& name) {
  for (const auto& [n, v] : r.stats.counters)
    if (n == name) return v;
  return std::nullopt;
}
// The same where it must be there: a missing one fails the test and reads 0.
inline uint64_t counter(const Result& r, const std::string& name) {
  const auto v = find_counter(r, name);
  if (!v) ADD_FAILURE() << r.technique << " reports no counter " << name;
  return v.value_or(0);
}

// Whether a registered technique has a knob of this name, and those that have one, in registry
// order.
inline bool has_knob(const TechniqueInfo& info, const std::string& name) {
  return std::any_of(info.knobs.begin(), info.knobs.end(),
                     [&](const Knob& k) { return k.name == name; });
}
inline std::vector<TechniqueInfo> techniques_with_knob(const std::string& name) {
  std::vector<TechniqueInfo> out;
  for (const TechniqueInfo& info : technique_registry())
    if (has_knob(info, name)) out.push_back(info);
  return out;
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
