#include "techniques/depth_peeling/peel_loop.hpp"

#include <algorithm>

namespace oit {

uint32_t discover_peel_passes(const Gpu& gpu, const TechniqueSetup& s, uint32_t max_passes,
                              const std::function<void(const FrameContext&)>& begin,
                              const std::function<void(const FrameContext&, uint32_t)>& peel,
                              const std::function<uint32_t(uint32_t)>& peeled) {
  PassTimer unused(gpu, 4);  // outlives the submission that writes it
  vk::raii::CommandBuffer cmd = gpu.allocate_command_buffer();
  uint32_t passes = 0;
  for (uint32_t i = 0; i < std::min(max_passes, shaderio::kMaxPeelPasses); ++i) {
    cmd.reset();
    cmd.begin({.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
    const FrameContext ctx{*cmd, gpu, s.scene, s.targets, s.extent};
    if (i == 0) {
      unused.reset(*cmd);
      s.opaque.record(ctx, unused);
      begin(ctx);
    }
    peel(ctx, i);
    cmd.end();
    gpu.submit_and_wait(*cmd);
    ++passes;
    if (peeled(i) == 0) break;  // nothing peeled: done
  }
  gpu.submit_and_wait([&](vk::CommandBuffer c) { opaque_depth_to_attachment(c, s.targets); });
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
  s.counters = {{"peel_passes", peels}, {"unpeeled", s.dropped},
                {"stopped_by_cap", peels == max_passes && c.peeled[peels - 1] > 0}};
  return s;
}

}  // namespace oit
