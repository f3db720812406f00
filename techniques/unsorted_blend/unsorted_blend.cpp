// unsorted-blend: transparent geometry blended with fixed-function "over" in draw order. It is
// not order-independent; it is the speed-of-light baseline every technique is compared with.
// Multisampled, it is plain MSAA: fixed-function coverage, depth test and blend per sample.
#include "harness/sync.hpp"
#include "techniques/technique.hpp"

namespace oit {
namespace {

class UnsortedBlend : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    blend_ = make_graphics_pipeline(gpu, {.fragment = "unsorted_blend/blend.frag",
                                          .set_layouts = {s.scene.frame_layout()},
                                          .color_formats = {kColorFormat},
                                          .blends = {blend_over()},
                                          .depth_format = kDepthFormat,
                                          .depth_test = true,
                                          .samples = s.extent.samples});
    // Fixed-function blending composites every fragment that passes the opaque depth test.
    fragments_ = s.complexity.total;
    // Draws straight into the shared targets: no memory of its own.
  }

  void record(const FrameContext& ctx, PassTimer& timer) override {
    auto scope = timer.scope(ctx.cmd, "blend");
    const ColorTarget color{.image = &ctx.targets.color};
    begin_rendering(ctx.cmd, ctx.extent.size(), {&color, 1},
                    DepthTarget{.image = &ctx.targets.depth});
    ctx.cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *blend_);
    ctx.scene.draw(ctx.cmd, *blend_.layout, true);
    ctx.cmd.endRendering();
  }

  TechniqueStats collect(const Gpu&) override {
    return {.fragments = fragments_, .stored = fragments_, .passes = 1};
  }

 private:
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

}  // namespace oit
