// dual-depth-peeling: dual depth peeling (Bavoil and Myers 2008). MAX blending of (-z, z) keeps
// each pixel's nearest and farthest unpeeled depth, so every pass peels two layers, one from
// each end: about N/2 + 1 passes for N layers. Same stop rule, cap and counting as
// depth-peeling: each frame reads what a pass peeled before deciding on the next (a round trip
// in the frame; reuse_passes=1 takes the previous frame's count), and fragments never peeled
// are counted.
//
// Where this differs from the paper: the front and back layers are blended straight into
// persistent float accumulations (under and over blending, with independent blend states)
// instead of MAX-blended temporaries plus a back-blend pass per peel; that saves a full-screen
// pass per peel and keeps both fragments when two share the nearest or farthest depth (the
// paper's MAX keeps one), in the order they arrive: those are counted as `unordered` (a per-pixel
// tie count per pass). Peeled fragments are counted with an atomic per pass.
#include <fmt/format.h>

#include <cstring>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/depth_peeling/peel_loop.hpp"
#include "techniques/multisample.hpp"

namespace oit::dual_depth_peeling {
namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;
constexpr auto kMinMaxFormat = vk::Format::eR32G32Sfloat;
constexpr auto kAccumulationFormat = vk::Format::eR32G32B32A32Sfloat;

class DualDepthPeeling : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    max_passes_ = uint32_t(s.knobs.at("max_passes"));
    reuse_ = s.knobs.at("reuse_passes") != 0;
    const auto usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled;
    for (int i = 0; i < 2; ++i)
      minmax_[i] =
          s.memory.image(kMinMaxFormat, s.extent.size(), usage, fmt::format("min-max depth {}", i));
    front_ = s.memory.image(kAccumulationFormat, s.extent.size(), usage, "front accumulation");
    back_ = s.memory.image(kAccumulationFormat, s.extent.size(), usage, "back accumulation");
    using Usage = vk::BufferUsageFlagBits;
    params_ = s.memory.buffer(sizeof(shaderio::PeelParams),
                              Usage::eUniformBuffer | Usage::eTransferDst, "pass index");
    counters_ = s.memory.counters(sizeof(shaderio::PeelCounters));
    ties_ = s.memory.buffer(2 * sizeof(uint32_t) * s.extent.pixels(),
                            Usage::eStorageBuffer | Usage::eTransferDst, "equal-depth counts");
    sampler_ = make_nearest_sampler(gpu);
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    for (int i = 0; i < 2; ++i) {
      sets_[i] = std::make_unique<DescriptorSet>(
          gpu,
          std::vector{
              opaque_depth(OIT_BINDING_DUAL_OPAQUE_DEPTH, s.targets, frag),
              sampled_image(OIT_BINDING_DUAL_MINMAX, minmax_[i], kShaderReadLayout, *sampler_,
                            frag),
              sampled_image(OIT_BINDING_DUAL_FRONT, front_, kShaderReadLayout, *sampler_, frag),
              sampled_image(OIT_BINDING_DUAL_BACK, back_, kShaderReadLayout, *sampler_, frag),
              uniform_buffer(OIT_BINDING_DUAL_PARAMS, params_, frag),
              storage_buffer(OIT_BINDING_DUAL_COUNTERS, counters_.device, frag),
              storage_buffer(OIT_BINDING_DUAL_TIES, ties_, frag)});
    }
    const std::vector layouts{s.scene.frame_layout(), sets_[0]->layout()};
    const auto max = blend_op(vk::BlendOp::eMax, vk::BlendFactor::eOne, vk::BlendFactor::eOne);
    init_ = make_graphics_pipeline(gpu, {.fragment = "dual_depth_peeling/init.frag",
                                         .set_layouts = layouts,
                                         .color_formats = {kMinMaxFormat},
                                         .blends = {max}});
    peel_ = make_graphics_pipeline(
        gpu, {.fragment = "dual_depth_peeling/peel.frag",
              .set_layouts = layouts,
              .color_formats = {kMinMaxFormat, kAccumulationFormat, kAccumulationFormat},
              .blends = {max,
                         blend_op(vk::BlendOp::eAdd, vk::BlendFactor::eOneMinusDstAlpha,
                                  vk::BlendFactor::eOne),
                         blend_over()}});
    final_ = make_composite_pipeline(gpu, "dual_depth_peeling/final.frag", layouts);
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    const ColorTarget minmax{.image = &minmax_[0],
                             .load = vk::AttachmentLoadOp::eClear,
                             .clear = vk::ClearColorValue{std::array{-1.0f, -1.0f, 0.0f, 0.0f}}};
    frame.geometry("init", {.pipeline = &init_,
                            .set = sets_[1]->set(),
                            .colors = {minmax},
                            .depth = OpaqueDepth::kSampled,
                            .before = [&](vk::CommandBuffer cmd) {
                              clear_counters(cmd, counters_.device, Stage::eFragmentShader);
                              // Their pass tags are per frame.
                              clear_counters(cmd, ties_, Stage::eFragmentShader);
                            }});
    passes_ = record_peels(frame, max_passes_, reuse_, passes_, counters_.host,
                           [&](uint32_t i, vk::CommandBuffer cmd) { record_peel(frame, cmd, i); });
    if (passes_ == 0) return;
    frame.composite("composite", final_, sets_[0]->set(), [&](vk::CommandBuffer cmd) {
      frame.use(cmd, front_, ImageUse::kSampled);
      frame.use(cmd, back_, ImageUse::kSampled);
    });
  }

  TechniqueStats collect(const Gpu&) override {
    const shaderio::PeelCounters c = read_counters();
    TechniqueStats s = peel_stats(c, c.total, passes_, max_passes_, passes_ + 1);  // + min-max
    s.unordered = c.unordered;
    return s;
  }

 private:
  void record_peel(FrameRecorder& frame, vk::CommandBuffer cmd, uint32_t i) {
    const Image& write = minmax_[(i + 1) % 2];
    const shaderio::PeelParams params{.pass = i};  // for the shader's counter
    update_uniform(cmd, params_, &params, sizeof(params), Stage::eFragmentShader);
    frame.use(cmd, write, ImageUse::kColorAttachment);
    // Cleared by pass 0, then loaded.
    for (const Image* acc : {&front_, &back_}) frame.use(cmd, *acc, ImageUse::kColorAttachment);
    const auto acc_load = i == 0 ? vk::AttachmentLoadOp::eClear : vk::AttachmentLoadOp::eLoad;
    const ColorTarget targets[] = {
        {.image = &write,
         .load = vk::AttachmentLoadOp::eClear,
         .clear = vk::ClearColorValue{std::array{-1.0f, -1.0f, 0.0f, 0.0f}}},
        {.image = &front_, .load = acc_load},
        {.image = &back_, .load = acc_load}};
    begin_rendering(cmd, frame.extent().size(), targets, std::nullopt);
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *peel_);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *peel_.layout, OIT_SET_TECHNIQUE,
                           sets_[i % 2]->set(), nullptr);
    frame.scene().draw(cmd, *peel_.layout, true);
    cmd.endRendering();
    frame.use(cmd, write, ImageUse::kSampled);
  }

  shaderio::PeelCounters read_counters() const { return counters_.read<shaderio::PeelCounters>(); }

  uint32_t max_passes_ = 64, passes_ = 0;  // passes_: the last frame's
  bool reuse_ = false;
  Image minmax_[2], front_, back_;
  Buffer params_, ties_;
  Counters counters_;
  vk::raii::Sampler sampler_{nullptr};
  std::unique_ptr<DescriptorSet> sets_[2];
  Pipeline init_, peel_, final_;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(
    DualDepthPeeling,
    {.name = "dual-depth-peeling",
     .summary = "peels the nearest and farthest layer per pass",
     .paper = "Bavoil and Myers 2008, Order Independent Transparency with Dual Depth Peeling",
     .tags = {"talk", "peeling"},
     .knobs = {{"max_passes",
                64,
                1,
                int(shaderio::kMaxPeelPasses),
                "cap on peel passes (two layers each); deeper layers stay unpeeled",
                {1, 2, 3, 4, 6, 8}},
               reuse_passes_knob()},
     .lossless = Knobs{{"max_passes", int(shaderio::kMaxPeelPasses)}},
     .passes = {"init", "peel *", "readback wait", "composite"},
     .one_sample_why = "its min-max depths and accumulations are single-sampled",
     .needs = {{independent_blend(), "its min-max and accumulation targets' own blends"},
               {blended_target(kMinMaxFormat), "its min-max depths"},
               {blended_target(kAccumulationFormat), "its accumulations"}}});

}  // namespace oit::dual_depth_peeling
