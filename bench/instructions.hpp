// Instructions retired by the whole process (every thread started after it opens, so lavapipe's
// rasterizer threads too), from the CPU's performance counter (perf_event_open): a measure of a
// CPU device's work that other processes on the machine barely move, unlike time. Open it before
// the Vulkan device, whose threads then inherit it. Where the kernel or the machine has no such
// counter (containers, some virtual machines), it says why and bench goes on without it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace oit {

class InstructionCounter {
 public:
  // Opens the process's counter (from the main thread, before the Gpu). Counting is asked for
  // (bench --instructions), not always on: the kernel then saves and restores the counter at
  // every switch of every thread, which slows lavapipe's short frames measurably.
  static void open();
  // The process's counter: open()'s, else one that counts nothing and says why.
  static InstructionCounter& process();
  std::optional<uint64_t> read() const;  // user-space instructions so far; none if unavailable
  const std::string& unavailable() const { return why_; }  // empty when it counts

 private:
  explicit InstructionCounter(bool open);
  int fd_ = -1;
  std::string why_;
};

}  // namespace oit
