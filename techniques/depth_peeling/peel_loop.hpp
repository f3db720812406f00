// What depth-peeling and dual-depth-peeling share: when the frame's peel loop stops (after every
// pass the CPU reads what it peeled, inside the measured frame: the paper's occlusion-query
// loop), and their stats from the per-pass peeled counts.
#pragma once

#include <functional>

#include "shaders/common/interface.h"
#include "techniques/technique.hpp"

namespace oit {

// The knob that picks how a frame knows its pass count: 0 (default) asks after every pass,
// 1 reuses the previous frame's count (the common shortcut: no round trip, one frame late).
Knob reuse_passes_knob();

// Records the frame's peel passes "peel 0", "peel 1", ... through frame.repeat, each by
// `peel(i, cmd)` with the opaque depth sampled; its shader counts what it peeled into the
// counters that `readback` receives (shaderio::PeelCounters, registered with frame.read_back).
// Deciding (reuse off, or no previous frame), the frame waits after each pass and stops after
// the first that peeled nothing, or at max_passes; reusing, it records the previous frame's
// `last` passes and never waits. Returns the passes recorded.
uint32_t record_peels(FrameRecorder& frame, uint32_t max_passes, bool reuse, uint32_t last,
                      const Buffer& readback,
                      const std::function<void(uint32_t, vk::CommandBuffer)>& peel);

// Stats of `peels` peel passes over `total` fragments: stored = peeled, dropped = never peeled.
// `passes` counts every geometry pass (dual adds its min-max pass).
TechniqueStats peel_stats(const shaderio::PeelCounters& c, uint64_t total, uint32_t peels,
                          uint32_t max_passes, uint32_t passes);

}  // namespace oit
