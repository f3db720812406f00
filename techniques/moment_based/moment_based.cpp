// moment-based: moment-based OIT (Münstermann, Krumpen, Klein and Peters, I3D 2018) with 4, 6
// or 8 power moments, or 2, 3 or 4 trigonometric moments, in 32-bit float targets or, with
// storage=16, in 16 bits a moment (below). A first
// geometry pass adds each fragment's absorbance and its absorbance-weighted moments of depth;
// a second renders the geometry again and weights each fragment by the transmittance in front
// of it, estimated from the moments (the bound of the Hamburger or, on the circle, the
// trigonometric moment problem, with the paper's bias and overestimation); a composite
// normalizes. Bounded memory, two geometry passes, no sort: approximate, and biased (the
// estimate errs towards more light from the far layers where moments cannot resolve depth).
//
// Where this differs from the paper: depth is the window depth mapped to [-1, 1] (the paper
// warps the view depth logarithmically between near and far planes); the roots of the cubic
// and quartic kernels of 3 and 4 trigonometric and 8 power moments come from Durand-Kerner's
// iteration, not the paper's closed forms.
//
// storage=16 is the paper's variant on rasterizer-ordered views: the moments, normalized by b0
// and mapped into [0, 1] (shaders/moment_based/quantize.h), are UNORM16 pairs in a buffer that
// each fragment updates inside the pixel's critical section (VK_EXT_fragment_shader_interlock),
// renormalizing as it adds; b0 stays a 32-bit float (4 + 2N bytes a pixel). Its registration
// needs interlock at storage=16: without it (lavapipe) the harness says "not supported".
#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <numbers>
#include <optional>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"
#include "techniques/technique.hpp"

