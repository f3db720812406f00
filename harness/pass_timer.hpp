// GPU time per named pass from timestamp queries, on one clock: a frame is a run of stamps, and
// each pass runs from the stamp that opens it to the next one. next(cmd, "build") ends the open
// pass and starts "build" with one stamp; close() ends it without starting another; the frame
// clock runs from the frame's first stamp (its first pass's) to end_frame()'s. Stamp intervals no
// pass covers are the frame's untimed part. Ticks are masked by the queue's timestampValidBits and
// scaled by timestampPeriod.
#pragma once

#include <optional>
#include <string>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "harness/gpu.hpp"

namespace oit {

struct PassTime {
  std::string name;
  double ms = 0;
};

struct FrameTimes {
  std::vector<PassTime> passes;  // recording order; a name may recur (each readback wait)
  double frame_ms = 0;           // the frame clock: first stamp to last
  double untimed_ms = 0;         // stamp intervals inside the frame that no pass covers
};

// The median of per-frame values (0 for none): what results report of timed frames.
double median(std::vector<double> v);
// A counter's key from a pass's or a memory purpose's words: letters, digits and '_' ("grid
// build" is grid_build), as techniques' and the shadow workload's counters both name them.
std::string counter_name(std::string words);

class PassTimer {
 public:
  // Enough for a frame of 512 peel passes, each with its readback wait, and the rest.
  explicit PassTimer(const Gpu& gpu, uint32_t max_passes = 1088);

  // Resets the pool; first in each frame's command buffer. The first stamp starts the clock.
  void begin_frame(vk::CommandBuffer cmd);
  // One stamp that ends the open pass (if any) and starts `name`. Later command buffers of the
  // same frame (a frame that submits midway) go on with the same timer.
  void next(vk::CommandBuffer cmd, std::string name);
  // Ends the open pass; what follows until the next pass is untimed.
  void close(vk::CommandBuffer cmd);
  // Ends the open pass and the frame clock; last in the frame.
  void end_frame(vk::CommandBuffer cmd);
  // The last submitted frame's passes and clock. Call after it completed.
  FrameTimes read() const;

 private:
  void stamp(vk::CommandBuffer cmd);

  const Gpu& gpu_;
  vk::raii::QueryPool pool_{nullptr};
  uint32_t capacity_;  // stamps
  uint32_t stamps_ = 0;
  struct Span {
    std::string name;
    uint32_t begin, end;  // stamp indices
  };
  std::vector<Span> spans_;
  bool open_ = false, begun_ = false;
  uint64_t mask_;
  double ns_per_tick_;
};

}  // namespace oit
