// adaptive: adaptive transparency (Salvi, Montgomery and Lefohn, HPG 2011). A first geometry
// pass builds each pixel's visibility function, a step function of `nodes` nodes (depth,
// transmittance behind it), inserting every fragment inside a per-pixel critical section
// (VK_EXT_fragment_shader_interlock, ordered) and, past the node count, removing the node whose
// removal changes the area under the function least. A second pass weights each fragment's
// color by the visibility in front of it; a composite shows the opaque color through the final
// transmittance. Approximate where a pixel has more fragments than nodes. Its registration
// needs interlock: without it (lavapipe) the harness says "not supported".
#include <algorithm>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"
#include "techniques/technique.hpp"

namespace oit::adaptive {
namespace {

using Usage = vk::BufferUsageFlagBits;
constexpr auto kLightFormat = vk::Format::eR16G16B16A16Sfloat;

class Adaptive : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    nodes_count_ = uint32_t(s.knobs.at("nodes"));
    nodes_ = s.memory.buffer(uint64_t(s.extent.pixels()) * nodes_count_ * 8,
                             Usage::eStorageBuffer | Usage::eTransferDst, "visibility nodes");
    light_ = s.memory.image(
        kLightFormat, s.extent.size(),
        vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled, "light");
    counters_ = s.memory.counters(sizeof(shaderio::AdaptiveCounters));
    sampler_ = make_nearest_sampler(gpu);
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    set_ = std::make_unique<DescriptorSet>(
        gpu, std::vector{storage_buffer(OIT_BINDING_ADAPTIVE_NODES, nodes_, frag),
                         storage_buffer(OIT_BINDING_ADAPTIVE_COUNTERS, counters_.device, frag),
                         sampled_image(OIT_BINDING_ADAPTIVE_LIGHT, light_,
                                       vk::ImageLayout::eShaderReadOnlyOptimal, *sampler_, frag)});
    const std::vector layouts{s.scene.frame_layout(), set_->layout()};
    const SpecConstants constants{{OIT_SPEC_ADAPTIVE_NODES, nodes_count_}};
    build_ = make_graphics_pipeline(gpu, {.fragment = "adaptive/build.frag",
                                          .set_layouts = layouts,
                                          .depth_format = kDepthFormat,
                                          .depth_test = true,
                                          .fragment_constants = constants});
    resolve_ = make_graphics_pipeline(gpu, {.fragment = "adaptive/resolve.frag",
                                            .set_layouts = layouts,
                                            .color_formats = {kLightFormat},
                                            .blends = {blend_sum()},
                                            .depth_format = kDepthFormat,
                                            .depth_test = true,
                                            .fragment_constants = constants});
    composite_ = make_composite_pipeline(gpu, "adaptive/composite.frag", layouts, constants);
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    frame.pass("clear", [&](vk::CommandBuffer cmd) {
      cmd.fillBuffer(*nodes_, 0, VK_WHOLE_SIZE, 0xFFFFFFFFu);  // every function empty
      clear_counters(cmd, counters_.device, vk::PipelineStageFlagBits2::eFragmentShader);
    });
    frame.geometry("visibility", {.pipeline = &build_, .set = set_->set()});
    frame.geometry("resolve",
                   {.pipeline = &resolve_, .set = set_->set(), .colors = {cleared(light_)}});
    frame.composite("composite", composite_, set_->set());
  }

  TechniqueStats collect(const Gpu&) override {
    const auto c = counters_.read<shaderio::AdaptiveCounters>();
    TechniqueStats s{
        .fragments = c.arrived, .stored = std::min(c.arrived, c.composited), .passes = 2};
    s.dropped = c.arrived - s.stored;
    s.counters = {{"nodes", nodes_count_}, {"nodes_removed", c.removed}};
    return s;
  }

 private:
  uint32_t nodes_count_ = 8;
  Buffer nodes_;
  Counters counters_;
  Image light_;
  vk::raii::Sampler sampler_{nullptr};
  std::unique_ptr<DescriptorSet> set_;
  Pipeline build_, resolve_, composite_;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(
    Adaptive,
    {.name = "adaptive",
     .summary = "per-pixel visibility functions of k nodes, compressed in a critical section",
     .paper = "Salvi, Montgomery and Lefohn 2011, Adaptive Transparency",
     .kind = TechniqueKind::kApproximate,
     .tags = {"interlock"},
     .knobs = {{"nodes",
                8,
                2,
                int(OIT_MAX_ADAPTIVE_NODES),
                "nodes per pixel's visibility function (8 bytes each)",
                {2, 4, 8, 16}}},
     .passes = {"clear", "visibility", "resolve", "composite"},
     .one_sample_why = "its visibility functions are per pixel",
     .needs = {{fragment_shader_interlock(), "its visibility functions' critical section"}},
     // Measured on the H100 at 160x120 (lavapipe has no interlock; docs/techniques.md), as
     // weighted-blended's on lavapipe: 1.3x the RMSE (0.001 at least) and the fraction seen plus 1%
     // (0.2% where none).
     .error_bounds = {{"layers:n=1", 1e-3, 0.0},
                      {"quads", 0.001, 0.002},
                      {"teapot:tess=4", 0.001, 0.011},
                      {"dragon:res=4", 0.011, 0.02},
                      {"layers:n=64", 0.086, 1.0},
                      {"intersecting", 0.0041, 0.046},
                      {"many-draws", 0.017, 0.23},
                      {"coplanar", 0.0078, 0.046},
                      {"faint", 0.0017, 0.019},
                      {"dense", 0.001, 0.002},
                      {"mecha", 0.001, 0.011},
                      {"clustered", 0.001, 0.002},
                      {"particles", 0.031, 0.15},
                      {"foliage", 0.0017, 0.016},
                      {"glass", 0.0014, 0.002}}});

}  // namespace oit::adaptive
