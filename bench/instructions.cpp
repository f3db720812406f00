#include "bench/instructions.hpp"

#include <fmt/format.h>
#include <linux/perf_event.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>

namespace oit {

namespace {
std::unique_ptr<InstructionCounter>& the_counter() {
  static std::unique_ptr<InstructionCounter> counter;
  return counter;
}
}  // namespace

void InstructionCounter::open() {
  if (!the_counter()) the_counter().reset(new InstructionCounter(true));
}

InstructionCounter& InstructionCounter::process() {
  if (!the_counter()) the_counter().reset(new InstructionCounter(false));
  return *the_counter();
}

InstructionCounter::InstructionCounter(bool open) {
  if (!open) {
    why_ = "not counted (bench --instructions counts them)";
    return;
  }
  perf_event_attr attr{};
  attr.size = sizeof(attr);
  attr.type = PERF_TYPE_HARDWARE;
  attr.config = PERF_COUNT_HW_INSTRUCTIONS;
  attr.inherit = 1;  // threads created later count too; read() sums them while they live
  attr.exclude_kernel = 1;
  attr.exclude_hv = 1;
  fd_ = int(syscall(SYS_perf_event_open, &attr, 0, -1, -1, 0));
  if (fd_ < 0)
    why_ = fmt::format(
        "perf_event_open(instructions): {} (see /proc/sys/kernel/"
        "perf_event_paranoid)",
        std::strerror(errno));
}

std::optional<uint64_t> InstructionCounter::read() const {
  uint64_t value = 0;
  if (fd_ < 0 || ::read(fd_, &value, sizeof(value)) != ssize_t(sizeof(value))) return {};
  return value;
}

}  // namespace oit