namespace oit::moment_based {
namespace {

constexpr auto kLightFormat = vk::Format::eR16G16B16A16Sfloat;
constexpr int kTrigonometric = 1;  // the basis knob's value for trigonometric moments

// The moment shaders by [storage=16][basis=trigonometric][moments 4, 6, 8] (shaders/moment_based/
// variants.txt declares them): whole names, so that the build checks every one.
struct Variant {
  const char* generate;
  const char* resolve;
};
constexpr Variant kVariants[2][2][3] = {
    {{{"moment_based/generate_power4.frag", "moment_based/resolve_power4.frag"},
      {"moment_based/generate_power6.frag", "moment_based/resolve_power6.frag"},
      {"moment_based/generate_power8.frag", "moment_based/resolve_power8.frag"}},
     {{"moment_based/generate_trig4.frag", "moment_based/resolve_trig4.frag"},
      {"moment_based/generate_trig6.frag", "moment_based/resolve_trig6.frag"},
      {"moment_based/generate_trig8.frag", "moment_based/resolve_trig8.frag"}}},
    {{{"moment_based/generate16_power4.frag", "moment_based/resolve16_power4.frag"},
      {"moment_based/generate16_power6.frag", "moment_based/resolve16_power6.frag"},
      {"moment_based/generate16_power8.frag", "moment_based/resolve16_power8.frag"}},
     {{"moment_based/generate16_trig4.frag", "moment_based/resolve16_trig4.frag"},
      {"moment_based/generate16_trig6.frag", "moment_based/resolve16_trig6.frag"},
      {"moment_based/generate16_trig8.frag", "moment_based/resolve16_trig8.frag"}}}};

// The paper's moment bias (its supplementary material), by real moments kept and storage bits.
float moment_bias(int moments, bool trigonometric, bool half) {
  if (half && trigonometric) return moments == 4 ? 4e-4f : moments == 6 ? 6.5e-4f : 8.5e-4f;
  if (half) return moments == 4 ? 6e-5f : moments == 6 ? 6e-4f : 2.5e-3f;
  if (trigonometric) return moments == 4 ? 4e-7f : moments == 6 ? 8e-7f : 1.5e-6f;
  return moments == 4 ? 5e-7f : moments == 6 ? 5e-6f : 5e-5f;
}

// The shader's circle_to_parameter (trigonometric.glsl), for an angle in [0, 2 pi).
float circle_to_parameter(float angle) {
  const float x = std::cos(angle), y = std::sin(angle);
  float r = std::abs(y) - std::abs(x);
  r = x < 0 ? 2 - r : r;
  return y < 0 ? 6 - r : r;
}

// The paper's wrapping zone of 0.1 pi: depth -1..1 spans the circle but for that angle, and the
// roots in the zone are weighted by a ramp (its wrapping_zone_parameters y, z and w).
SpecConstants wrapping_zone() {
  constexpr float pi = std::numbers::pi_v<float>, angle = 0.1f * pi;
  constexpr float end = 7.0f;  // circle_to_parameter's largest value
  const float scale = 1.0f / (end - circle_to_parameter(2.0f * pi - angle));
  return {{OIT_SPEC_MOMENT_PHASE, std::bit_cast<uint32_t>(pi - 0.5f * angle)},
          {OIT_SPEC_MOMENT_ZONE_SCALE, std::bit_cast<uint32_t>(scale)},
          {OIT_SPEC_MOMENT_ZONE_OFFSET, std::bit_cast<uint32_t>(1.0f - end * scale)}};
}

class MomentBased : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    moments_ = s.knobs.at("moments");
    trigonometric_ = s.knobs.at("basis") == kTrigonometric;
    half_ = s.knobs.at("storage") == 16;
    const auto usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled;
    light_ = s.memory.image(kLightFormat, s.extent.size(), usage, "light");
    counters_ = s.memory.counters(sizeof(shaderio::MomentCounters));
    sampler_ = make_nearest_sampler(gpu);
    const std::vector layouts{s.scene.frame_layout(), make_set(gpu, s)};
    const Variant& variant = kVariants[half_][trigonometric_][moments_ / 2 - 2];
    SpecConstants constants = trigonometric_ ? wrapping_zone() : SpecConstants{};
    const auto add = blend_sum();
    GraphicsPipelineDesc generate{.fragment = variant.generate,
                                  .set_layouts = layouts,
                                  .depth_format = kDepthFormat,
                                  .depth_test = true,
                                  .fragment_constants = constants};
    if (!half_) {
      generate.color_formats = {vk::Format::eR32Sfloat, vk::Format::eR32G32B32A32Sfloat};
      if (high_format()) generate.color_formats.push_back(*high_format());
      generate.blends.assign(generate.color_formats.size(), add);
    }
    generate_ = make_graphics_pipeline(gpu, generate);
    const float bias = moment_bias(moments_, trigonometric_, half_);
    constants.push_back({OIT_SPEC_MOMENT_BIAS, std::bit_cast<uint32_t>(bias)});
    resolve_ = make_graphics_pipeline(gpu, {.fragment = variant.resolve,
                                            .set_layouts = layouts,
                                            .color_formats = {kLightFormat},
                                            .blends = {add},
                                            .depth_format = kDepthFormat,
                                            .depth_test = true,
                                            .fragment_constants = constants});
    composite_ = make_composite_pipeline(
        gpu, half_ ? "moment_based/composite16.frag" : "moment_based/composite.frag", layouts);
    fragments_ = s.complexity.total;  // the harness's count, to set what it composited beside
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    const auto before = [&](vk::CommandBuffer cmd) {
      if (half_) cmd.fillBuffer(*packed_, 0, VK_WHOLE_SIZE, 0);  // b0 = 0: every pixel empty
      clear_counters(cmd, counters_.device, vk::PipelineStageFlagBits2::eFragmentShader);
    };
    std::vector<ColorTarget> moments;
    if (!half_) {
      moments = {cleared(b0_), cleared(low_)};
      if (high_format()) moments.push_back(cleared(high_));
    }
    frame.geometry(
        "moments",
        {.pipeline = &generate_, .set = set_->set(), .colors = moments, .before = before});
    frame.geometry("resolve",
                   {.pipeline = &resolve_, .set = set_->set(), .colors = {cleared(light_)}});
    frame.composite("composite", composite_, set_->set());
  }

