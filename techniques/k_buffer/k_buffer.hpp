// The k-buffer's class, knob and needs, shared by k-buffer (techniques/k_buffer/) and hybrid
// transparency (techniques/hybrid/): the same slots, with a tail behind them.
#pragma once

#include <memory>

#include "techniques/tail.hpp"
#include "techniques/technique.hpp"

namespace oit {

// "k": slots per pixel.
Knob k_knob();
// Its slots' 64-bit atomic min.
Requirement k_buffer_needs();

// hybrid: what the k nearest displace is blended into the tail (TailTargets) and composited
// behind them; else it is lost and counted.
class KBuffer : public Technique {
 public:
  explicit KBuffer(bool hybrid) : hybrid_(hybrid) {}
  void allocate(const Gpu& gpu, const TechniqueSetup& setup) override;
  void record(FrameRecorder& frame) override;
  TechniqueStats collect(const Gpu& gpu) override;

 private:
  const bool hybrid_;
  uint32_t k_ = 8;
  Buffer slots_;
  Counters counters_;
  TailTargets tail_;
  std::unique_ptr<DescriptorSet> set_;
  Pipeline build_, resolve_;
};

}  // namespace oit
