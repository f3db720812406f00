#include "techniques/linked_list/paged_list.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/linked_list/linked_list.hpp"
#include "techniques/multisample.hpp"

namespace oit {

namespace {
using Usage = vk::BufferUsageFlagBits;
constexpr uint64_t kPageHeaderBytes = sizeof(shaderio::PageHeader);
constexpr uint64_t kSlotBytes = sizeof(shaderio::FragmentSlot);
}  // namespace

Knob page_knob() {
  return {"page",
          1,
          2,
          1,
          "fragments a node page: 1 is the talk's node per fragment; 2, 4 or 8 claim slots of "
          "the pixel's page with an atomic on its 64-bit head and take a page from the global "
          "counter once a page (one sample, no tail)",
          {1, 2, 4, 8},
          {{"1", 1}, {"2", 2}, {"4", 4}, {"8", 8}}};
}

void PagedList::make_pool() {
  slots_ = memory_->buffer(pool_.capacity * page_ * kSlotBytes, Usage::eShaderDeviceAddress,
                           "page slots");
  headers_ = memory_->buffer(pool_.capacity * kPageHeaderBytes, Usage::eShaderDeviceAddress,
                             "page headers");
  const shaderio::PagedParams params{
      .slot_address = {uint32_t(slots_.address), uint32_t(slots_.address >> 32)},
      .header_address = {uint32_t(headers_.address), uint32_t(headers_.address >> 32)},
      .capacity = uint32_t(pool_.capacity)};
  std::memcpy(params_.mapped, &params, sizeof(params));
}

void PagedList::allocate(const Gpu& gpu, const TechniqueSetup& s, uint32_t page) {
  if (s.knobs.at("tail") == 1)
    throw UnsupportedError("page > 1 with tail=1: the paged build has no tail");
  memory_ = &s.memory;
  page_ = page;
  const int per_pixel = s.knobs.at("nodes_per_pixel");
  const int absolute = s.knobs.at("node_capacity");
  // As the list sizes its nodes, in pages. The exact (reference) mode allows a page for every
  // fragment: concurrent takers may each start a page, so fewer cannot be promised.
  pool_.follows = absolute == 0 && per_pixel == kAutoNodes;
  const uint64_t pixels = s.extent.pixels();
  pool_.capacity = absolute > 0    ? (uint64_t(absolute) + page - 1) / page
                   : per_pixel > 0 ? (uint64_t(per_pixel) * pixels + page - 1) / page
                   : pool_.follows ? (pixels + page - 1) / page
                                   : std::max<uint64_t>(s.complexity.total, 1);
  pool_.max = shaderio::kListEnd / page - 1;
  pool_.floor = 256;
  if (pool_.capacity > pool_.max)
    throw DeviceError(
        fmt::format("{} pages of {} do not fit 32-bit slot indices", pool_.capacity, page));
  const uint32_t array_size = uint32_t(s.knobs.at("array_size"));

  heads_ = s.memory.buffer(pixels * sizeof(uint64_t), Usage::eStorageBuffer | Usage::eTransferDst,
                           "page heads");
  params_ = s.memory.buffer(sizeof(shaderio::PagedParams), Usage::eUniformBuffer, "list params",
                            MemoryUse::kUpload);
  make_pool();
  counters_ = s.memory.counters(sizeof(shaderio::PagedCounters));

  const auto frag = vk::ShaderStageFlagBits::eFragment;
  set_ = std::make_unique<DescriptorSet>(
      gpu, std::vector{storage_buffer(OIT_BINDING_PAGED_HEADS, heads_, frag),
                       uniform_buffer(OIT_BINDING_PAGED_PARAMS, params_, frag),
                       storage_buffer(OIT_BINDING_PAGED_COUNTERS, counters_.device, frag)});

  const std::vector layouts{s.scene.frame_layout(), set_->layout()};
  const SpecConstants page_k{{OIT_SPEC_PAGE_SIZE, page}};
  build_ = make_graphics_pipeline(gpu, {.fragment = "linked_list/build_paged.frag",
                                        .set_layouts = layouts,
                                        .depth_format = kDepthFormat,
                                        .depth_test = true,
                                        .fragment_constants = page_k});
  resolve_.allocate(
      gpu, s,
      {.resolve = "linked_list/resolve_paged.frag", .classify = "linked_list/classify_paged.frag"},
      layouts, {{OIT_SPEC_PAGE_SIZE, page}, {OIT_SPEC_RESOLVE_ARRAY, array_size}});
}

void PagedList::record(FrameRecorder& frame) {
  const auto frag = vk::PipelineStageFlagBits2::eFragmentShader;
  frame.read_back(counters_);
  frame.pass("clear", [&](vk::CommandBuffer cmd) {
    clear_counters(cmd, heads_, frag);  // every pixel without a page
    clear_counters(cmd, counters_.device, frag);
  });
  frame.geometry("build", {.pipeline = &build_, .set = set_->set()});
  resolve_.record(frame, set_->set());
}

TechniqueStats PagedList::collect(const Gpu& gpu) {
  const auto c = counters_.read<shaderio::PagedCounters>();
  const uint64_t used_pages = std::min<uint64_t>(c.pages, pool_.capacity);
  TechniqueStats s;
  s.fragments = c.fragments;
  s.stored = c.composited;
  s.dropped = c.fragments - std::min<uint64_t>(c.fragments, s.stored);
  s.passes = 1;
  // As the list's pool, in pages.
  s.redo = pool_.follow(gpu, c.pages, [&] { make_pool(); });
  // What the stored fragments need: their slots and a header for each page they sit in.
  const uint64_t pool = slots_.bytes + headers_.bytes;
  const uint64_t needed = uint64_t(s.stored) * kSlotBytes + used_pages * kPageHeaderBytes;
  s.unneeded_bytes = pool - std::min(pool, needed);
  const uint64_t stored_or_lost = uint64_t(c.pool_dropped) + c.composited + c.resolve_overflow;
  s.counters = {{"node_capacity", pool_.capacity * page_},
                {"pages", c.pages},
                {"pool_regrowths", pool_.regrowths},
                {"dropped_node_capacity", c.pool_dropped},
                {"dropped_resolve_array", c.resolve_overflow},
                {"dropped_resolve", c.fragments - std::min<uint64_t>(c.fragments, stored_or_lost)}};
  return s;
}

}  // namespace oit
