// moment-based: moment-based OIT (Münstermann, Krumpen, Klein and Peters, I3D 2018) with 4 or 6
// power moments in 32-bit float targets. A first geometry pass adds each fragment's absorbance
// and its absorbance-weighted powers of depth; a second renders the geometry again and weights
// each fragment by the transmittance in front of it, estimated from the moments (the bound of
// the Hamburger moment problem, with the paper's bias and overestimation); a composite
// normalizes. Bounded memory, two geometry passes, no sort: approximate, and biased (the
// estimate errs towards more light from the far layers where moments cannot resolve depth).
//
// Where this differs from the paper: depth is the window depth mapped to [-1, 1] (the paper
// warps the view depth logarithmically between near and far planes); the 16-bit storage, the
// trigonometric moments and 8 power moments (a quartic per fragment) are not built yet.
#include <bit>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"
#include "techniques/technique.hpp"

namespace oit {
namespace {

constexpr auto kSampled = vk::ImageLayout::eShaderReadOnlyOptimal;
constexpr auto kLightFormat = vk::Format::eR16G16B16A16Sfloat;

class MomentBased : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    require_single_sample(s, "its moment targets are single-sampled");
    moments_ = s.knobs.at("moments");
    const bool six = moments_ == 6;
    const auto usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled;
    b0_ = s.memory.image(vk::Format::eR32Sfloat, s.extent.size(), usage, "zeroth moment");
    low_ = s.memory.image(vk::Format::eR32G32B32A32Sfloat, s.extent.size(), usage, "moments 1-4");
    if (six)
      high_ = s.memory.image(vk::Format::eR32G32Sfloat, s.extent.size(), usage, "moments 5-6");
    light_ = s.memory.image(kLightFormat, s.extent.size(), usage, "light");
    counters_ = s.memory.counters(sizeof(shaderio::MomentCounters));
    sampler_ = make_nearest_sampler(gpu);
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    const auto sampled = vk::DescriptorType::eCombinedImageSampler;
    std::vector bindings{
        binding(OIT_BINDING_MOMENTS_COUNTERS, vk::DescriptorType::eStorageBuffer, frag),
        binding(OIT_BINDING_MOMENTS_B0, sampled, frag),
        binding(OIT_BINDING_MOMENTS_LOW, sampled, frag),
        binding(OIT_BINDING_MOMENTS_LIGHT, sampled, frag)};
    if (six) bindings.push_back(binding(OIT_BINDING_MOMENTS_HIGH, sampled, frag));
    set_ = std::make_unique<DescriptorSet>(gpu, std::move(bindings));
    set_->write(OIT_BINDING_MOMENTS_COUNTERS, counters_.device);
    set_->write(OIT_BINDING_MOMENTS_B0, b0_, kSampled, *sampler_);
    set_->write(OIT_BINDING_MOMENTS_LOW, low_, kSampled, *sampler_);
    set_->write(OIT_BINDING_MOMENTS_LIGHT, light_, kSampled, *sampler_);
    if (six) set_->write(OIT_BINDING_MOMENTS_HIGH, high_, kSampled, *sampler_);

    const std::vector layouts{s.scene.frame_layout(), set_->layout()};
    const auto add = blend_sum();
    GraphicsPipelineDesc generate{
        .fragment = six ? "moment_based/generate6.frag" : "moment_based/generate4.frag",
        .set_layouts = layouts,
        .color_formats = {vk::Format::eR32Sfloat, vk::Format::eR32G32B32A32Sfloat},
        .blends = {add, add},
        .depth_format = kDepthFormat,
        .depth_test = true};
    if (six) {
      generate.color_formats.push_back(vk::Format::eR32G32Sfloat);
      generate.blends.push_back(add);
    }
    generate_ = make_graphics_pipeline(gpu, generate);
    // The paper's recommended bias for 32-bit storage (its supplementary material).
    const float bias = six ? 5e-6f : 5e-7f;
    resolve_ = make_graphics_pipeline(
        gpu, {.fragment = six ? "moment_based/resolve6.frag" : "moment_based/resolve4.frag",
              .set_layouts = layouts,
              .color_formats = {kLightFormat},
              .blends = {add},
              .depth_format = kDepthFormat,
              .depth_test = true,
              .fragment_constants = {{OIT_SPEC_MOMENT_BIAS, std::bit_cast<uint32_t>(bias)}}});
    composite_ = make_graphics_pipeline(gpu, {.vertex = "common/fullscreen.vert",
                                              .fragment = "moment_based/composite.frag",
                                              .set_layouts = layouts,
                                              .color_formats = {kColorFormat},
                                              .blends = {blend_over()}});
    fragments_ = s.complexity.total;  // the harness's count, to set what it composited beside
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    std::vector<ColorTarget> moments{cleared(b0_), cleared(low_)};
    if (moments_ == 6) moments.push_back(cleared(high_));
    frame.geometry("moments", {.pipeline = &generate_,
                               .set = set_->set(),
                               .colors = moments,
                               .before = [&](vk::CommandBuffer cmd) {
                                 clear_counters(cmd, counters_.device,
                                                vk::PipelineStageFlagBits2::eFragmentShader);
                               }});
    frame.geometry("resolve",
                   {.pipeline = &resolve_, .set = set_->set(), .colors = {cleared(light_)}});
    frame.composite("composite", composite_, set_->set());
  }

  TechniqueStats collect(const Gpu&) override {
    const auto c = counters_.read<shaderio::MomentCounters>();
    return {.fragments = fragments_,
            .stored = c.composited,
            .dropped = fragments_ - std::min<uint64_t>(fragments_, c.composited),
            .passes = 2,
            .counters = {{"moments", uint64_t(moments_)}, {"moment_fragments", c.generated}}};
  }

 private:
  int moments_ = 4;
  Image b0_, low_, high_, light_;
  Counters counters_;
  vk::raii::Sampler sampler_{nullptr};
  std::unique_ptr<DescriptorSet> set_;
  Pipeline generate_, resolve_, composite_;
  uint64_t fragments_ = 0;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(
    MomentBased,
    {.name = "moment-based",
     .summary = "power moments of absorbance over depth, two additive passes, a composite",
     .paper = "Münstermann et al. 2018, Moment-Based Order-Independent Transparency",
     .kind = TechniqueKind::kApproximate,
     .tags = {"blended"},
     .knobs = {{"moments",
                4,
                1,
                0,
                "power moments kept per pixel (32-bit floats): 4 (20 bytes a pixel) or 6 (28)",
                {4, 6},
                {{"4", 4}, {"6", 6}}}},
     .passes = {"moments", "resolve", "composite"},
     // Measured on lavapipe at 160x120 with 4 moments (README), as weighted-blended's: 1.3x the
     // RMSE and the fraction seen plus 1%; one layer is exact (its own absorbance is all there
     // is, and the composite divides it out).
     .error_bounds = {{"layers:n=1", 1e-3, 0.0},
                      {"quads", 0.0084, 0.11},
                      {"teapot:tess=4", 0.0019, 0.032},
                      {"dragon:res=4", 0.0025, 0.027},
                      {"layers:n=64", 0.0096, 1},
                      {"intersecting", 0.0073, 0.11},
                      {"many-draws", 0.02, 0.28},
                      {"coplanar", 0.041, 0.3},
                      {"faint", 0.0016, 0.017},
                      {"dense", 0.018, 0.07},
                      {"mecha", 0.0014, 0.015},
                      {"clustered", 0.0085, 1},
                      {"particles", 0.012, 0.14},
                      {"foliage", 0.0083, 0.094},
                      {"glass", 0.013, 0.099}}});

}  // namespace oit
