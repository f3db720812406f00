// Tail blending, shared by the bounded list and array techniques (linked-list, freepipe, their
// tail=1 knob) and hybrid transparency: the targets their build pass blends what it cannot keep
// into (shaders/common/tail.glsl), and the knob. What reaches the tail is composited behind the
// sorted fragments, unsorted among itself; counted by the technique as tail_blended.
#pragma once

#include <vector>

#include "techniques/technique.hpp"

namespace oit {

// "tail": 0 drops (and counts) what does not fit, 1 blends it into the tail.
Knob tail_knob();
// tail=1 takes one sample (its targets are single-sampled).
SampleLimit tail_one_sample();
// What the tail's targets need of the device: at tail=1, or at every setting (hybrid's tail).
std::vector<Requirement> tail_needs(bool every_setting = false);

class TailTargets {
 public:
  // The two images (RGBA16F sum, R16 revealage), through the ledger, and their sampler.
  void allocate(const Gpu& gpu, const TechniqueSetup& setup);
  // Their bindings (OIT_BINDING_TAIL_*), appended to the technique's set, read by its resolve;
  // after allocate().
  void add_descriptors(std::vector<Descriptor>& descriptors) const;
  // The build pipeline's color attachments 0 and 1 and their blending.
  void add_attachments(GraphicsPipelineDesc& build) const;
  // The build pass's color targets, cleared to an empty tail.
  std::vector<ColorTarget> targets() const;

 private:
  Image accum_, reveal_;
  vk::raii::Sampler sampler_{nullptr};
};

}  // namespace oit
