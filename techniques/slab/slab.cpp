// slab: stochastic layered alpha blending, after Wyman 2016 (SIGGRAPH talk; the continuum of OIT
// methods in his HPG 2016 paper): a k-buffer whose slots past the first `exact` carry stochastic
// coverage masks instead of order. One geometry pass sends each fragment down its pixel's
// `layers` slots by 64-bit atomic min (the k-buffer's chain), culls it where the masks of the
// nearer slots already cover every sample, and multiplies its 1 - alpha into an exact revealage;
// a resolve composites the `exact` nearest in order and weighs the rest as stochastic
// transparency does, by the share of samples no nearer mask covers, alpha-corrected
// (shaders/slab/). `exact` trades noise for bias: at `all` it is the k-buffer (deterministic,
// biased where a pixel is deeper than the slots: the farthest are lost); at 0 it is stochastic
// transparency over `samples` mask bits (noisy, unbiased while the slots hold every fragment
// some sample sees, which culling stretches past the k nearest).
//
// Where this may differ from the talk (its text was not at hand; the design follows its abstract:
// one parameter between stochastic transparency and a k-buffer, at a k-buffer's memory): the
// masks are a hash of each slot's value (no memory, no interlock: it runs wherever the k-buffer
// does), stratified as Laine and Karras stratify alpha; the parameter is the count of exact
// slots; a fragment hidden in every sample is culled as it is carried down, not when it lands.
#include <algorithm>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"
#include "techniques/technique.hpp"

namespace oit::slab {
namespace {

using Usage = vk::BufferUsageFlagBits;
constexpr auto kRevealFormat = vk::Format::eR16Unorm;
constexpr int kAllExact = 33;  // the `exact` knob's "all": every slot, whatever `layers` is

class Slab : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    layers_ = uint32_t(s.knobs.at("layers"));
    exact_ = std::min(uint32_t(s.knobs.at("exact")), layers_);
    samples_ = uint32_t(s.knobs.at("samples"));
    slots_ = s.memory.buffer(uint64_t(s.extent.pixels()) * layers_ * sizeof(uint64_t),
                             Usage::eStorageBuffer | Usage::eTransferDst, "slots");
    reveal_ = s.memory.image(
        kRevealFormat, s.extent.size(),
        vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled, "total alpha");
    counters_ = s.memory.counters(sizeof(shaderio::SlabCounters));
    sampler_ = make_nearest_sampler(gpu);
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    set_ = std::make_unique<DescriptorSet>(
        gpu, std::vector{storage_buffer(OIT_BINDING_SLAB_SLOTS, slots_, frag),
                         storage_buffer(OIT_BINDING_SLAB_COUNTERS, counters_.device, frag),
                         sampled_image(OIT_BINDING_SLAB_REVEAL, reveal_, kShaderReadLayout,
                                       *sampler_, frag)});
    const std::vector layouts{s.scene.frame_layout(), set_->layout()};
    const SpecConstants constants{{OIT_SPEC_SLAB_LAYERS, layers_},
                                  {OIT_SPEC_SLAB_EXACT, exact_},
                                  {OIT_SPEC_SLAB_SAMPLES, samples_},
                                  {OIT_SPEC_SLAB_SEED, uint32_t(s.knobs.at("seed"))}};
    build_ = make_graphics_pipeline(gpu, {.fragment = "slab/build.frag",
                                          .set_layouts = layouts,
                                          .color_formats = {kRevealFormat},
                                          .blends = {blend_revealage()},
                                          .depth_format = kDepthFormat,
                                          .depth_test = true,
                                          .fragment_constants = constants});
    resolve_ = make_composite_pipeline(gpu, "slab/resolve.frag", layouts, constants);
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    frame.pass("clear", [&](vk::CommandBuffer cmd) {
      cmd.fillBuffer(*slots_, 0, VK_WHOLE_SIZE, 0xFFFFFFFFu);  // every slot empty
      clear_counters(cmd, counters_.device, vk::PipelineStageFlagBits2::eFragmentShader);
    });
    frame.geometry("build",
                   {.pipeline = &build_, .set = set_->set(), .colors = {cleared(reveal_, 1.0f)}});
    frame.composite("resolve", resolve_, set_->set());
  }

  TechniqueStats collect(const Gpu&) override {
    const auto c = counters_.read<shaderio::SlabCounters>();
    TechniqueStats s;
    s.fragments = c.arrived;
    // Every fragment ends in a slot (composited), culled (seen by no sample: its weight was 0)
    // or dropped (seen, and lost past the last slot).
    s.stored = c.composited;
    s.dropped = c.dropped;
    s.passes = 1;
    s.unneeded_bytes = slots_.bytes - std::min<uint64_t>(slots_.bytes, c.composited * 8ull);
    s.counters = {{"layers", layers_},
                  {"exact", exact_},
                  {"samples", samples_},
                  {"culled", c.culled},
                  {"dropped_visible", c.dropped}};
    return s;
  }

