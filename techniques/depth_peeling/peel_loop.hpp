// What depth-peeling and dual-depth-peeling share: the loop that finds how many passes a scene
// needs (the paper's occlusion-query loop, run once at allocation so that timed frames never
// stall on a readback per pass), and their stats from the per-pass peeled counts.
#pragma once

#include <functional>

#include "shaders/common/interface.h"
#include "techniques/technique.hpp"

namespace oit {

// Peels pass by pass, one submission each; the first also records the opaque pass and `begin`.
// `peel(ctx, i)` records pass i with the copy of its counters to the host, `peeled(i)` reads
// its count after the submission. Stops after the first pass that peels nothing, or at
// `max_passes`. Returns the passes recorded; leaves the opaque depth as record() expects it.
uint32_t discover_peel_passes(const Gpu& gpu, const TechniqueSetup& s, uint32_t max_passes,
                              const std::function<void(const FrameContext&)>& begin,
                              const std::function<void(const FrameContext&, uint32_t)>& peel,
                              const std::function<uint32_t(uint32_t)>& peeled);

// Stats of `peels` peel passes over `total` fragments: stored = peeled, dropped = never peeled.
// `passes` counts every geometry pass (dual adds its min-max pass).
TechniqueStats peel_stats(const shaderio::PeelCounters& c, uint64_t total, uint32_t peels,
                          uint32_t max_passes, uint32_t passes);

}  // namespace oit
