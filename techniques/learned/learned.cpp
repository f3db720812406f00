// learned: a learned resolve, in the spirit of Tsopouridis, Vasilakis and Fudos (2024, Deep and
// Fast Approximate Order Independent Transparency), with our own features, network and training.
// One geometry pass keeps four order-independent sums a pixel (30 bytes): premultiplied color
// and alpha plain (RGBA16F) and weighted by (1 - z)^3 (RGBA32F), alpha weighted by (1 - z)^12
// (R32F) and the product of (1 - alpha) (R16). The composite's network (3 inputs, two tanh
// layers of 16) reads how much coverage the pixel has, how it splits into layers and how far it
// spreads in depth, and places the color on the line from the plain average through the
// front-weighted one (weighted blending's); the coverage is exact. Its weights come from
// techniques/learned/train.py, fit to CPU-rasterized exact images of the scenes in `trained_on`.
#include "harness/sync.hpp"
#include "shaders/learned/interface.h"
#include "techniques/technique.hpp"

namespace oit::learned {
namespace {

constexpr auto kPlainFormat = vk::Format::eR16G16B16A16Sfloat;
constexpr auto kFrontFormat = vk::Format::eR32G32B32A32Sfloat;
constexpr auto kSharpFormat = vk::Format::eR32Sfloat;
constexpr auto kRevealFormat = vk::Format::eR16Unorm;

class Learned : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    const auto usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled;
    plain_ = s.memory.image(kPlainFormat, s.extent.size(), usage, "plain sums");
    front_ = s.memory.image(kFrontFormat, s.extent.size(), usage, "front-weighted sums");
    sharp_ = s.memory.image(kSharpFormat, s.extent.size(), usage, "sharp-weighted alpha");
    reveal_ = s.memory.image(kRevealFormat, s.extent.size(), usage, "revealage");
    counters_ = s.memory.counters(sizeof(shaderio::LearnedCounters));
    sampler_ = make_nearest_sampler(gpu);
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    const auto sampled = [&](uint32_t index, const Image& image) {
      return sampled_image(index, image, kShaderReadLayout, *sampler_, frag);
    };
    set_ = std::make_unique<DescriptorSet>(
        gpu, std::vector{storage_buffer(OIT_BINDING_LEARNED_COUNTERS, counters_.device, frag),
                         sampled(OIT_BINDING_LEARNED_PLAIN, plain_),
                         sampled(OIT_BINDING_LEARNED_FRONT, front_),
                         sampled(OIT_BINDING_LEARNED_SHARP, sharp_),
                         sampled(OIT_BINDING_LEARNED_REVEAL, reveal_)});
    const std::vector layouts{s.scene.frame_layout(), set_->layout()};
    accumulate_ = make_graphics_pipeline(
        gpu, {.fragment = "learned/accumulate.frag",
              .set_layouts = layouts,
              .color_formats = {kPlainFormat, kFrontFormat, kSharpFormat, kRevealFormat},
              .blends = {blend_sum(), blend_sum(), blend_sum(), blend_revealage()},
              .depth_format = kDepthFormat,
              .depth_test = true});
    composite_ =
        make_composite_pipeline(gpu, "learned/composite.frag", layouts,
                                {{OIT_SPEC_LEARNED_NETWORK, uint32_t(s.knobs.at("network"))}});
    fragments_ = s.complexity.total;
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    frame.geometry("accumulate", {.pipeline = &accumulate_,
                                  .set = set_->set(),
                                  .colors = {cleared(plain_, 0.0f), cleared(front_, 0.0f),
                                             cleared(sharp_, 0.0f), cleared(reveal_, 1.0f)},
                                  .before = [&](vk::CommandBuffer cmd) {
                                    clear_counters(cmd, counters_.device,
                                                   vk::PipelineStageFlagBits2::eFragmentShader);
                                  }});
    frame.composite("composite", composite_, set_->set());
  }

  TechniqueStats collect(const Gpu&) override {
    const auto c = counters_.read<shaderio::LearnedCounters>();
    return blended_stats(fragments_, c.composited, 1, {{"clamped_pixels", c.clamped}});
  }

 private:
  Image plain_, front_, sharp_, reveal_;
  Counters counters_;
  vk::raii::Sampler sampler_{nullptr};
  std::unique_ptr<DescriptorSet> set_;
  Pipeline accumulate_, composite_;
  uint64_t fragments_ = 0;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(
    Learned,
    {.name = "learned",
     .summary = "four additive sums a pixel, one pass; a small network in the composite places "
                "the color between the plain and the front-weighted average",
     .paper = "after Tsopouridis, Vasilakis and Fudos 2024, Deep and Fast Approximate Order "
              "Independent Transparency (own features, network and training)",
     .kind = TechniqueKind::kApproximate,
     .tags = {"blended"},
     .knobs = {{"network",
                1,
                0,
                1,
                "1: the network's mix of the plain and front-weighted averages; 0: the front one "
                "alone (weighted blending with (1 - z)^3, what the network starts from)",
                {0, 1}}},
     .passes = {"accumulate", "composite"},
     .one_sample_why = "its feature targets are single-sampled",
     .needs = {{independent_blend(), "its sums beside its revealage's product"},
               {blended_target(kPlainFormat), "its plain sums"},
               {blended_target(kFrontFormat), "its front-weighted sums"},
               {blended_target(kSharpFormat), "its sharp-weighted alpha"},
               {blended_target(kRevealFormat), "its revealage"}},
     // Measured on lavapipe at 160x120 with the committed weights: 1.3x the RMSE and the
     // fraction seen plus 1%, as the other blended methods'. One layer is exact (either average
     // is its color). Retraining moves them: measure again (docs/techniques.md).
     .error_bounds = {{"layers:n=1", 1e-3, 0.0},
                      {"quads", 0.008, 0.1},
                      {"teapot:tess=4", 0.0058, 0.04},
                      {"dragon:res=4", 0.012, 0.08},
                      {"layers:n=64", 0.0057, 0.01},
                      {"intersecting", 0.012, 0.098},
                      {"many-draws", 0.043, 0.23},
                      {"coplanar", 0.026, 0.22},
                      {"faint", 0.0015, 0.016},
                      {"dense", 0.056, 0.11},
                      {"mecha", 0.0036, 0.025},
                      {"clustered", 0.041, 1.0},
                      {"particles", 0.021, 0.09},
                      {"foliage", 0.021, 0.094},
                      {"glass", 0.021, 0.12}},
     .trained_on = {"layers:n=2,alpha=0.5", "layers:n=4", "layers:n=8,alpha=0.4", "layers:n=16",
                    "layers:n=32,alpha=0.1", "layers:n=64,alpha=0.05", "intersecting", "dense",
                    "many-draws", "quads"}});

}  // namespace oit::learned