 private:
  uint32_t layers_ = 8, exact_ = 2, samples_ = 32;
  Buffer slots_;
  Image reveal_;
  Counters counters_;
  vk::raii::Sampler sampler_{nullptr};
  std::unique_ptr<DescriptorSet> set_;
  Pipeline build_, resolve_;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(
    Slab,
    {.name = "slab",
     .summary = "k slots by 64-bit atomic min, the nearest composited in order and the rest by "
                "stochastic coverage masks: between a k-buffer and stochastic transparency",
     .paper = "Wyman 2016, Stochastic Layered Alpha Blending (SIGGRAPH talk); Exploring and "
              "Expanding the Continuum of OIT Algorithms (HPG)",
     .kind = TechniqueKind::kApproximate,
     .tags = {"arrays", "stochastic"},
     .knobs = {{"layers",
                8,
                1,
                32,
                "slots per pixel (8 bytes each): the k-buffer's k",
                {1, 2, 4, 8, 16, 32}},
               {"exact",
                2,
                0,
                32,
                "the nearest slots composited with their alpha, in order; the rest by coverage "
                "masks. all: every slot (the k-buffer); 0: stochastic transparency",
                {0, 1, 2, 4, kAllExact},
                {{"all", kAllExact}}},
               {"samples",
                32,
                1,
                0,
                "bits of a slot's coverage mask: its alpha is quantized to 1/samples",
                {4, 8, 16, 32},
                {{"4", 4}, {"8", 8}, {"16", 16}, {"32", 32}}},
               {"seed",
                0,
                0,
                65535,
                "another noise, for the spread over seeds (tests): mixed into every mask's seed",
                {}}},
     .passes = {"clear", "build", "resolve"},
     .one_sample_why = "its slots hold one depth per pixel",
     .needs = {{buffer_int64_atomics(), "its slots' atomic min on packed depth and color"}},
     // Measured on lavapipe at 160x120 (docs/techniques.md), as stochastic's: 1.3x the RMSE (0.001
     // at least) and the fraction seen plus 1%; one layer is exact (alpha correction).
     .error_bounds = {{"layers:n=1", 1e-3, 0.0},
                      {"quads", 0.0015, 0.019},
                      {"teapot:tess=4", 0.001, 0.01},
                      {"dragon:res=4", 0.001, 0.011},
                      {"layers:n=64", 0.013, 0.96},
                      {"intersecting", 0.003, 0.046},
                      {"many-draws", 0.0064, 0.15},
                      {"coplanar", 0.0049, 0.076},
                      {"faint", 0.0021, 0.022},
                      {"dense", 0.001, 0.01},
                      {"mecha", 0.001, 0.011},
                      {"clustered", 0.0045, 0.052},
                      {"particles", 0.0096, 0.095},
                      {"foliage", 0.001, 0.012},
                      {"glass", 0.001, 0.013},
                      // The stochastic end, with 4 mask bits and with 4 slots, on a few scenes.
                      {"layers:n=1", 1e-3, 0.0, {{"exact", 0}}},
                      {"teapot:tess=4", 0.0026, 0.018, {{"exact", 0}}},
                      {"dragon:res=4", 0.0038, 0.024, {{"exact", 0}}},
                      {"layers:n=64", 0.012, 0.82, {{"exact", 0}}},
                      {"particles", 0.013, 0.096, {{"exact", 0}}},
                      {"glass", 0.0064, 0.071, {{"exact", 0}}},
                      {"layers:n=1", 1e-3, 0.0, {{"exact", 0}, {"samples", 4}}},
                      {"teapot:tess=4", 0.0064, 0.058, {{"exact", 0}, {"samples", 4}}},
                      {"dragon:res=4", 0.0058, 0.067, {{"exact", 0}, {"samples", 4}}},
                      {"layers:n=64", 0.021, 0.96, {{"exact", 0}, {"samples", 4}}},
                      {"particles", 0.015, 0.11, {{"exact", 0}, {"samples", 4}}},
                      {"glass", 0.0094, 0.13, {{"exact", 0}, {"samples", 4}}},
                      {"layers:n=1", 1e-3, 0.0, {{"exact", 0}, {"layers", 4}}},
                      {"teapot:tess=4", 0.0026, 0.018, {{"exact", 0}, {"layers", 4}}},
                      {"dragon:res=4", 0.0037, 0.024, {{"exact", 0}, {"layers", 4}}},
                      {"layers:n=64", 0.048, 1.0, {{"exact", 0}, {"layers", 4}}},
                      {"particles", 0.027, 0.13, {{"exact", 0}, {"layers", 4}}},
                      {"glass", 0.0061, 0.072, {{"exact", 0}, {"layers", 4}}}}});

}  // namespace oit::slab
