// weighted-blended: weighted blended OIT (McGuire and Bavoil, JCGT 2013). One geometry pass adds
// every fragment's premultiplied color times a depth weight into an RGBA16F accumulation and
// multiplies its (1 - alpha) into a revealage target; a full-screen pass composites the
// weighted average color over the opaque image with coverage 1 - revealage. Bounded memory
// (10 or 9 bytes a pixel), no sort, one geometry pass: approximate wherever a pixel has more
// than one layer, exact (to the targets' precision) where it has one.
#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"
#include "techniques/technique.hpp"

namespace oit::weighted_blended {
namespace {

constexpr auto kAccumFormat = vk::Format::eR16G16B16A16Sfloat;

class WeightedBlended : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    const vk::Format reveal_format =
        s.knobs.at("r8_revealage") ? vk::Format::eR8Unorm : vk::Format::eR16Unorm;
    const auto usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled;
    accum_ = s.memory.image(kAccumFormat, s.extent.size(), usage, "accumulation");
    reveal_ = s.memory.image(reveal_format, s.extent.size(), usage, "revealage");
    counters_ = s.memory.counters(sizeof(shaderio::WeightedCounters));
    sampler_ = make_nearest_sampler(gpu);
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    set_ = std::make_unique<DescriptorSet>(
        gpu, std::vector{storage_buffer(OIT_BINDING_WEIGHTED_COUNTERS, counters_.device, frag),
                         sampled_image(OIT_BINDING_WEIGHTED_ACCUM, accum_, kShaderReadLayout,
                                       *sampler_, frag),
                         sampled_image(OIT_BINDING_WEIGHTED_REVEAL, reveal_, kShaderReadLayout,
                                       *sampler_, frag)});
    const std::vector layouts{s.scene.frame_layout(), set_->layout()};
    accumulate_ = make_graphics_pipeline(
        gpu, {.fragment = "weighted_blended/accumulate.frag",
              .set_layouts = layouts,
              .color_formats = {kAccumFormat, reveal_format},
              .blends = {blend_sum(), blend_revealage()},
              .depth_format = kDepthFormat,
              .depth_test = true,
              .fragment_constants = {{OIT_SPEC_WEIGHT, uint32_t(s.knobs.at("weight"))}}});
    composite_ = make_composite_pipeline(gpu, "weighted_blended/composite.frag", layouts);
    fragments_ = s.complexity.total;  // the harness's count, to set what it composited beside
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    frame.geometry("accumulate", {.pipeline = &accumulate_,
                                  .set = set_->set(),
                                  .colors = {cleared(accum_, 0.0f), cleared(reveal_, 1.0f)},
                                  .before = [&](vk::CommandBuffer cmd) {
                                    clear_counters(cmd, counters_.device,
                                                   vk::PipelineStageFlagBits2::eFragmentShader);
                                  }});
    frame.composite("composite", composite_, set_->set());
  }

  TechniqueStats collect(const Gpu&) override {
    const auto c = counters_.read<shaderio::WeightedCounters>();
    // Every fragment is blended, none stored: its error is the weighting's, not a loss.
    return blended_stats(fragments_, c.composited, 1, {{"overflow_pixels", c.overflow}});
  }

 private:
  Image accum_, reveal_;
  Counters counters_;
  vk::raii::Sampler sampler_{nullptr};
  std::unique_ptr<DescriptorSet> set_;
  Pipeline accumulate_, composite_;
  uint64_t fragments_ = 0;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(
    WeightedBlended,
    {.name = "weighted-blended",
     .summary = "one additive pass weighted by depth, one composite; no sort, bounded memory",
     .paper = "McGuire and Bavoil 2013, Weighted Blended Order-Independent Transparency",
     .kind = TechniqueKind::kApproximate,
     .tags = {"blended"},
     .knobs = {{"weight",
                10,
                7,
                10,
                "the paper's weight function by equation: 7-9 of the view distance (tuned for "
                "depths to 500 units), 10 of the window depth; constant: 1 (a plain average)",
                {7, 8, 9, 10, 0},
                {{"constant", 0}}},
               {"r8_revealage", 0, 0, 1, "1: an R8 revealage target; 0: R16", {0, 1}}},
     .passes = {"accumulate", "composite"},
     .one_sample_why = "its accumulation targets are single-sampled",
     .needs = {{independent_blend(), "its accumulation's sum beside its revealage's product"},
               {blended_target(kAccumFormat), "its accumulation"},
               {blended_target(vk::Format::eR16Unorm), "its revealage", "r8_revealage", {0}},
               {blended_target(vk::Format::eR8Unorm), "its revealage", "r8_revealage", {1}}},
     // Measured on lavapipe at 160x120 and 512x384 (the same to 3%; docs/techniques.md): one layer
     // is exact by the paper's argument; elsewhere 1.3x the RMSE and the fraction seen, plus 1% of
     // pixels, to hold on other rasterizers. The stability suite's scenes are all here.
     .error_bounds = {{"layers:n=1", 1e-3, 0.0},
                      {"quads", 0.02, 0.21},
                      {"teapot:tess=4", 0.014, 0.13},
                      {"dragon:res=4", 0.019, 0.16},
                      {"layers:n=64", 0.012, 1.0},  // the H200: 0.0086, every pixel just over
                      {"intersecting", 0.019, 0.15},
                      {"many-draws", 0.055, 0.31},
                      {"coplanar", 0.027, 0.29},
                      {"faint", 0.0024, 0.045},
                      {"dense", 0.066, 0.14},
                      {"mecha", 0.005, 0.034},
                      {"clustered", 0.021, 1.0},
                      {"particles", 0.022, 0.13},
                      {"foliage", 0.025, 0.13},
                      {"glass", 0.017, 0.23}}});

}  // namespace oit::weighted_blended
