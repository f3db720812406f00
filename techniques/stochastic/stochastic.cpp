// stochastic: stochastic transparency (Enderton, Sintorn, Shirley and Luebke, I3D 2010) with
// alpha correction, in three geometry passes: the exact total alpha (a product of 1 - alpha);
// a stochastic depth buffer of S samples a pixel, each fragment writing into a random subset
// of them that covers alpha of the pixel on average; and an accumulation of each fragment's
// color into the samples where it is not behind that depth. The composite averages the
// samples, normalizes by their alpha and covers the exact total alpha. Its error is noise (and
// alpha quantized to 1/S), not bias: `stratified=1` makes each fragment cover exactly
// floor(alpha * S + u) samples (the count stratified, after Laine and Karras 2011).
//
// Where this differs from the paper: the opaque depth is tested in the shaders (its buffers are
// multisampled, our opaque depth is not), and the noise is a fixed hash of pixel, primitive
// and depth, so a still frame is the same every time.

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"
#include "techniques/technique.hpp"

namespace oit::stochastic {
namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;
constexpr auto kAccumFormat = vk::Format::eR16G16B16A16Sfloat;
constexpr auto kRevealFormat = vk::Format::eR16Unorm;

class Stochastic : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    samples_ = uint32_t(s.knobs.at("samples"));
    const uint32_t stratified = uint32_t(s.knobs.at("stratified"));
    const auto color_usage =
        vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled;
    reveal_ = s.memory.image(kRevealFormat, s.extent.size(), color_usage, "total alpha");
    accum_ =
        s.memory.image(kAccumFormat, s.extent.size(), color_usage, "stochastic color", 0, samples_);
    depth_ = s.memory.image(kDepthFormat, s.extent.size(),
                            vk::ImageUsageFlagBits::eDepthStencilAttachment, "stochastic depth", 0,
                            samples_);
    counters_ = s.memory.counters(sizeof(shaderio::StochasticCounters));
    sampler_ = make_nearest_sampler(gpu);
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    set_ = std::make_unique<DescriptorSet>(
        gpu, std::vector{storage_buffer(OIT_BINDING_STOCHASTIC_COUNTERS, counters_.device, frag),
                         opaque_depth(OIT_BINDING_STOCHASTIC_OPAQUE_DEPTH, s.targets, frag),
                         sampled_image(OIT_BINDING_STOCHASTIC_ACCUM, accum_, kShaderReadLayout,
                                       *sampler_, frag),
                         sampled_image(OIT_BINDING_STOCHASTIC_REVEAL, reveal_, kShaderReadLayout,
                                       *sampler_, frag)});

