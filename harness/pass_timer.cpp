#include "harness/pass_timer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace oit {

PassTimer::PassTimer(const Gpu& gpu, uint32_t max_passes) : gpu_(gpu), capacity_(max_passes + 2) {
  pool_ = vk::raii::QueryPool(gpu.device(),
                              {.queryType = vk::QueryType::eTimestamp, .queryCount = capacity_});
  const uint32_t bits = gpu.timestamp_valid_bits();
  mask_ = bits >= 64 ? ~0ull : (1ull << bits) - 1;
  ns_per_tick_ = gpu.limits().timestampPeriod;
}

// A stamp once every earlier command has finished, then a full memory dependency: the work
// after it starts once it is written and sees every earlier write. This is the barrier between
// any two passes (the harness's, so techniques place none of their own there). Without the
// wait after it lavapipe bins the stamp with the next pass's draws and writes it when its last
// tile reaches it, so a pass's first stamp lands at the end of its own work.
void PassTimer::stamp(vk::CommandBuffer cmd) {
  if (stamps_ >= capacity_)
    throw std::length_error(fmt::format("more than {} timed passes in one frame", capacity_ - 2));
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  cmd.writeTimestamp2(Stage::eAllCommands, *pool_, stamps_++);
  const vk::MemoryBarrier2 after{.srcStageMask = Stage::eAllCommands,
                                 .srcAccessMask = Access::eMemoryWrite,
                                 .dstStageMask = Stage::eAllCommands,
                                 .dstAccessMask = Access::eMemoryRead | Access::eMemoryWrite};
  cmd.pipelineBarrier2({.memoryBarrierCount = 1, .pMemoryBarriers = &after});
}

void PassTimer::begin_frame(vk::CommandBuffer cmd) {
  cmd.resetQueryPool(*pool_, 0, capacity_);
  spans_.clear();
  stamps_ = 0;
  open_ = false;
  begun_ = true;
}

void PassTimer::next(vk::CommandBuffer cmd, std::string name) {
  if (!begun_) throw std::logic_error("a pass before the frame began");
  if (stamps_ + 1 >= capacity_)  // keep one stamp for end_frame
    throw std::length_error(fmt::format("more than {} timed passes in one frame", capacity_ - 2));
  const uint32_t at = stamps_;
  if (open_) spans_.back().end = at;
  stamp(cmd);
  spans_.push_back({std::move(name), at, at});
  open_ = true;
}

void PassTimer::close(vk::CommandBuffer cmd) {
  if (!open_) return;
  spans_.back().end = stamps_;
  stamp(cmd);
  open_ = false;
}

void PassTimer::end_frame(vk::CommandBuffer cmd) {
  if (open_) spans_.back().end = stamps_;
  open_ = false;
  begun_ = false;
  stamp(cmd);
}

FrameTimes PassTimer::read() const {
  FrameTimes out;
  if (stamps_ < 2) return out;
  const auto [r, ticks] =
      pool_.getResults<uint64_t>(0, stamps_, stamps_ * sizeof(uint64_t), sizeof(uint64_t),
                                 vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
  if (r != vk::Result::eSuccess)
    throw DeviceError(fmt::format("reading timestamps failed: {}", vk::to_string(r)));
  const auto ms = [&](uint32_t from, uint32_t to) {
    return double((ticks[to] - ticks[from]) & mask_) * ns_per_tick_ * 1e-6;
  };
  // The untimed part is what lies between passes, counted interval by interval, so it is not
  // the clock less a sum of rounded parts.
  std::vector<bool> covered(stamps_ - 1, false);
  for (const Span& s : spans_) {
    out.passes.push_back({s.name, ms(s.begin, s.end)});
    for (uint32_t i = s.begin; i < s.end; ++i) covered[i] = true;
  }
  out.frame_ms = ms(0, stamps_ - 1);
  for (uint32_t i = 0; i + 1 < stamps_; ++i)
    if (!covered[i]) out.untimed_ms += ms(i, i + 1);
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string counter_name(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

}  // namespace oit
