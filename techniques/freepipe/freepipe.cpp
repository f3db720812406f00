// freepipe: FreePipe's fixed per-pixel arrays (Liu, Huang, Liu, Wu; I3D 2010). k slots per pixel
// and a per-pixel atomic counter; a fragment past k is dropped and counted. Memory is
// k x 8 bytes x pixels whatever the scene. The paper keeps fragments in arrival order and sorts
// at the end, as here; it stores (color, depth) per slot, as here, with no next pointer. With
// tail=1 what finds no slot is blended unsorted behind the sorted slots (techniques/tail.hpp).
// Multisampled, each slot's coverage goes in a parallel array (+4 bytes per slot).
#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"
#include "techniques/resolve_pass.hpp"
#include "techniques/tail.hpp"
#include "techniques/technique.hpp"

namespace oit::freepipe {
namespace {

class FreePipe : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    k_ = uint32_t(s.knobs.at("k"));
    tail_ = s.knobs.at("tail") == 1;
    const uint32_t samples = s.extent.samples;
    using Usage = vk::BufferUsageFlagBits;
    counts_ =
        s.memory.image(vk::Format::eR32Uint, s.extent.size(),
                       vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst,
                       "per-pixel counters");
    slots_ = s.memory.buffer(s.extent.pixels() * k_ * sizeof(shaderio::FragmentSlot),
                             Usage::eStorageBuffer, "fragment arrays");
    // The cost of coverage: 4 more bytes per slot, beside it.
    if (samples > 1)
      coverage_ = s.memory.buffer(s.extent.pixels() * k_ * sizeof(uint32_t), Usage::eStorageBuffer,
                                  "slot coverage");
    counters_ = s.memory.counters(sizeof(shaderio::ArrayCounters));
    const auto frag = vk::ShaderStageFlagBits::eFragment;
    std::vector descriptors{storage_image(OIT_BINDING_ARRAY_COUNTS, counts_, frag),
                            storage_buffer(OIT_BINDING_ARRAY_SLOTS, slots_, frag),
                            storage_buffer(OIT_BINDING_ARRAY_COUNTERS, counters_.device, frag)};
    if (samples > 1) {  // declared only where written: an unwritten sampler crashes llvmpipe
      descriptors.push_back(storage_buffer(OIT_BINDING_ARRAY_COVERAGE, coverage_, frag));
      descriptors.push_back(opaque_depth(OIT_BINDING_ARRAY_OPAQUE_DEPTH, s.targets, frag));
    }
    if (tail_) {
      tail_targets_.allocate(gpu, s);
      tail_targets_.add_descriptors(descriptors);
    }
    set_ = std::make_unique<DescriptorSet>(gpu, descriptors);
    const std::vector layouts{s.scene.frame_layout(), set_->layout()};
    const SpecConstants k{{OIT_SPEC_ARRAY_K, k_}, {OIT_SPEC_SAMPLES, samples}};
    // Multisampled: no depth attachment; the build tests each sample (common/msaa.glsl).
    GraphicsPipelineDesc build{.fragment = samples > 1 ? "freepipe/build_ms.frag"
                                           : tail_     ? "freepipe/build_tail.frag"
                                                       : "freepipe/build.frag",
                               .set_layouts = layouts,
                               .depth_format = samples > 1 ? vk::Format::eUndefined : kDepthFormat,
                               .depth_test = samples == 1,
                               .fragment_constants = k,
                               .samples = samples};
    if (tail_) tail_targets_.add_attachments(build);
    build_ = make_graphics_pipeline(gpu, build);
    const std::string resolve =
        tail_ ? "freepipe/resolve_tail.frag"
              : resolve_shader(s, {"freepipe/resolve.frag", "freepipe/resolve_sample.frag",
                                   "freepipe/resolve_pixel.frag"});
    resolve_.allocate(gpu, s,
                      {.resolve = resolve, .classify = "freepipe/classify.frag", .tail = tail_},
                      layouts, k);
  }

  void record(FrameRecorder& frame) override {
    const auto frag = vk::PipelineStageFlagBits2::eFragmentShader;
    frame.read_back(counters_);
    frame.pass("clear", [&](vk::CommandBuffer cmd) {
      clear_storage_image(cmd, counts_, 0, frag);
      clear_counters(cmd, counters_.device, frag);
    });
    frame.geometry("build",
                   {.pipeline = &build_,
                    .set = set_->set(),
                    .colors = tail_ ? tail_targets_.targets() : std::vector<ColorTarget>{}});
    resolve_.record(frame, set_->set());
  }

  TechniqueStats collect(const Gpu&) override {
    const auto c = counters_.read<shaderio::ArrayCounters>();
    // The resolve reads every pixel's counter, so it tallies arrivals and drops.
    TechniqueStats s;
    s.fragments = c.arrived;
    // What the resolve composited and (tail=1) what the build blended into the tail, observed.
    s.stored = uint64_t(c.composited) + c.tail_blended;
    s.dropped = c.arrived - std::min<uint64_t>(c.arrived, s.stored);
    // The tail is composited unsorted, behind the rest: not in depth order.
    s.unordered = c.tail_blended;
    s.passes = 1;
    const uint64_t in_slots = c.arrived - std::min(c.arrived, c.dropped);
    s.unneeded_bytes =
        slots_.bytes - std::min<uint64_t>(slots_.bytes, in_slots * sizeof(shaderio::FragmentSlot));
    if (coverage_.bytes > 0)
      s.unneeded_bytes +=
          coverage_.bytes - std::min<uint64_t>(coverage_.bytes, in_slots * sizeof(uint32_t));
    s.counters = {{"slots_per_pixel", k_},
                  {"dropped_past_k", c.dropped - std::min(c.dropped, c.tail_blended)},
                  {"tail_blended", c.tail_blended}};
    return s;
  }

 private:
  uint32_t k_ = 16;
  bool tail_ = false;
  TailTargets tail_targets_;
  Image counts_;
  Buffer slots_, coverage_;
  Counters counters_;
  std::unique_ptr<DescriptorSet> set_;
  Pipeline build_;
  ResolvePass resolve_;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(
    FreePipe, {.name = "freepipe",
               .summary = "fixed k-slot array per pixel with a per-pixel counter",
               .paper = "Liu et al. 2010, FreePipe: a Programmable Parallel Rendering Architecture",
               .tags = {"extra", "arrays"},
               .knobs = {{"k",
                          16,
                          1,
                          64,
                          "slots per pixel; fragments past k are dropped",
                          {1, 2, 4, 8, 16, 32, 64}},
                         per_pixel_resolve_knob(),
                         sort_knob(),
                         tail_knob()},
               .lossless = Knobs{{"k", 64}},  // for scenes at most 64 deep
               .passes = {"clear", "build", "resolve"},
               .samples = {1, 2, 4, 8},
               .one_sample_at = {tail_one_sample(), binned_sort_one_sample()},
               .needs = joined({per_sample_resolve_need()}, tail_needs())});

}  // namespace oit::freepipe
