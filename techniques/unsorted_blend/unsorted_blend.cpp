// unsorted-blend: transparent geometry blended with fixed-function "over" in draw order. It is
// not order-independent; it is the speed-of-light baseline every technique is compared with.
// Multisampled, it is plain MSAA: fixed-function coverage, depth test and blend per sample.
#include <algorithm>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/technique.hpp"

namespace oit::unsorted_blend {
namespace {

class UnsortedBlend : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    // Draws straight into the shared targets: its only memory is its counter.
    counters_ = s.memory.counters(sizeof(shaderio::BlendCounters));
    set_ = std::make_unique<DescriptorSet>(
        gpu, std::vector{storage_buffer(OIT_BINDING_BLEND_COUNTERS, counters_.device,
                                        vk::ShaderStageFlagBits::eFragment)});
    blend_ = make_graphics_pipeline(gpu, {.fragment = "unsorted_blend/blend.frag",
                                          .set_layouts = {s.scene.frame_layout(), set_->layout()},
                                          .color_formats = {kColorFormat},
                                          .blends = {blend_over()},
                                          .depth_format = kDepthFormat,
                                          .depth_test = true,
                                          .samples = s.extent.samples});
    fragments_ = s.complexity.total;  // the harness's count, to set what it composited beside
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    frame.geometry("blend", {.pipeline = &blend_,
                             .set = set_->set(),
                             .before =
                                 [&](vk::CommandBuffer cmd) {
                                   clear_counters(cmd, counters_.device,
                                                  vk::PipelineStageFlagBits2::eFragmentShader);
                                 },
                             .onto_frame_color = true});
  }

  TechniqueStats collect(const Gpu&) override {
    const auto c = counters_.read<shaderio::BlendCounters>();
    // Fixed-function blending composites whatever passes the depth test; the count says so.
    return blended_stats(fragments_, c.composited, 1);
  }

 private:
  Counters counters_;
  std::unique_ptr<DescriptorSet> set_;
  Pipeline blend_;
  uint64_t fragments_ = 0;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(
    UnsortedBlend, {.name = "unsorted-blend",
                    .summary = "fixed-function blending in draw order; not OIT, the speed baseline",
                    .kind = TechniqueKind::kBaseline,
                    .tags = {"extra"},
                    .passes = {"blend"},
                    .samples = {1, 2, 4, 8}});

}  // namespace oit::unsorted_blend
