// k-buffer: each pixel keeps its k nearest fragments in k slots filled by a chain of 64-bit
// atomic min on (depth << 32) | color (the nvpro sample's loop64 idea; the k-buffer is Bavoil
// et al. 2007's), so the slots are sorted when the geometry pass ends and the resolve only
// walks them. Exact where no pixel has more than k layers; past k the farthest are displaced,
// lost and counted. Needs shaderBufferInt64Atomics. With a tail it is hybrid transparency
// (techniques/hybrid/).
#include "techniques/k_buffer/k_buffer.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"

namespace oit {
namespace {
using Usage = vk::BufferUsageFlagBits;
}  // namespace

void KBuffer::allocate(const Gpu& gpu, const TechniqueSetup& s) {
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
  resolve_ =
      make_composite_pipeline(gpu, hybrid_ ? "k_buffer/resolve_tail.frag" : "k_buffer/resolve.frag",
                              layouts, {{OIT_SPEC_KBUFFER_K, k_}});
}

void KBuffer::record(FrameRecorder& frame) {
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

TechniqueStats KBuffer::collect(const Gpu&) {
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

namespace k_buffer {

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

}  // namespace k_buffer
}  // namespace oit
