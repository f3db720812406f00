#include "techniques/depth_peeling/peel_loop.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "harness/sync.hpp"

namespace oit {

Knob reuse_passes_knob() {
  return {"reuse_passes", 0, 0, 1,
          "0: decide after every pass (a readback per pass, in the frame); 1: reuse the previous "
          "frame's pass count (no readback; a frame late when the scene changes)"};
}

uint32_t record_peel_loop(const FrameContext& ctx, PassTimer& timer, uint32_t max_passes,
                          uint32_t fixed, const Buffer& counters, const Buffer& readback,
                          const std::function<void(uint32_t)>& peel) {
  const uint32_t cap = std::min(max_passes, shaderio::kMaxPeelPasses);
  if (fixed == 0 && !ctx.wait_for_gpu)
    throw std::logic_error("a peel loop that decides per pass needs a frame that can wait");
  uint32_t passes = 0;
  for (uint32_t i = 0; i < (fixed ? std::min(fixed, cap) : cap); ++i) {
    // At the cap there is nothing left to decide: no readback, no wait.
    const bool decide = !fixed && i + 1 < cap;
    {
      auto scope = timer.scope(ctx.cmd, fmt::format("peel {}", i));
      peel(i);
      if (decide)
        copy_to_host(ctx.cmd, counters, readback, vk::PipelineStageFlagBits2::eFragmentShader,
                     vk::AccessFlagBits2::eShaderStorageWrite);
    }
    ++passes;
    if (!decide) continue;
    ctx.wait_for_gpu();
    if (read_mapped<shaderio::PeelCounters>(readback).peeled[i] == 0) break;  // nothing peeled
  }
  return passes;
}

TechniqueStats peel_stats(const shaderio::PeelCounters& c, uint64_t total, uint32_t peels,
                          uint32_t max_passes, uint32_t passes) {
  uint64_t stored = 0;
  for (uint32_t i = 0; i < peels; ++i) stored += c.peeled[i];
  TechniqueStats s;
  s.fragments = total;
  s.stored = stored;
  s.dropped = total - std::min(total, stored);
  s.passes = passes;
  s.counters = {{"peel_passes", peels},
                {"unpeeled", s.dropped},
                {"stopped_by_cap", peels == max_passes && c.peeled[peels - 1] > 0}};
  return s;
}

}  // namespace oit
