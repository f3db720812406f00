#include "techniques/resolve_pass.hpp"

#include <bit>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"

namespace oit {

namespace {
constexpr uint32_t kBins = 5;
constexpr int kBinned = 2;
using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;
}  // namespace

SampleLimit binned_sort_one_sample() {
  return {"sort", {2}, "sort=binned bins pixels of one sample"};
}

Knob sort_knob() {
  return {"sort",
          0,
          1,
          0,
          "the resolve's sort: network (chunks of 16 through an insertion network, a walk per "
          "chunk), register (the pixel's fragments in 8 to 64 registers, one bitonic sort; "
          "deeper pixels by network) or binned (pixels grouped by fragment count, a pass per "
          "group with its own sort; one sample)",
          {0, 1, 2},
          {{"network", 0}, {"register", 1}, {"binned", kBinned}}};
}

void ResolvePass::allocate(const Gpu& gpu, const TechniqueSetup& s, const ResolveShaders& shaders,
                           const std::vector<vk::DescriptorSetLayout>& layouts,
                           const SpecConstants& constants) {
  const int sort = s.knobs.at("sort");
  SpecConstants k = constants;
  k.push_back({OIT_SPEC_RESOLVE_SORT, uint32_t(sort)});
  resolves_.clear();
  binned_ = sort == kBinned;
  if (!binned_) {
    resolves_.push_back(make_graphics_pipeline(gpu, {.vertex = "common/fullscreen.vert",
                                                     .fragment = shaders.resolve,
                                                     .set_layouts = layouts,
                                                     .color_formats = {kColorFormat},
                                                     .blends = {blend_over()},
                                                     .fragment_constants = k,
                                                     .samples = s.extent.samples}));
    return;
  }
  if (shaders.tail)
    throw UnsupportedError(
        "sort=binned with tail=1: a pixel whose fragments all went to the tail would not be "
        "shaded");
  bins_ = s.memory.image(kDepthFormat, s.extent.size(),
                         vk::ImageUsageFlagBits::eDepthStencilAttachment, "resolve bins");
  auto write_none = blend_none();
  write_none.colorWriteMask = {};
  classify_ = make_graphics_pipeline(gpu, {.vertex = "common/fullscreen.vert",
                                           .fragment = shaders.classify,
                                           .set_layouts = layouts,
                                           .color_formats = {kColorFormat},
                                           .blends = {write_none},
                                           .depth_format = kDepthFormat,
                                           .depth_test = true,
                                           .depth_write = true,
                                           .depth_compare = vk::CompareOp::eAlways,
                                           .fragment_constants = k});
  for (uint32_t bin = 1; bin <= kBins; ++bin) {
    SpecConstants bin_k = k;
    bin_k.push_back({OIT_SPEC_RESOLVE_BIN, bin});
    const float depth = float(bin) * shaderio::kResolveBinDepth;
    resolves_.push_back(
        make_graphics_pipeline(gpu, {.vertex = "common/fullscreen.vert",
                                     .fragment = shaders.resolve,
                                     .set_layouts = layouts,
                                     .color_formats = {kColorFormat},
                                     .blends = {blend_over()},
                                     .depth_format = kDepthFormat,
                                     .depth_test = true,
                                     .depth_compare = vk::CompareOp::eEqual,
                                     .fragment_constants = bin_k,
                                     .vertex_constants = {{0, std::bit_cast<uint32_t>(depth)}}}));
  }
}

void ResolvePass::record(FrameRecorder& frame, vk::DescriptorSet set) const {
  if (!binned_) return frame.composite("resolve", resolves_.front(), set);
  frame.pass("resolve", [&](vk::CommandBuffer cmd) {
    // The bins are the pass's own, cleared as it begins.
    frame.use(cmd, bins_, ImageUse::kDepthAttachment, Contents::kDiscard);
    const ColorTarget color{.image = &frame.targets().color};
    begin_rendering(cmd, frame.extent().size(), {&color, 1},
                    DepthTarget{.image = &bins_,
                                .load = vk::AttachmentLoadOp::eClear,
                                .store = vk::AttachmentStoreOp::eDontCare,
                                .clear = 0.0f});
    const auto draw = [&](const Pipeline& p) {
      cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *p);
      cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *p.layout, OIT_SET_FRAME,
                             {frame.scene().frame_set(), set}, nullptr);
      cmd.draw(3, 1, 0, 0);
    };
    draw(classify_);
    for (const Pipeline& p : resolves_) draw(p);
    cmd.endRendering();
  });
}

}  // namespace oit