    const std::vector layouts{s.scene.frame_layout(), set_->layout()};
    const SpecConstants constants{{OIT_SPEC_STOCHASTIC_SAMPLES, samples_},
                                  {OIT_SPEC_STOCHASTIC_STRATIFIED, stratified},
                                  {OIT_SPEC_STOCHASTIC_SEED, uint32_t(s.knobs.at("seed"))}};
    alpha_ = make_graphics_pipeline(gpu, {.fragment = "stochastic/alpha.frag",
                                          .set_layouts = layouts,
                                          .color_formats = {kRevealFormat},
                                          .blends = {blend_revealage()},
                                          .depth_format = kDepthFormat,
                                          .depth_test = true,
                                          .fragment_constants = constants});
    depth_pass_ = make_graphics_pipeline(gpu, {.fragment = "stochastic/depth.frag",
                                               .set_layouts = layouts,
                                               .depth_format = kDepthFormat,
                                               .depth_test = true,
                                               .depth_write = true,
                                               .fragment_constants = constants,
                                               .samples = samples_});
    accumulate_ = make_graphics_pipeline(gpu, {.fragment = "stochastic/accumulate.frag",
                                               .set_layouts = layouts,
                                               .color_formats = {kAccumFormat},
                                               .blends = {blend_sum()},
                                               .depth_format = kDepthFormat,
                                               .depth_test = true,
                                               .depth_compare = vk::CompareOp::eLessOrEqual,
                                               .fragment_constants = constants,
                                               .samples = samples_});
    composite_ = make_composite_pipeline(gpu, "stochastic/composite.frag", layouts, constants);
    fragments_ = s.complexity.total;  // the harness's count, to set what it composited beside
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    frame.geometry("alpha", {.pipeline = &alpha_,
                             .set = set_->set(),
                             .colors = {cleared(reveal_, 1.0f)},
                             .before = [&](vk::CommandBuffer cmd) {
                               clear_counters(cmd, counters_.device, Stage::eFragmentShader);
                             }});
    const auto draw = [&](vk::CommandBuffer cmd, const Pipeline& p) {
      cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *p);
      cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *p.layout, OIT_SET_TECHNIQUE,
                             set_->set(), nullptr);
      frame.scene().draw(cmd, *p.layout, true);
      cmd.endRendering();
    };
    frame.pass(
        "depth",
        [&](vk::CommandBuffer cmd) {
          frame.use(cmd, depth_, ImageUse::kDepthAttachment, Contents::kDiscard);
          begin_rendering(cmd, frame.extent().size(), {},
                          DepthTarget{.image = &depth_,
                                      .load = vk::AttachmentLoadOp::eClear,
                                      .store = vk::AttachmentStoreOp::eStore});
          draw(cmd, depth_pass_);
        },
        OpaqueDepth::kSampled);
    frame.pass("accumulate", [&](vk::CommandBuffer cmd) {
      frame.use(cmd, depth_, ImageUse::kDepthAttachment);  // tested, as the depth pass left it
      frame.use(cmd, accum_, ImageUse::kColorAttachment, Contents::kDiscard);
      const ColorTarget accum = cleared(accum_);
      begin_rendering(cmd, frame.extent().size(), {&accum, 1}, DepthTarget{.image = &depth_});
      draw(cmd, accumulate_);
      frame.use(cmd, accum_, ImageUse::kSampled);
    });
    frame.composite("composite", composite_, set_->set());
  }

  TechniqueStats collect(const Gpu&) override {
    const auto c = counters_.read<shaderio::StochasticCounters>();
    // Every fragment is in the total alpha; its color reaches the image through the samples.
    return blended_stats(fragments_, c.shaded, 3,
                         {{"samples", samples_}, {"unsampled", c.unsampled}});
  }

 private:
  uint32_t samples_ = 4;
  Image reveal_, accum_, depth_;
  Counters counters_;
  vk::raii::Sampler sampler_{nullptr};
  std::unique_ptr<DescriptorSet> set_;
  Pipeline alpha_, depth_pass_, accumulate_, composite_;
  uint64_t fragments_ = 0;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(
    Stochastic,
    {.name = "stochastic",
     .summary = "random sample masks: a stochastic depth buffer, then color where visible",
     .paper = "Enderton et al. 2010, Stochastic Transparency (alpha correction); "
              "Laine and Karras 2011, Stratified Sampling for Stochastic Transparency",
     .kind = TechniqueKind::kApproximate,
     .tags = {"stochastic"},
     .knobs = {{"samples",
                4,
                1,
                0,
                "samples per pixel of the stochastic buffers (lavapipe renders 4; GPUs 4 and 8)",
                {4, 8},
                {{"4", 4}, {"8", 8}}},
               {"stratified",
                0,
                0,
                1,
                "1: each fragment covers exactly floor(alpha * S + u) samples; 0: each sample "
                "independently with probability alpha",
                {0, 1}},
               {"seed",
                0,
                0,
                65535,
                "another noise, for the spread over seeds (tests): mixed into every mask's seed; "
                "0 is the default noise",
                {}}},
     .passes = {"alpha", "depth", "accumulate", "composite"},
     .one_sample_why = "its own buffers are the multisampled ones",
     .needs = {{.feature = sample_count(4), .knob = "samples", .values = {4}},
               {.feature = sample_count(8), .knob = "samples", .values = {8}}},
     // Measured on lavapipe at 160x120 at the defaults (docs/techniques.md), as
     // weighted-blended's: 1.3x the RMSE and the fraction seen plus 1%; one layer is exact (alpha
     // correction: the noise divides out where one fragment is all there is).
     .error_bounds = {{"layers:n=1", 1e-3, 0.0},
                      {"quads", 0.02, 0.19},
                      {"teapot:tess=4", 0.016, 0.12},
                      {"dragon:res=4", 0.015, 0.16},
                      {"layers:n=64", 0.039, 1},
                      {"intersecting", 0.021, 0.16},
                      {"many-draws", 0.042, 0.31},
                      {"coplanar", 0.026, 0.29},
                      {"faint", 0.002, 0.031},
                      {"dense", 0.018, 0.13},
                      {"mecha", 0.0086, 0.044},
                      {"clustered", 0.032, 1},
                      {"particles", 0.015, 0.15},
                      {"foliage", 0.015, 0.13},
                      {"glass", 0.018, 0.21}}});

}  // namespace oit::stochastic
