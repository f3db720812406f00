// What techniques need of the device: the features, and a requirement at every setting or at
// some knob values (a registration's `needs`).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "harness/gpu.hpp"
#include "harness/knobs.hpp"

namespace oit {

// A device capability some techniques (or some values of a knob) need, as users read it.
struct DeviceFeature {
  std::string name;
  std::function<bool(const Gpu&)> present;
  std::optional<Feature> enables = {};  // the Gpu feature it is, where one must be enabled
};
// VK_EXT_fragment_shader_interlock (pixel, ordered): for critical sections per pixel, never a
// spinlock that could hang a lane group.
DeviceFeature fragment_shader_interlock();
DeviceFeature buffer_int64_atomics();        // shaderBufferInt64Atomics
DeviceFeature buffer_device_address();       // bufferDeviceAddress
DeviceFeature sample_count(uint32_t n);      // rendering, depth and sampled depth at n samples
DeviceFeature independent_blend();           // independentBlend
DeviceFeature logic_op();                    // logicOp
DeviceFeature sample_rate_shading();         // sampleRateShading: shaders run per sample
DeviceFeature occlusion_query_precise();     // occlusionQueryPrecise: counted samples
DeviceFeature subgroup_ballot_arithmetic();  // both, in fragment shaders
// `needed` (blending, sampling, storage atomics ...) on `format` with optimal tiling.
DeviceFeature format_features(vk::Format format, vk::FormatFeatureFlags needed);
// Blending as a color attachment, and sampling: what a target blended in one pass and read in
// the next needs.
DeviceFeature blended_target(vk::Format format);

// What a technique needs of the device, at every setting or at some values of one knob. The
// harness refuses a run whose setting needs what the device lacks ("not supported: no FEATURE,
// which WHY needs") before the technique allocates; `oitbench list` says what this device lacks.
struct Requirement {
  DeviceFeature feature;
  std::string why = {};          // what needs it; empty: the knob setting
  std::string knob = {};         // empty: every setting needs it
  std::vector<int> values = {};  // the knob's values that need it
  bool multisampled = false;     // needed at more than one sample only
  bool applies(const Knobs& knobs, uint32_t samples) const;
};
// The needs of a registration made of parts (a shared pass's, the technique's own).
std::vector<Requirement> joined(std::vector<Requirement> a, const std::vector<Requirement>& b);

}  // namespace oit