  TechniqueStats collect(const Gpu&) override {
    const auto c = counters_.read<shaderio::MomentCounters>();
    return blended_stats(fragments_, c.composited, 2,
                         {{"moments", uint64_t(moments_)},
                          {"trigonometric", trigonometric_ ? 1u : 0u},
                          {"storage_bits", half_ ? 16u : 32u},
                          {"moment_fragments", c.generated}});
  }

 private:
  // 32-bit storage: the third target, for moments past the fourth.
  std::optional<vk::Format> high_format() const {
    if (moments_ == 4) return std::nullopt;
    return moments_ == 6 ? vk::Format::eR32G32Sfloat : vk::Format::eR32G32B32A32Sfloat;
  }

  // The moments' storage (32-bit targets, or the 16-bit buffer) and the set that reads it.
  vk::DescriptorSetLayout make_set(const Gpu& gpu, const TechniqueSetup& s) {
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    std::vector descriptors{
        storage_buffer(OIT_BINDING_MOMENTS_COUNTERS, counters_.device, frag),
        sampled_image(OIT_BINDING_MOMENTS_LIGHT, light_, kShaderReadLayout, *sampler_, frag)};
    if (half_) {
      const uint64_t words = 1 + uint64_t(moments_) / 2;  // b0, then two moments a word
      packed_ = s.memory.buffer(
          uint64_t(s.extent.pixels()) * words * 4,
          vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eTransferDst,
          fmt::format("b0 and {} 16-bit moments", moments_));
      descriptors.push_back(storage_buffer(OIT_BINDING_MOMENTS_PACKED, packed_, frag));
    } else {
      const auto usage =
          vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled;
      b0_ = s.memory.image(vk::Format::eR32Sfloat, s.extent.size(), usage, "zeroth moment");
      low_ = s.memory.image(vk::Format::eR32G32B32A32Sfloat, s.extent.size(), usage, "moments 1-4");
      descriptors.push_back(
          sampled_image(OIT_BINDING_MOMENTS_B0, b0_, kShaderReadLayout, *sampler_, frag));
      descriptors.push_back(
          sampled_image(OIT_BINDING_MOMENTS_LOW, low_, kShaderReadLayout, *sampler_, frag));
      if (high_format()) {
        high_ = s.memory.image(*high_format(), s.extent.size(), usage,
                               fmt::format("moments 5-{}", moments_));
        descriptors.push_back(
            sampled_image(OIT_BINDING_MOMENTS_HIGH, high_, kShaderReadLayout, *sampler_, frag));
      }
    }
    set_ = std::make_unique<DescriptorSet>(gpu, descriptors);
    return set_->layout();
  }

