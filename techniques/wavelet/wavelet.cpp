// wavelet: wavelet transparency (Aizenshtein, Smal and McGuire 2022). A bounds pass finds each
// pixel's nearest and farthest transparent depth (MAX blending); a second geometry pass adds the
// Haar wavelet coefficients of each fragment's absorbance step over that range (4, 8 or 16 a
// pixel, 32-bit floats in RGBA32F targets, additive blending: no interlock, no sort); a third
// weights each fragment by the transmittance the coefficients put in front of it; a composite
// normalizes and covers the pixel by the total absorbance, which the representation keeps
// exactly (shaders/wavelet/wavelet.glsl). Bounded memory, three geometry passes: approximate.
// Its error is the projection's: within a bin of 1 / rank of the pixel's depth range, fragments
// in front and behind are told apart only by linear interpolation (tests/technique_wavelet.cpp
// holds a CPU model of it to that).
//
// Where this may differ from the paper (its text was not at hand; the method follows its
// abstract and public implementations' outline): the bins span each pixel's own depth range, on
// the warp's scale (window depth by default: it beat the view distance and its logarithm on
// every scene measured); a fragment's own step is taken out of the absorbance in front of it
// exactly; colour is composited as moment-based OIT's is (the paper extends phenomenological
// transparency: no refraction, diffusion or chromatic effects here, which the suite's scenes do
// not have).
#include <fmt/format.h>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"
#include "techniques/technique.hpp"

namespace oit::wavelet {
namespace {

// The coefficient pass by rank (shaders/wavelet/variants.txt): whole names, as the build checks.
const char* generate_shader(uint32_t rank) {
  switch (rank) {
    case 4:
      return "wavelet/generate4.frag";
    case 8:
      return "wavelet/generate8.frag";
    case 16:
      return "wavelet/generate16.frag";
  }
  throw std::logic_error(fmt::format("wavelet: no coefficient pass for rank {}", rank));
}

constexpr auto kLightFormat = vk::Format::eR16G16B16A16Sfloat;
constexpr auto kCoefficientFormat = vk::Format::eR32G32B32A32Sfloat;
constexpr auto kBoundsFormat = vk::Format::eR32G32Sfloat;

class Wavelet : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    rank_ = s.knobs.at("rank");
    const auto usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled;
    for (int i = 0; i < rank_ / 4; ++i)
      coefficients_.push_back(s.memory.image(kCoefficientFormat, s.extent.size(), usage,
                                             fmt::format("coefficients {}-{}", 4 * i, 4 * i + 3)));
    light_ = s.memory.image(kLightFormat, s.extent.size(), usage, "light");
    bounds_ = s.memory.image(kBoundsFormat, s.extent.size(), usage, "depth bounds");
    counters_ = s.memory.counters(sizeof(shaderio::WaveletCounters));
    sampler_ = make_nearest_sampler(gpu);
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    std::vector descriptors{
        storage_buffer(OIT_BINDING_WAVELET_COUNTERS, counters_.device, frag),
        sampled_image(OIT_BINDING_WAVELET_LIGHT, light_, kShaderReadLayout, *sampler_, frag),
        sampled_image(OIT_BINDING_WAVELET_BOUNDS, bounds_, kShaderReadLayout, *sampler_, frag)};
    // The shaders read rank / 4 targets; the set's other bindings repeat the first.
    for (uint32_t i = 0; i < shaderio::kWaveletTargets; ++i)
      descriptors.push_back(sampled_image(OIT_BINDING_WAVELET_COEFFS + i,
                                          coefficients_[i < coefficients_.size() ? i : 0],
                                          kShaderReadLayout, *sampler_, frag));
    set_ = std::make_unique<DescriptorSet>(gpu, descriptors);

    const std::vector layouts{s.scene.frame_layout(), set_->layout()};
    const SpecConstants constants{{OIT_SPEC_WAVELET_RANK, uint32_t(rank_)},
                                  {OIT_SPEC_WAVELET_WARP, uint32_t(s.knobs.at("warp"))}};
    bounds_pass_ = make_graphics_pipeline(
        gpu, {.fragment = "wavelet/bounds.frag",
              .set_layouts = layouts,
              .color_formats = {kBoundsFormat},
              .blends = {blend_op(vk::BlendOp::eMax, vk::BlendFactor::eOne, vk::BlendFactor::eOne)},
              .depth_format = kDepthFormat,
              .depth_test = true});
    const std::vector<vk::Format> formats(coefficients_.size(), kCoefficientFormat);
    generate_ = make_graphics_pipeline(gpu, {.fragment = generate_shader(rank_),
                                             .set_layouts = layouts,
                                             .color_formats = formats,
                                             .blends = std::vector(formats.size(), blend_sum()),
                                             .depth_format = kDepthFormat,
                                             .depth_test = true,
                                             .fragment_constants = constants});
    resolve_ = make_graphics_pipeline(gpu, {.fragment = "wavelet/resolve.frag",
                                            .set_layouts = layouts,
                                            .color_formats = {kLightFormat},
                                            .blends = {blend_sum()},
                                            .depth_format = kDepthFormat,
                                            .depth_test = true,
                                            .fragment_constants = constants});
    composite_ = make_composite_pipeline(gpu, "wavelet/composite.frag", layouts, constants);
    fragments_ = s.complexity.total;  // the harness's count, to set what it composited beside
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    frame.geometry(
        "bounds",
        {.pipeline = &bounds_pass_, .set = set_->set(), .colors = {cleared(bounds_, -1.0f)}});
    std::vector<ColorTarget> targets;
    for (Image& c : coefficients_) targets.push_back(cleared(c, 0.0f));
    frame.geometry("coefficients", {.pipeline = &generate_,
                                    .set = set_->set(),
                                    .colors = targets,
                                    .before = [&](vk::CommandBuffer cmd) {
                                      clear_counters(cmd, counters_.device,
                                                     vk::PipelineStageFlagBits2::eFragmentShader);
                                    }});
    frame.geometry("resolve",
                   {.pipeline = &resolve_, .set = set_->set(), .colors = {cleared(light_, 0.0f)}});
    frame.composite("composite", composite_, set_->set());
  }

