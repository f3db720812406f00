// GPU time per named pass from timestamp queries: each pass is recorded inside a scope, e.g.
//   { auto s = timer.scope(cmd, "build"); ...draws... }
// and the frame clock around all of it: a timestamp before the frame's first command (reset)
// and one after its last (end_frame). What no scope covers is the frame's untimed part.
// Ticks are masked by the queue's timestampValidBits and scaled by timestampPeriod.
#pragma once

#include <string>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "harness/gpu.hpp"

namespace oit {

struct PassTime {
  std::string name;
  double ms = 0;
};

class PassTimer {
 public:
  // Enough for a frame of 512 peel passes, each with its readback wait, and the rest.
  explicit PassTimer(const Gpu& gpu, uint32_t max_scopes = 1088);

  class Scope {
   public:
    Scope(PassTimer& timer, vk::CommandBuffer cmd, std::string name);
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
    ~Scope();

   private:
    PassTimer& timer_;
    vk::CommandBuffer cmd_;
    uint32_t index_;
  };

  // Records the reset of the query pool and the frame clock's start; call first in each frame's
  // command buffer, and end_frame() after its last command that belongs to the frame.
  void reset(vk::CommandBuffer cmd);
  void end_frame(vk::CommandBuffer cmd);
  [[nodiscard]] Scope scope(vk::CommandBuffer cmd, std::string name) {
    return Scope(*this, cmd, std::move(name));
  }
  // A part of the frame that starts in one command buffer and ends in another (the wait of a
  // frame that submits midway): open() returns the index that close() takes.
  uint32_t open(vk::CommandBuffer cmd, std::string name);
  void close(vk::CommandBuffer cmd, uint32_t index);
  // The scopes of the last submitted frame, in recording order. Call after it completed.
  std::vector<PassTime> read() const;
  // The last submitted frame's clock, from reset() to end_frame(), in ms.
  double frame_ms() const;

 private:
  const Gpu& gpu_;
  vk::raii::QueryPool pool_{nullptr};
  uint32_t capacity_;
  std::vector<std::string> names_;
  uint64_t mask_;
  double ns_per_tick_;
};

}  // namespace oit
