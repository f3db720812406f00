// depth-peeling: front-to-back depth peeling (Everitt 2001). Each pass renders the transparent
// geometry again, keeping with the depth test the nearest fragment behind the layer peeled
// before, and blends that layer under the accumulation. The passes stop when an occlusion query
// sees nothing peeled, or at max_passes; fragments never peeled are counted.
//
// Each frame decides as the paper's loop does: after every pass the CPU reads what it peeled
// and stops at zero, a round trip inside the measured frame (its "readback wait" part);
// reuse_passes=1 takes the previous frame's count instead, the common shortcut. Where this
// differs from the paper: peeled pixels are counted by an atomic in the blend pass (an
// occlusion query there, with no depth attachment, counts discarded samples too on NVIDIA).
// The scene's fragments are counted once, at allocation, by an occlusion query over a
// depth-tested pass, as in the paper. The layers are blended under a 32-bit float accumulation
// (the paper used the framebuffer).
#include <fmt/format.h>

#include <cstring>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/depth_peeling/peel_loop.hpp"
#include "techniques/multisample.hpp"

namespace oit::depth_peeling {
namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

class DepthPeeling : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    max_passes_ = uint32_t(s.knobs.at("max_passes"));
    reuse_ = s.knobs.at("reuse_passes") != 0;
    const auto depth_usage = vk::ImageUsageFlagBits::eDepthStencilAttachment |
                             vk::ImageUsageFlagBits::eSampled |
                             vk::ImageUsageFlagBits::eTransferDst;
    for (int i = 0; i < 2; ++i)
      depth_[i] = s.memory.image(kDepthFormat, s.extent.size(), depth_usage,
                                 fmt::format("peel depth {}", i));
    const auto color_usage =
        vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled;
    layer_ = s.memory.image(kColorFormat, s.extent.size(), color_usage, "peeled layer");
    accumulation_format_ = color_blendable(gpu, vk::Format::eR32G32B32A32Sfloat)
                               ? vk::Format::eR32G32B32A32Sfloat
                               : vk::Format::eR16G16B16A16Sfloat;
    accumulation_ =
        s.memory.image(accumulation_format_, s.extent.size(), color_usage, "accumulation");
    sampler_ = make_nearest_sampler(gpu);
    queries_ = vk::raii::QueryPool(gpu.device(),
                                   {.queryType = vk::QueryType::eOcclusion, .queryCount = 1});
    using Usage = vk::BufferUsageFlagBits;
    params_ = s.memory.buffer(sizeof(shaderio::PeelParams),
                              Usage::eUniformBuffer | Usage::eTransferDst, "pass index");
    counters_ = s.memory.counters(sizeof(shaderio::PeelCounters));
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    for (int i = 0; i < 2; ++i) {
      // Pass parity i writes depth_[i] and reads the other as the previous layer.
      sets_[i] = std::make_unique<DescriptorSet>(
          gpu, std::vector{opaque_depth(OIT_BINDING_PEEL_OPAQUE_DEPTH, s.targets, frag),
                           sampled_image(OIT_BINDING_PEEL_PREVIOUS, depth_[1 - i],
                                         kSampledDepthLayout, *sampler_, frag),
                           sampled_image(OIT_BINDING_PEEL_LAYER_COLOR, layer_, kShaderReadLayout,
                                         *sampler_, frag),
                           sampled_image(OIT_BINDING_PEEL_LAYER_DEPTH, depth_[i],
                                         kSampledDepthLayout, *sampler_, frag),
                           sampled_image(OIT_BINDING_PEEL_ACCUMULATION, accumulation_,
                                         kShaderReadLayout, *sampler_, frag),
                           uniform_buffer(OIT_BINDING_PEEL_PARAMS, params_, frag),
                           storage_buffer(OIT_BINDING_PEEL_COUNTERS, counters_.device, frag)});
    }
    const std::vector layouts{s.scene.frame_layout(), sets_[0]->layout()};
    peel_ = make_graphics_pipeline(gpu, {.fragment = "depth_peeling/peel.frag",
                                         .set_layouts = layouts,
                                         .color_formats = {kColorFormat},
                                         .blends = {blend_none()},
                                         .depth_format = kDepthFormat,
                                         .depth_test = true,
                                         .depth_write = true});
    // Under: dst + (1 - dst.a) * src.
    const auto under =
        blend_op(vk::BlendOp::eAdd, vk::BlendFactor::eOneMinusDstAlpha, vk::BlendFactor::eOne);
    under_ = make_graphics_pipeline(gpu, {.vertex = "common/fullscreen.vert",
                                          .fragment = "depth_peeling/under.frag",
                                          .set_layouts = layouts,
                                          .color_formats = {accumulation_format_},
                                          .blends = {under}});
    final_ = make_composite_pipeline(gpu, "depth_peeling/final.frag", layouts);
    count_ = make_graphics_pipeline(gpu, {.fragment = "depth_peeling/count.frag",
                                          .set_layouts = layouts,
                                          .depth_format = kDepthFormat,
                                          .depth_test = true});
    count_fragments(gpu, s);
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    passes_ = record_peels(frame, max_passes_, reuse_, passes_, counters_.host,
                           [&](uint32_t i, vk::CommandBuffer cmd) {
                             if (i == 0) clear(frame, cmd);
                             record_peel(frame, cmd, i);
                           });
    frame.composite("composite", final_, sets_[0]->set(), [&](vk::CommandBuffer cmd) {
      frame.use(cmd, accumulation_, ImageUse::kSampled);
    });
  }

  TechniqueStats collect(const Gpu&) override {
    return peel_stats(read_counters(), total_, passes_, max_passes_, passes_);
  }

 private:
  // Clears the counters and the "previous layer" depth to 0 (nothing peeled yet).
  void clear(FrameRecorder& frame, vk::CommandBuffer cmd) {
    clear_counters(cmd, counters_.device, Stage::eFragmentShader);
    frame.use(cmd, depth_[1], ImageUse::kTransferDst);
    cmd.clearDepthStencilImage(
        *depth_[1], vk::ImageLayout::eTransferDstOptimal, vk::ClearDepthStencilValue{0.0f, 0},
        vk::ImageSubresourceRange{vk::ImageAspectFlagBits::eDepth, 0, 1, 0, 1});
    frame.use(cmd, depth_[1], ImageUse::kSampled);
  }

  void record_peel(FrameRecorder& frame, vk::CommandBuffer cmd, uint32_t i) {
    const Image& depth = depth_[i % 2];
    const vk::DescriptorSet set = sets_[i % 2]->set();
    // Pass 0 takes the cleared depth_[0]; later passes the one read as "previous" two passes ago.
    frame.use(cmd, depth, ImageUse::kDepthAttachment);
    frame.use(cmd, layer_, ImageUse::kColorAttachment, Contents::kDiscard);
    const ColorTarget layer{.image = &layer_, .load = vk::AttachmentLoadOp::eClear};
    begin_rendering(cmd, frame.extent().size(), {&layer, 1},
                    DepthTarget{.image = &depth,
                                .load = vk::AttachmentLoadOp::eClear,
                                .store = vk::AttachmentStoreOp::eStore});
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *peel_);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *peel_.layout, OIT_SET_TECHNIQUE, set,
                           nullptr);
    frame.scene().draw(cmd, *peel_.layout, true);
    cmd.endRendering();
    frame.use(cmd, depth, ImageUse::kSampled);
    frame.use(cmd, layer_, ImageUse::kSampled);
    frame.use(cmd, accumulation_, ImageUse::kColorAttachment);  // cleared by pass 0, then loaded
    const shaderio::PeelParams params{.pass = i};               // for the blend pass's counter
    update_uniform(cmd, params_, &params, sizeof(params), Stage::eFragmentShader);
    const ColorTarget acc{
        .image = &accumulation_,
        .load = i == 0 ? vk::AttachmentLoadOp::eClear : vk::AttachmentLoadOp::eLoad};
    begin_rendering(cmd, frame.extent().size(), {&acc, 1}, std::nullopt);
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *under_);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *under_.layout, OIT_SET_FRAME,
                           {frame.scene().frame_set(), set}, nullptr);
    cmd.draw(3, 1, 0, 0);
    cmd.endRendering();
  }

  // The fragments in front of the opaque depth, once, by the occlusion query (after an opaque
  // pass of its own).
  void count_fragments(const Gpu& gpu, const TechniqueSetup& s) {
    s.run_frame(gpu, [&](FrameRecorder& frame) {
      frame.pass(
          "count",
          [&](vk::CommandBuffer cmd) {
            cmd.resetQueryPool(*queries_, 0, 1);
            begin_rendering(cmd, s.extent.size(), {}, DepthTarget{.image = &s.targets.depth});
            cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *count_);
            cmd.beginQuery(*queries_, 0, vk::QueryControlFlagBits::ePrecise);
            s.scene.draw(cmd, *count_.layout, true);
            cmd.endQuery(*queries_, 0);
            cmd.endRendering();
          },
          OpaqueDepth::kAttachment);
    });
    total_ = query(0);
  }

  shaderio::PeelCounters read_counters() const { return counters_.read<shaderio::PeelCounters>(); }

  uint64_t query(uint32_t index) const {
    const auto [r, v] = queries_.getResult<uint64_t>(
        index, 1, sizeof(uint64_t), vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
    return v;
  }

  uint32_t max_passes_ = 64, passes_ = 0;  // passes_: the last frame's
  bool reuse_ = false;
  uint64_t total_ = 0;
  vk::Format accumulation_format_ = vk::Format::eUndefined;
  Image depth_[2], layer_, accumulation_;
  Buffer params_;
  Counters counters_;
  vk::raii::Sampler sampler_{nullptr};
  vk::raii::QueryPool queries_{nullptr};
  std::unique_ptr<DescriptorSet> sets_[2];
  Pipeline peel_, under_, final_, count_;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(DepthPeeling,
                       {.name = "depth-peeling",
                        .summary = "front-to-back depth peeling, one geometry pass per layer",
                        .paper = "Everitt 2001, Interactive Order-Independent Transparency",
                        .tags = {"talk", "peeling"},
                        .knobs = {{"max_passes",
                                   64,
                                   1,
                                   int(shaderio::kMaxPeelPasses),
                                   "cap on peel passes; fragments of deeper layers stay unpeeled",
                                   {1, 2, 3, 4, 6, 8, 12, 16}},
                                  reuse_passes_knob()},
                        .lossless = Knobs{{"max_passes", int(shaderio::kMaxPeelPasses)}},
                        .passes = {"peel *", "readback wait", "composite"},
                        .one_sample_why = "its peel depths and layer colors are single-sampled",
                        .needs = {{occlusion_query_precise(),
                                   "its count of each layer's fragments (when to stop)"}}});

}  // namespace oit::depth_peeling