  int moments_ = 4;
  bool trigonometric_ = false, half_ = false;
  Image b0_, low_, high_, light_;
  Buffer packed_;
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
     .summary = "power or trigonometric moments of absorbance over depth, two additive passes, "
                "a composite",
     .paper = "Münstermann et al. 2018, Moment-Based Order-Independent Transparency",
     .kind = TechniqueKind::kApproximate,
     .tags = {"blended"},
     .knobs = {{"moments",
                4,
                1,
                0,
                "real moments kept per pixel beside b0: 4 (20 bytes a pixel in 32-bit floats, 12 "
                "at storage=16), 6 (28, 16) or 8 (36, 20); trigonometric: 2, 3 or 4 complex "
                "moments",
                {4, 6, 8},
                {{"4", 4}, {"6", 6}, {"8", 8}}},
               {"basis",
                0,
                1,
                0,
                "power (z^k) or trigonometric (exp(i k phase(z))) moments",
                {0, kTrigonometric},
                {{"power", 0}, {"trigonometric", kTrigonometric}}},
               {"storage",
                32,
                1,
                0,
                "bits a moment: 32 (float targets, additive blending) or 16 (UNORM16 in the "
                "paper's [0, 1] basis, renormalized in a critical section: needs fragment shader "
                "interlock)",
                {16},
                {{"32", 32}, {"16", 16}}}},
     .passes = {"moments", "resolve", "composite"},
     .one_sample_why = "its moment targets are single-sampled",
     .needs = {{.feature = fragment_shader_interlock(), .knob = "storage", .values = {16}}},
     // Measured on lavapipe at 160x120 with 4 power moments (docs/techniques.md), as
     // weighted-blended's: 1.3x the RMSE and the fraction seen plus 1%; one layer is exact (its own
     // absorbance is all there is, and the composite divides it out).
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
                      {"glass", 0.013, 0.099},
                      // The other moment sets, measured the same way on a few scenes each.
                      {"layers:n=1", 0.001, 0.0, {{"moments", 6}, {"basis", 0}}},
                      {"layers:n=1", 0.001, 0.0, {{"moments", 8}, {"basis", 0}}},
                      {"layers:n=1", 0.001, 0.0, {{"moments", 4}, {"basis", kTrigonometric}}},
                      {"layers:n=1", 0.001, 0.0, {{"moments", 6}, {"basis", kTrigonometric}}},
                      {"layers:n=1", 0.001, 0.0, {{"moments", 8}, {"basis", kTrigonometric}}},
                      {"teapot:tess=4", 0.0019, 0.027, {{"moments", 6}, {"basis", 0}}},
                      {"teapot:tess=4", 0.002, 0.027, {{"moments", 8}, {"basis", 0}}},
                      {"teapot:tess=4", 0.0018, 0.026, {{"moments", 4}, {"basis", kTrigonometric}}},
                      {"teapot:tess=4", 0.0018, 0.026, {{"moments", 6}, {"basis", kTrigonometric}}},
                      {"teapot:tess=4", 0.0018, 0.026, {{"moments", 8}, {"basis", kTrigonometric}}},
                      {"dragon:res=4", 0.0026, 0.023, {{"moments", 6}, {"basis", 0}}},
                      {"dragon:res=4", 0.0027, 0.024, {{"moments", 8}, {"basis", 0}}},
                      {"dragon:res=4", 0.0023, 0.021, {{"moments", 4}, {"basis", kTrigonometric}}},
                      {"dragon:res=4", 0.0022, 0.02, {{"moments", 6}, {"basis", kTrigonometric}}},
                      {"dragon:res=4", 0.002, 0.019, {{"moments", 8}, {"basis", kTrigonometric}}},
                      {"layers:n=64", 0.0095, 1.0, {{"moments", 6}, {"basis", 0}}},
                      {"layers:n=64", 0.0095, 1.0, {{"moments", 8}, {"basis", 0}}},
                      {"layers:n=64", 0.026, 1.0, {{"moments", 4}, {"basis", kTrigonometric}}},
                      {"layers:n=64", 0.0057, 1.0, {{"moments", 6}, {"basis", kTrigonometric}}},
                      {"layers:n=64", 0.0076, 1.0, {{"moments", 8}, {"basis", kTrigonometric}}},
                      {"dense", 0.018, 0.058, {{"moments", 6}, {"basis", 0}}},
                      {"dense", 0.017, 0.057, {{"moments", 8}, {"basis", 0}}},
                      {"dense", 0.017, 0.055, {{"moments", 4}, {"basis", kTrigonometric}}},
                      {"dense", 0.014, 0.042, {{"moments", 6}, {"basis", kTrigonometric}}},
                      {"dense", 0.013, 0.039, {{"moments", 8}, {"basis", kTrigonometric}}},
                      {"glass", 0.012, 0.077, {{"moments", 6}, {"basis", 0}}},
                      {"glass", 0.012, 0.078, {{"moments", 8}, {"basis", 0}}},
                      {"glass", 0.012, 0.078, {{"moments", 4}, {"basis", kTrigonometric}}},
                      {"glass", 0.0081, 0.072, {{"moments", 6}, {"basis", kTrigonometric}}},
                      {"glass", 0.0078, 0.068, {{"moments", 8}, {"basis", kTrigonometric}}}}});

}  // namespace oit::moment_based
