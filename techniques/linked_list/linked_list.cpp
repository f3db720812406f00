#include "techniques/linked_list/linked_list.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/linked_list/paged_list.hpp"
#include "techniques/multisample.hpp"

namespace oit {

namespace {
using Usage = vk::BufferUsageFlagBits;
}  // namespace

void LinkedList::make_nodes() {
  // Reached by device address: a node buffer may be larger than maxStorageBufferRange.
  nodes_ = memory_->buffer(pool_.capacity * sizeof(shaderio::ListNode), Usage::eShaderDeviceAddress,
                           "nodes");
  const shaderio::ListParams params{
      .node_address = {uint32_t(nodes_.address), uint32_t(nodes_.address >> 32)},
      .capacity = uint32_t(pool_.capacity)};
  std::memcpy(params_.mapped, &params, sizeof(params));
}

std::string LinkedList::build_shader(bool multisampled) const {
  if (aggregated_)
    return multisampled ? "linked_list/build_aggregated_ms.frag"
           : tail_      ? "linked_list/build_aggregated_tail.frag"
                        : "linked_list/build_aggregated.frag";
  return multisampled ? "linked_list/build_ms.frag"
         : tail_      ? "linked_list/build_tail.frag"
                      : "linked_list/build.frag";
}

void LinkedList::allocate(const Gpu& gpu, const TechniqueSetup& s) {
  paged_.reset();
  if (const auto page = s.knobs.find("page"); page != s.knobs.end() && page->second > 1) {
    paged_ = std::make_unique<PagedList>();
    paged_->allocate(gpu, s, uint32_t(page->second));
    return;
  }
  memory_ = &s.memory;
  const int per_pixel = s.knobs.at("nodes_per_pixel");
  const int absolute = s.knobs.at("node_capacity");
  // The capacity: an absolute count wins, else per pixel, else (0) exactly what the frame needs
  // (the reference mode, the only one that may read the harness's count); auto starts at one
  // node a pixel and follows what the GPU counts (collect). Node indices are 32-bit with
  // 0xFFFFFFFF as end-of-list.
  pool_.follows = absolute == 0 && per_pixel == kAutoNodes;
  pool_.capacity = absolute > 0    ? uint64_t(absolute)
                   : per_pixel > 0 ? uint64_t(per_pixel) * s.extent.pixels()
                   : pool_.follows ? s.extent.pixels()
                                   : std::max<uint64_t>(s.complexity.total, 1);
  const uint32_t samples = s.extent.samples;
  pool_.max = (samples > 1 ? shaderio::kNodeIndexEnd : shaderio::kListEnd) - 1;
  pool_.floor = 1024;
  if (pool_.capacity >= shaderio::kListEnd)
    throw DeviceError(fmt::format("{} nodes do not fit 32-bit node indices", pool_.capacity));
  // The cost of coverage in a 12-byte node: at samples > 1, 24-bit node indices.
  if (samples > 1 && pool_.capacity >= shaderio::kNodeIndexEnd)
    throw DeviceError(
        fmt::format("{} nodes: at {} samples a list holds at most {} (coverage takes "
                    "the top 8 bits of each node's next)",
                    pool_.capacity, samples, shaderio::kNodeIndexEnd - 1));
  const uint32_t array_size = uint32_t(s.knobs.at("array_size"));  // 0: composite all
  tail_ = s.knobs.at("tail") == 1;

  heads_ = s.memory.image(vk::Format::eR32Uint, s.extent.size(),
                          vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst,
                          "head pointers");
  params_ = s.memory.buffer(sizeof(shaderio::ListParams), Usage::eUniformBuffer, "list params",
                            MemoryUse::kUpload);
  make_nodes();
  counters_ = s.memory.counters(sizeof(shaderio::ListCounters));

  const auto frag = vk::ShaderStageFlagBits::eFragment;
  std::vector descriptors{storage_image(OIT_BINDING_LIST_HEADS, heads_, frag),
                          uniform_buffer(OIT_BINDING_LIST_PARAMS, params_, frag),
                          storage_buffer(OIT_BINDING_LIST_COUNTERS, counters_.device, frag)};
  // Only the multisampled build reads the depth, for its per-sample depth test (an unwritten
  // binding crashes llvmpipe).
  if (samples > 1)
    descriptors.push_back(opaque_depth(OIT_BINDING_LIST_OPAQUE_DEPTH, s.targets, frag));
  if (tail_) {
    tail_targets_.allocate(gpu, s);
    tail_targets_.add_descriptors(descriptors);
  }
  set_ = std::make_unique<DescriptorSet>(gpu, descriptors);

  const std::vector layouts{s.scene.frame_layout(), set_->layout()};
  // Build: tested against the opaque depth, no depth writes, no color attachments but the
  // tail's (multisampled: no depth attachment either; the shader tests each sample).
  GraphicsPipelineDesc build{.fragment = build_shader(samples > 1),
                             .set_layouts = layouts,
                             .depth_format = samples > 1 ? vk::Format::eUndefined : kDepthFormat,
                             .depth_test = samples == 1,
                             .fragment_constants = {{OIT_SPEC_SAMPLES, samples}},
                             .samples = samples};
  if (tail_) tail_targets_.add_attachments(build);
  build_ = make_graphics_pipeline(gpu, build);
  const std::string resolve =
      tail_ ? "linked_list/resolve_tail.frag"
            : resolve_shader(s, {"linked_list/resolve.frag", "linked_list/resolve_sample.frag",
                                 "linked_list/resolve_pixel.frag"});
  resolve_.allocate(gpu, s,
                    {.resolve = resolve, .classify = "linked_list/classify.frag", .tail = tail_},
                    layouts, {{OIT_SPEC_RESOLVE_ARRAY, array_size}, {OIT_SPEC_SAMPLES, samples}});
}

void LinkedList::record(FrameRecorder& frame) {
  if (paged_) return paged_->record(frame);
  const auto frag = vk::PipelineStageFlagBits2::eFragmentShader;
  frame.read_back(counters_);
  frame.pass("clear", [&](vk::CommandBuffer cmd) {
    clear_storage_image(cmd, heads_, shaderio::kListEnd, frag);  // every list empty
    clear_counters(cmd, counters_.device, frag);
  });
  frame.geometry("build", {.pipeline = &build_,
                           .set = set_->set(),
                           .colors = tail_ ? tail_targets_.targets() : std::vector<ColorTarget>{}});
  resolve_.record(frame, set_->set());
}

TechniqueStats LinkedList::collect(const Gpu& gpu) {
  if (paged_) return paged_->collect(gpu);
  const auto c = counters_.read<shaderio::ListCounters>();
  const uint64_t in_nodes = std::min<uint64_t>(c.allocated, pool_.capacity);
  TechniqueStats s;
  s.fragments = c.allocated;
  // What the resolve composited and (tail=1) what the build blended into the tail, observed.
  s.stored = uint64_t(c.composited) + c.tail_blended;
  s.dropped = c.allocated - std::min<uint64_t>(c.allocated, s.stored);
  // The tail is composited unsorted, behind the rest: not in depth order.
  s.unordered = c.tail_blended;
  s.passes = 1;
  // Sized to what the GPU counted (auto).
  s.redo = pool_.follow(gpu, c.allocated, [&] { make_nodes(); });
  s.unneeded_bytes =
      nodes_.bytes - std::min<uint64_t>(nodes_.bytes, in_nodes * sizeof(shaderio::ListNode));
  // Lost in the resolve: past array_size (counted as the walk left them) or past the walk's
  // bound of kMaxResolveWalk nodes (never seen: the rest of in_nodes - composited).
  s.counters = {
      {"node_capacity", pool_.capacity},
      {"pool_regrowths", pool_.regrowths},
      {"dropped_node_capacity",
       c.allocated - in_nodes - std::min<uint64_t>(c.allocated - in_nodes, c.tail_blended)},
      {"tail_blended", c.tail_blended},
      {"dropped_resolve_array", c.resolve_overflow},
      {"dropped_resolve", in_nodes - std::min<uint64_t>(in_nodes, c.composited)}};
  return s;
}

bool FollowedPool::follow(const Gpu& gpu, uint64_t asked, const std::function<void()>& remake) {
  if (!follows) return false;
  const bool overflowed = asked > capacity && capacity < max;
  if (!overflowed && capacity <= asked + asked / 2 + floor) return false;
  gpu.device().waitIdle();  // the old pool may still be bound by a finished frame
  capacity = std::min(std::max(asked + asked / 4, floor), max);
  remake();
  regrowths += overflowed;
  return overflowed;
}

std::vector<Knob> linked_list_knobs() {
  return {
      {"nodes_per_pixel",
       kAutoNodes,
       0,
       256,
       "node buffer size per pixel; auto: from the last frame's count with 25% headroom, grown "
       "(and the frame redone) on overflow; 0 = exact (reference mode)",
       {1, 2, 4, 8},
       {{"auto", kAutoNodes}}},
      {"node_capacity", 0, 0, 1 << 30, "absolute node count; overrides nodes_per_pixel when > 0"},
      {"array_size",
       64,
       0,
       int(shaderio::kMaxResolveArray),
       "most fragments the resolve composites per pixel; 0 = all (reference mode)",
       {1, 2, 4, 8, 16}},
      per_pixel_resolve_knob(),
      sort_knob(),
      tail_knob()};
}

Requirement linked_list_address_need() {
  return {buffer_device_address(), "its node pool's address (a pool may exceed a binding's range)"};
}

Knobs linked_list_lossless() {
  return {{"nodes_per_pixel", 0}, {"node_capacity", 0}, {"array_size", 0}, {"tail", 0}};
}

std::vector<Knob> with_page(std::vector<Knob> knobs) {
  knobs.push_back(page_knob());
  return knobs;
}

OIT_REGISTER_TECHNIQUE(
    LinkedList,
    {.name = "linked-list",
     .summary = "per-pixel linked lists with a global atomic counter",
     .paper = "McKee 2011, Real-Time Concurrent Linked List Construction on the GPU",
     .tags = {"talk", "lists", "reference"},
     .knobs = with_page(linked_list_knobs()),
     .lossless = linked_list_lossless(),
     .passes = {"clear", "build", "resolve"},
     .samples = {1, 2, 4, 8},
     .one_sample_at = {tail_one_sample(),
                       binned_sort_one_sample(),
                       {"page", {2, 4, 8}, "page > 1: a slot has no room for coverage"}},
     .needs = joined({linked_list_address_need(),
                      {.feature = buffer_int64_atomics(),
                       .why = "a page's 64-bit head",
                       .knob = "page",
                       .values = {2, 4, 8}},
                      per_sample_resolve_need()},
                     tail_needs())});

}  // namespace oit