  TechniqueStats collect(const Gpu&) override {
    const auto c = counters_.read<shaderio::WaveletCounters>();
    return blended_stats(fragments_, c.composited, 3,
                         {{"rank", uint64_t(rank_)}, {"wavelet_fragments", c.generated}});
  }

 private:
  int rank_ = 8;
  std::vector<Image> coefficients_;
  Image light_, bounds_;
  Counters counters_;
  vk::raii::Sampler sampler_{nullptr};
  std::unique_ptr<DescriptorSet> set_;
  Pipeline bounds_pass_, generate_, resolve_, composite_;
  uint64_t fragments_ = 0;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(
    Wavelet,
    {.name = "wavelet",
     .summary = "Haar wavelet coefficients of absorbance over each pixel's depth range: a bounds "
                "pass, two additive passes, a composite",
     .paper = "Aizenshtein, Smal and McGuire 2022, Wavelet Transparency",
     .kind = TechniqueKind::kApproximate,
     .tags = {"blended"},
     .knobs = {{"rank",
                8,
                1,
                0,
                "Haar coefficients a pixel, in 32-bit floats, and bins its depth range is split "
                "into: 4, 8 or 16 (32, 48 or 80 bytes a pixel with the bounds and the light)",
                {4, 8, 16},
                {{"4", 4}, {"8", 8}, {"16", 16}}},
               {"warp",
                0,
                1,
                0,
                "the scale on which the bins split each pixel's range of transparent depth "
                "evenly: the window depth, the view distance, or its logarithm",
                {0, 1, 2},
                {{"window", 0}, {"linear", 1}, {"log", 2}}}},
     .passes = {"bounds", "coefficients", "resolve", "composite"},
     .one_sample_why = "its coefficient targets are single-sampled",
     // Measured on lavapipe at 160x120 (docs/techniques.md), as moment-based's: 1.3x the RMSE and
     // the fraction seen plus 1%; one layer is exact (its own step is taken out of what is in
     // front of it, and the composite divides its alpha out).
     .error_bounds = {{"layers:n=1", 1e-3, 0.0},
                      {"quads", 0.0033, 0.029},
                      {"teapot:tess=4", 0.0013, 0.013},
                      {"dragon:res=4", 0.0018, 0.014},
                      {"layers:n=64", 0.0026, 0.01},
                      {"intersecting", 0.0037, 0.053},
                      {"many-draws", 0.0089, 0.16},
                      {"coplanar", 0.014, 0.16},
                      {"faint", 0.0016, 0.016},
                      {"dense", 0.0096, 0.036},
                      {"mecha", 0.001, 0.011},
                      {"clustered", 0.011, 1.0},
                      {"particles", 0.0026, 0.028},
                      {"foliage", 0.0047, 0.049},
                      {"glass", 0.006, 0.03},
                      // The other ranks and warps, measured the same way on a few scenes each.
                      {"layers:n=1", 1e-3, 0.0, {{"rank", 4}}},
                      {"layers:n=1", 1e-3, 0.0, {{"rank", 16}}},
                      {"layers:n=1", 1e-3, 0.0, {{"warp", 1}}},
                      {"layers:n=1", 1e-3, 0.0, {{"warp", 2}}},
                      {"teapot:tess=4", 0.0015, 0.015, {{"rank", 4}}},
                      {"teapot:tess=4", 0.0011, 0.012, {{"rank", 16}}},
                      {"teapot:tess=4", 0.0013, 0.014, {{"warp", 1}}},
                      {"teapot:tess=4", 0.0013, 0.014, {{"warp", 2}}},
                      {"dragon:res=4", 0.0023, 0.018, {{"rank", 4}}},
                      {"dragon:res=4", 0.0017, 0.013, {{"rank", 16}}},
                      {"dragon:res=4", 0.0018, 0.014, {{"warp", 1}}},
                      {"dragon:res=4", 0.0018, 0.014, {{"warp", 2}}},
                      {"layers:n=64", 0.0045, 0.01, {{"rank", 4}}},
                      {"layers:n=64", 0.0026, 0.01, {{"rank", 16}}},
                      {"layers:n=64", 0.013, 1.0, {{"warp", 1}}},
                      {"layers:n=64", 0.0037, 0.01, {{"warp", 2}}},
                      {"dense", 0.014, 0.052, {{"rank", 4}}},
                      {"dense", 0.0068, 0.023, {{"rank", 16}}},
                      {"dense", 0.011, 0.038, {{"warp", 1}}},
                      {"dense", 0.011, 0.037, {{"warp", 2}}},
                      {"glass", 0.0077, 0.046, {{"rank", 4}}},
                      {"glass", 0.0049, 0.021, {{"rank", 16}}},
                      {"glass", 0.0066, 0.032, {{"warp", 1}}},
                      {"glass", 0.0063, 0.03, {{"warp", 2}}}}});

}  // namespace oit::wavelet
