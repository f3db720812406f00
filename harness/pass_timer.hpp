// GPU time per named pass from timestamp queries: each pass is recorded inside a scope, e.g.
//   { auto s = timer.scope(cmd, "build"); ...draws... }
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
  explicit PassTimer(const Gpu& gpu, uint32_t max_scopes = 512);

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

  // Records the reset of the query pool; call at the start of each frame's command buffer.
  void reset(vk::CommandBuffer cmd);
  [[nodiscard]] Scope scope(vk::CommandBuffer cmd, std::string name) {
    return Scope(*this, cmd, std::move(name));
  }
  // The scopes of the last submitted frame, in recording order. Call after it completed.
  std::vector<PassTime> read() const;

 private:
  const Gpu& gpu_;
  vk::raii::QueryPool pool_{nullptr};
  uint32_t capacity_;
  std::vector<std::string> names_;
  uint64_t mask_;
  double ns_per_tick_;
};

}  // namespace oit
