// k-buffer: each pixel keeps its k nearest fragments in k slots filled by a chain of 64-bit
// atomic min on (depth << 32) | color (the nvpro sample's loop64 idea; the k-buffer is Bavoil
// et al. 2007's), so the slots are sorted when the geometry pass ends and the resolve only
// walks them. Exact where no pixel has more than k layers; past k the farthest are displaced,
// lost and counted. Needs shaderBufferInt64Atomics.
//
// hybrid: hybrid transparency (Maule et al., I3D 2013), the same class with a tail: what the
// k-buffer displaces is accumulated unsorted (a weight-1 weighted blend into RGBA16F and an R16
// revealage: techniques/tail.hpp) and composited behind the k nearest, so nothing is lost but
// the tail's order.
#include <fmt/format.h>

#include <algorithm>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"
#include "techniques/tail.hpp"
#include "techniques/technique.hpp"

namespace oit::k_buffer {
namespace {

using Usage = vk::BufferUsageFlagBits;

class KBuffer : public Technique {
 public:
  explicit KBuffer(bool hybrid) : hybrid_(hybrid) {}

  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    k_ = uint32_t(s.knobs.at("k"));
    slots_ = s.memory.buffer(uint64_t(s.extent.pixels()) * k_ * sizeof(uint64_t),
                             Usage::eStorageBuffer | Usage::eTransferDst, "slots");
    counters_ = s.memory.counters(sizeof(shaderio::KBufferCounters));
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    std::vector descriptors{storage_buffer(OIT_BINDING_KBUFFER_SLOTS, slots_, frag),
                            storage_buffer(OIT_BINDING_KBUFFER_COUNTERS, counters_.device, frag)};
    if (hybrid_) {
      tail_.allocate(gpu, s);
      tail_.add_descriptors(descriptors);
    }
    set_ = std::make_unique<DescriptorSet>(gpu, descriptors);
    const std::vector layouts{s.scene.frame_layout(), set_->layout()};
    GraphicsPipelineDesc build{
        .fragment = hybrid_ ? "k_buffer/build_tail.frag" : "k_buffer/build.frag",
        .set_layouts = layouts,
        .depth_format = kDepthFormat,
        .depth_test = true,
        .fragment_constants = {{OIT_SPEC_KBUFFER_K, k_}}};
    if (hybrid_) tail_.add_attachments(build);
    build_ = make_graphics_pipeline(gpu, build);
    resolve_ = make_composite_pipeline(
        gpu, hybrid_ ? "k_buffer/resolve_tail.frag" : "k_buffer/resolve.frag", layouts,
        {{OIT_SPEC_KBUFFER_K, k_}});
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    frame.pass("clear", [&](vk::CommandBuffer cmd) {
      cmd.fillBuffer(*slots_, 0, VK_WHOLE_SIZE, 0xFFFFFFFFu);  // every slot empty
      clear_counters(cmd, counters_.device, vk::PipelineStageFlagBits2::eFragmentShader);
    });
    frame.geometry("build", {.pipeline = &build_,
                             .set = set_->set(),
                             .colors = hybrid_ ? tail_.targets() : std::vector<ColorTarget>{}});
    frame.composite("resolve", resolve_, set_->set());
  }

  TechniqueStats collect(const Gpu&) override {
    const auto c = counters_.read<shaderio::KBufferCounters>();
    TechniqueStats s;
    s.fragments = c.arrived;
    // Hybrid composites the displaced too, behind the rest and unsorted among themselves.
    s.stored = std::min<uint64_t>(c.arrived, c.composited + (hybrid_ ? c.displaced : 0));
    s.dropped = c.arrived - s.stored;
    s.passes = 1;
    s.unneeded_bytes = slots_.bytes - std::min<uint64_t>(slots_.bytes, c.composited * 8ull);
    s.counters = {{"k", k_}, {hybrid_ ? "tail_blended" : "dropped_slots_full", c.displaced}};
    return s;
  }

 private:
  const bool hybrid_;
  uint32_t k_ = 8;
  Buffer slots_;
  Counters counters_;
  TailTargets tail_;
  std::unique_ptr<DescriptorSet> set_;
  Pipeline build_, resolve_;
};

Knob k_knob() {
  return {"k",
          8,
          1,
          32,
          "slots per pixel: the k nearest fragments are kept in order",
          {1, 2, 4, 8, 16, 32}};
}

Requirement k_buffer_needs() {
  return {buffer_int64_atomics(), "its slots' atomic min on packed depth and color"};
}

}  // namespace

OIT_REGISTER_TECHNIQUE(
    KBuffer, {.name = "k-buffer",
              .summary = "the k nearest fragments per pixel by 64-bit atomic min, sorted as built",
              .paper = "Bavoil et al. 2007, Multi-Fragment Effects on the GPU using the k-Buffer; "
                       "nvpro-samples loop64",
              .tags = {"arrays"},
              .knobs = {k_knob()},
              .passes = {"clear", "build", "resolve"},
              .one_sample_why = "its slots hold one depth per pixel",
              .needs = {k_buffer_needs()},
              .create = [] { return std::make_unique<KBuffer>(false); }});
OIT_REGISTER_TECHNIQUE(
    KBuffer,
    {.name = "hybrid",
     .summary = "the k nearest sorted (a k-buffer), the rest accumulated unsorted behind them",
     .paper = "Maule et al. 2013, Hybrid Transparency",
     .kind = TechniqueKind::kApproximate,
     .tags = {"arrays", "blended"},
     .knobs = {k_knob()},
     .passes = {"clear", "build", "resolve"},
     .one_sample_why = "its slots hold one depth per pixel",
     .needs = {k_buffer_needs()},
     // Measured on lavapipe at 160x120 (docs/techniques.md), as weighted-blended's: 1.3x the RMSE
     // (0.001 at least) and the fraction seen plus 1%; where k = 8 covers every pixel nothing
     // reaches the tail and it is exact (0.2% of pixels allowed for other rasterizers' edges).
     .error_bounds = {{"layers:n=1", 1e-3, 0.0},
                      {"quads", 1e-3, 0.002},
                      {"teapot:tess=4", 1e-3, 0.002},
                      {"dragon:res=4", 1e-3, 0.002},
                      {"layers:n=64", 0.0063, 1.0},
                      {"intersecting", 1e-3, 0.011},
                      {"many-draws", 0.0018, 0.015},
                      {"coplanar", 1e-3, 0.002},
                      {"faint", 1e-3, 0.002},
                      {"dense", 1e-3, 0.002},
                      {"mecha", 1e-3, 0.002},
                      {"clustered", 1e-3, 0.002},
                      {"particles", 0.0035, 0.084},
                      {"foliage", 1e-3, 0.002},
                      {"glass", 1e-3, 0.002}},
     .create = [] { return std::make_unique<KBuffer>(true); }});

}  // namespace oit::k_buffer
