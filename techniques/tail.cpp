#include "techniques/tail.hpp"

#include "shaders/common/interface.h"

namespace oit {
namespace {
constexpr auto kAccumFormat = vk::Format::eR16G16B16A16Sfloat;
constexpr auto kRevealFormat = vk::Format::eR16Unorm;
}  // namespace

SampleLimit tail_one_sample() {
  return {"tail", {1}, "tail=1: the tail targets are single-sampled"};
}

std::vector<Requirement> tail_needs(bool every_setting) {
  std::vector<Requirement> needs{
      {independent_blend(), "its tail's sum beside its revealage's product"},
      {blended_target(kAccumFormat), "its tail's accumulation"},
      {blended_target(kRevealFormat), "its tail's revealage"}};
  if (!every_setting)
    for (Requirement& r : needs) {
      r.knob = "tail";
      r.values = {1};
    }
  return needs;
}

Knob tail_knob() {
  return {"tail", 0, 0, 1,
          "1: what does not fit is blended unsorted behind the rest (tail blending), not dropped"};
}

void TailTargets::allocate(const Gpu& gpu, const TechniqueSetup& s) {
  const auto usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled;
  accum_ = s.memory.image(kAccumFormat, s.extent.size(), usage, "tail accumulation");
  reveal_ = s.memory.image(kRevealFormat, s.extent.size(), usage, "tail revealage");
  sampler_ = make_nearest_sampler(gpu);
}

void TailTargets::add_descriptors(std::vector<Descriptor>& descriptors) const {
  const auto frag = vk::ShaderStageFlagBits::eFragment;
  descriptors.push_back(
      sampled_image(OIT_BINDING_TAIL_ACCUM, accum_, kShaderReadLayout, *sampler_, frag));
  descriptors.push_back(
      sampled_image(OIT_BINDING_TAIL_REVEAL, reveal_, kShaderReadLayout, *sampler_, frag));
}

void TailTargets::add_attachments(GraphicsPipelineDesc& build) const {
  build.color_formats.insert(build.color_formats.end(), {kAccumFormat, kRevealFormat});
  build.blends.insert(build.blends.end(), {blend_sum(), blend_revealage()});
}

std::vector<ColorTarget> TailTargets::targets() const {
  return {cleared(accum_, 0.0f), cleared(reveal_, 1.0f)};
}

}  // namespace oit
