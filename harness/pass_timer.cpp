#include "harness/pass_timer.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace oit {
namespace {

// A stamp, then an execution barrier: the work after a stamp starts only once it is written.
// Without it lavapipe bins the stamp with the pass's draws and writes it when its last tile
// reaches it, so a scope's first stamp lands at the end of its own work (unsorted blending
// measured 0.09 ms of a 4.4 ms pass, the rest untimed). On a GPU, stamps sit at pass boundaries,
// where the passes' own barriers already wait.
void stamp(vk::CommandBuffer cmd, vk::QueryPool pool, uint32_t query) {
  using Stage = vk::PipelineStageFlagBits2;
  cmd.writeTimestamp2(Stage::eAllCommands, pool, query);
  const vk::MemoryBarrier2 after{.srcStageMask = Stage::eAllCommands,
                                 .dstStageMask = Stage::eAllCommands};
  cmd.pipelineBarrier2({.memoryBarrierCount = 1, .pMemoryBarriers = &after});
}

}  // namespace

PassTimer::PassTimer(const Gpu& gpu, uint32_t max_scopes) : gpu_(gpu), capacity_(max_scopes) {
  // Two stamps per scope, then the frame clock's two.
  pool_ = vk::raii::QueryPool(
      gpu.device(), {.queryType = vk::QueryType::eTimestamp, .queryCount = 2 * max_scopes + 2});
  const uint32_t bits = gpu.timestamp_valid_bits();
  mask_ = bits >= 64 ? ~0ull : (1ull << bits) - 1;
  ns_per_tick_ = gpu.limits().timestampPeriod;
}

void PassTimer::reset(vk::CommandBuffer cmd) {
  cmd.resetQueryPool(*pool_, 0, 2 * capacity_ + 2);
  names_.clear();
  stamp(cmd, *pool_, 2 * capacity_);
}

void PassTimer::end_frame(vk::CommandBuffer cmd) { stamp(cmd, *pool_, 2 * capacity_ + 1); }

double PassTimer::frame_ms() const {
  const auto [r, ticks] =
      pool_.getResults<uint64_t>(2 * capacity_, 2, 2 * sizeof(uint64_t), sizeof(uint64_t),
                                 vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
  if (r != vk::Result::eSuccess)
    throw DeviceError(fmt::format("reading the frame clock failed: {}", vk::to_string(r)));
  return double((ticks[1] - ticks[0]) & mask_) * ns_per_tick_ * 1e-6;
}

uint32_t PassTimer::open(vk::CommandBuffer cmd, std::string name) {
  const uint32_t index = uint32_t(names_.size());
  if (index >= capacity_)
    throw std::length_error(fmt::format("more than {} timed passes in one frame", capacity_));
  names_.push_back(std::move(name));
  // ALL_COMMANDS: the stamp is written once every earlier command has finished, so a scope
  // measures its own work and not the tail of the previous pass.
  stamp(cmd, *pool_, 2 * index);
  return index;
}

void PassTimer::close(vk::CommandBuffer cmd, uint32_t index) { stamp(cmd, *pool_, 2 * index + 1); }

PassTimer::Scope::Scope(PassTimer& timer, vk::CommandBuffer cmd, std::string name)
    : timer_(timer), cmd_(cmd), index_(timer.open(cmd, std::move(name))) {}

PassTimer::Scope::~Scope() { timer_.close(cmd_, index_); }

std::vector<PassTime> PassTimer::read() const {
  std::vector<PassTime> out;
  if (names_.empty()) return out;
  const uint32_t n = uint32_t(2 * names_.size());
  const auto [r, ticks] =
      pool_.getResults<uint64_t>(0, n, n * sizeof(uint64_t), sizeof(uint64_t),
                                 vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
  if (r != vk::Result::eSuccess)
    throw DeviceError(fmt::format("reading timestamps failed: {}", vk::to_string(r)));
  for (size_t i = 0; i < names_.size(); ++i) {
    const uint64_t delta = (ticks[2 * i + 1] - ticks[2 * i]) & mask_;
    out.push_back({names_[i], double(delta) * ns_per_tick_ * 1e-6});
  }
  return out;
}

}  // namespace oit
