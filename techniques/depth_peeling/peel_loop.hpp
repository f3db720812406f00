// What depth-peeling and dual-depth-peeling share: the frame's peel loop, which decides after
// every pass whether to go on (the paper's occlusion-query loop: the CPU reads what the pass
// peeled, inside the measured frame), and their stats from the per-pass peeled counts.
#pragma once

#include <functional>

#include "shaders/common/interface.h"
#include "techniques/technique.hpp"

namespace oit {

// The knob that picks how a frame knows its pass count: 0 (default) asks after every pass,
// 1 reuses the previous frame's count (the common shortcut: no round trip, one frame late).
Knob reuse_passes_knob();

// Records peel passes "peel 0", "peel 1", ... each in its own scope: `peel(i)` records pass i,
// whose shader counts what it peeled into `counters` (shaderio::PeelCounters). With `fixed` > 0
// it records that many and never waits; otherwise, after each pass but one at the cap, it
// copies `counters` into `readback`, the frame waits for the GPU (ctx.wait_for_gpu, timed as
// "readback wait"), and the loop stops after the first pass that peeled nothing, or at
// `max_passes`. Returns the passes recorded.
uint32_t record_peel_loop(const FrameContext& ctx, PassTimer& timer, uint32_t max_passes,
                          uint32_t fixed, const Buffer& counters, const Buffer& readback,
                          const std::function<void(uint32_t)>& peel);

// Stats of `peels` peel passes over `total` fragments: stored = peeled, dropped = never peeled.
// `passes` counts every geometry pass (dual adds its min-max pass).
TechniqueStats peel_stats(const shaderio::PeelCounters& c, uint64_t total, uint32_t peels,
                          uint32_t max_passes, uint32_t passes);

}  // namespace oit
