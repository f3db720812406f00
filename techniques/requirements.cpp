// The device features techniques declare in their registrations, and the checks the harness
// and `oitbench list` make with them.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "harness/targets.hpp"
#include "techniques/technique.hpp"

namespace oit {

namespace {
// A feature the Gpu enables (GpuOptions::features): present where it did.
DeviceFeature enabled_feature(std::string name, Feature feature) {
  return {std::move(name), [feature](const Gpu& gpu) { return gpu.enabled(feature); }, feature};
}
}  // namespace

DeviceFeature fragment_shader_interlock() {
  return enabled_feature("fragment shader interlock (VK_EXT_fragment_shader_interlock)",
                         Feature::kPixelInterlock);
}

DeviceFeature buffer_int64_atomics() {
  return enabled_feature("64-bit buffer atomics (shaderBufferInt64Atomics)",
                         Feature::kBufferInt64Atomics);
}

DeviceFeature buffer_device_address() {
  return enabled_feature("buffer device addresses (bufferDeviceAddress)",
                         Feature::kBufferDeviceAddress);
}

DeviceFeature independent_blend() {
  return enabled_feature("independent blending per color target (independentBlend)",
                         Feature::kIndependentBlend);
}

DeviceFeature logic_op() {
  return enabled_feature("logic operations on color targets (logicOp)", Feature::kLogicOp);
}

DeviceFeature sample_rate_shading() {
  return enabled_feature("per-sample shading (sampleRateShading)", Feature::kSampleRateShading);
}

DeviceFeature occlusion_query_precise() {
  return enabled_feature("precise occlusion queries (occlusionQueryPrecise)",
                         Feature::kOcclusionQueryPrecise);
}

DeviceFeature subgroup_ballot_arithmetic() {
  return {"subgroup ballot and arithmetic in fragment shaders", [](const Gpu& gpu) {
            const auto& sg = gpu.subgroup();
            const auto needed =
                vk::SubgroupFeatureFlagBits::eBallot | vk::SubgroupFeatureFlagBits::eArithmetic;
            return (sg.supportedStages & vk::ShaderStageFlagBits::eFragment) &&
                   (sg.supportedOperations & needed) == needed;
          }};
}

DeviceFeature format_features(vk::Format format, vk::FormatFeatureFlags needed) {
  std::string flags = vk::to_string(needed);  // "{ SampledImage | ColorAttachmentBlend }"
  if (flags.size() > 4) flags = flags.substr(2, flags.size() - 4);
  return {fmt::format("{} on {}", flags, vk::to_string(format)), [format, needed](const Gpu& gpu) {
            return (gpu.physical().getFormatProperties(format).optimalTilingFeatures & needed) ==
                   needed;
          }};
}

DeviceFeature blended_target(vk::Format format) {
  return format_features(format, vk::FormatFeatureFlagBits::eColorAttachmentBlend |
                                     vk::FormatFeatureFlagBits::eSampledImage);
}

DeviceFeature sample_count(uint32_t n) {
  return {
      fmt::format("{}-sample rendering (color, depth and sampled depth, standard positions)", n),
      [n](const Gpu& gpu) {
        try {
          check_samples(gpu, n);
          return true;
        } catch (const DeviceError&) {
          return false;
        }
      }};
}

std::vector<Requirement> joined(std::vector<Requirement> a, const std::vector<Requirement>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

bool Requirement::applies(const Knobs& knobs, uint32_t samples) const {
  if (multisampled && samples == 1) return false;
  if (knob.empty()) return true;
  const auto k = knobs.find(knob);
  return k != knobs.end() && std::find(values.begin(), values.end(), k->second) != values.end();
}

std::string requirement_setting(const TechniqueInfo& info, const Requirement& r) {
  const char* at = r.multisampled ? " at samples > 1" : "";
  if (r.knob.empty()) return r.multisampled ? "samples > 1" : "";
  std::vector<std::string> texts;
  for (int v : r.values) texts.push_back(knob_text(info, r.knob, v));
  return fmt::format("{}={}{}", r.knob, fmt::join(texts, "|"), at);
}

std::string requirement_reason(const TechniqueInfo& info, const Requirement& r) {
  return fmt::format("no {}, which {} needs", r.feature.name,
                     r.why.empty() ? requirement_setting(info, r) : r.why);
}

const Requirement* unmet_requirement(const TechniqueInfo& info, const Knobs& knobs,
                                     uint32_t samples, const Gpu& gpu) {
  for (const Requirement& r : info.needs)
    if (r.applies(knobs, samples) && !r.feature.present(gpu)) return &r;
  return nullptr;
}

std::vector<const Requirement*> unmet_requirements(const TechniqueInfo& info, const Gpu& gpu) {
  std::vector<const Requirement*> out;
  for (const Requirement& r : info.needs)
    if (!r.feature.present(gpu)) out.push_back(&r);
  return out;
}

std::vector<Feature> technique_features() {
  std::vector<Feature> out;
  for (const TechniqueInfo& t : technique_registry())
    for (const Requirement& r : t.needs)
      if (r.feature.enables && std::find(out.begin(), out.end(), *r.feature.enables) == out.end())
        out.push_back(*r.feature.enables);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace oit
