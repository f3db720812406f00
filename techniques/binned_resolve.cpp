#include "techniques/binned_resolve.hpp"

#include <bit>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"

namespace oit {

namespace {
constexpr uint32_t kBins = 5;
using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;
}  // namespace

void BinnedResolve::allocate(const Gpu& gpu, const TechniqueSetup& s, const std::string& classify,
                             const std::string& resolve,
                             const std::vector<vk::DescriptorSetLayout>& layouts,
                             const SpecConstants& constants) {
  require_single_sample(s, "sort=binned bins pixels of one sample");
  bins_ = s.memory.image(kDepthFormat, s.extent.size(),
                         vk::ImageUsageFlagBits::eDepthStencilAttachment, "resolve bins");
  auto write_none = blend_none();
  write_none.colorWriteMask = {};
  SpecConstants classify_k;
  for (const auto& c : constants)
    if (c.first != OIT_SPEC_RESOLVE_SORT) classify_k.push_back(c);
  classify_k.push_back({OIT_SPEC_RESOLVE_SORT, uint32_t(kBinnedSort)});
  classify_ = make_graphics_pipeline(gpu, {.vertex = "common/fullscreen.vert",
                                           .fragment = classify,
                                           .set_layouts = layouts,
                                           .color_formats = {kColorFormat},
                                           .blends = {write_none},
                                           .depth_format = kDepthFormat,
                                           .depth_test = true,
                                           .depth_write = true,
                                           .depth_compare = vk::CompareOp::eAlways,
                                           .fragment_constants = classify_k});
  resolves_.clear();
  for (uint32_t bin = 1; bin <= kBins; ++bin) {
    SpecConstants k = classify_k;
    k.push_back({OIT_SPEC_RESOLVE_BIN, bin});
    const float depth = float(bin) * shaderio::kResolveBinDepth;
    resolves_.push_back(
        make_graphics_pipeline(gpu, {.vertex = "common/fullscreen.vert",
                                     .fragment = resolve,
                                     .set_layouts = layouts,
                                     .color_formats = {kColorFormat},
                                     .blends = {blend_over()},
                                     .depth_format = kDepthFormat,
                                     .depth_test = true,
                                     .depth_compare = vk::CompareOp::eEqual,
                                     .fragment_constants = k,
                                     .vertex_constants = {{0, std::bit_cast<uint32_t>(depth)}}}));
  }
}

void BinnedResolve::record(FrameRecorder& frame, vk::DescriptorSet set) const {
  frame.pass("resolve", [&](vk::CommandBuffer cmd) {
    // The bins are the pass's own: last frame's tests are done with them before the clear.
    image_barrier(cmd, bins_, vk::ImageLayout::eUndefined, vk::ImageLayout::eDepthAttachmentOptimal,
                  Stage::eLateFragmentTests, Access::eDepthStencilAttachmentWrite,
                  Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
                  Access::eDepthStencilAttachmentRead | Access::eDepthStencilAttachmentWrite);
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
