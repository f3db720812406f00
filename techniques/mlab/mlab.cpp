// mlab: multi-layer alpha blending (Salvi and Vaidyanathan, I3D 2014). Each pixel keeps k
// layers (premultiplied color and transmittance in RGBA8, a depth), updated by every fragment
// inside a per-pixel critical section (VK_EXT_fragment_shader_interlock, ordered): the fragment
// is inserted by depth, and past k the two farthest merge. Bounded memory (8k bytes a pixel), one
// geometry pass, stable from frame to frame; approximate only where pixels are deeper than k.
// Its registration needs interlock: without it (lavapipe) the harness says "not supported"; a
// spinlock instead could hang a lane group whose lanes wait on one another.
#include <algorithm>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"
#include "techniques/technique.hpp"

namespace oit::mlab {
namespace {

using Usage = vk::BufferUsageFlagBits;

class Mlab : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    k_ = uint32_t(s.knobs.at("layers"));
    layers_ = s.memory.buffer(uint64_t(s.extent.pixels()) * k_ * 8,
                              Usage::eStorageBuffer | Usage::eTransferDst, "layers");
    counters_ = s.memory.counters(sizeof(shaderio::MlabCounters));
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    set_ = std::make_unique<DescriptorSet>(
        gpu, std::vector{storage_buffer(OIT_BINDING_MLAB_LAYERS, layers_, frag),
                         storage_buffer(OIT_BINDING_MLAB_COUNTERS, counters_.device, frag)});
    const std::vector layouts{s.scene.frame_layout(), set_->layout()};
    blend_ = make_graphics_pipeline(gpu, {.fragment = "mlab/blend.frag",
                                          .set_layouts = layouts,
                                          .depth_format = kDepthFormat,
                                          .depth_test = true,
                                          .fragment_constants = {{OIT_SPEC_MLAB_LAYERS, k_}}});
    resolve_ =
        make_composite_pipeline(gpu, "mlab/resolve.frag", layouts, {{OIT_SPEC_MLAB_LAYERS, k_}});
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    frame.pass("clear", [&](vk::CommandBuffer cmd) {
      cmd.fillBuffer(*layers_, 0, VK_WHOLE_SIZE, 0xFFFFFFFFu);  // every layer empty
      clear_counters(cmd, counters_.device, vk::PipelineStageFlagBits2::eFragmentShader);
    });
    frame.geometry("blend", {.pipeline = &blend_, .set = set_->set()});
    frame.composite("resolve", resolve_, set_->set());
  }

  TechniqueStats collect(const Gpu&) override {
    const auto c = counters_.read<shaderio::MlabCounters>();
    // Every fragment is blended into a layer: merged ones lose their order, not their color.
    TechniqueStats s{.fragments = c.arrived, .stored = c.arrived, .passes = 1};
    s.unneeded_bytes = layers_.bytes - std::min<uint64_t>(layers_.bytes, c.composited * 8ull);
    s.counters = {{"layers", k_}, {"merged", c.merged}};
    return s;
  }

 private:
  uint32_t k_ = 4;
  Buffer layers_;
  Counters counters_;
  std::unique_ptr<DescriptorSet> set_;
  Pipeline blend_, resolve_;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(
    Mlab,
    {.name = "mlab",
     .summary = "k blended layers per pixel in a critical section; the farthest two merge",
     .paper = "Salvi and Vaidyanathan 2014, Multi-Layer Alpha Blending",
     .kind = TechniqueKind::kApproximate,
     .tags = {"interlock"},
     .knobs = {{"layers", 4, 1, 16, "layers per pixel (8 bytes each)", {1, 2, 4, 8, 16}}},
     .passes = {"clear", "blend", "resolve"},
     .one_sample_why = "its layers hold one depth per pixel",
     .needs = {{fragment_shader_interlock(), "its layers' critical section"}},
     // Measured on the H100 at 160x120 (docs/techniques.md), as weighted-blended's on lavapipe:
     // 1.3x the RMSE (0.001 at least) and the fraction seen plus 1% (0.2% where none).
     .error_bounds = {{"layers:n=1", 1e-3, 0.0},
                      {"quads", 0.001, 0.002},
                      {"teapot:tess=4", 0.001, 0.002},
                      {"dragon:res=4", 0.001, 0.011},
                      {"layers:n=64", 0.025, 1.0},
                      {"intersecting", 0.0026, 0.039},
                      {"many-draws", 0.0084, 0.16},
                      {"coplanar", 0.0043, 0.036},
                      {"faint", 0.001, 0.011},
                      {"dense", 0.001, 0.002},
                      {"mecha", 0.001, 0.011},
                      {"clustered", 0.0092, 1.0},
                      {"particles", 0.0089, 0.11},
                      {"foliage", 0.001, 0.011},
                      {"glass", 0.0011, 0.011}}});

}  // namespace oit::mlab
