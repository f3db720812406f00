// bucket-depth-peeling: bucket depth peeling (Liu, Huang, Liu and Wu, HPG 2009). A bounding pass
// finds each pixel's depth range; the range is split into buckets, the channels of up to eight
// RGBA32F color attachments, and each fragment writes its depth into its bucket with MAX
// blending, so one geometry pass sorts up to 32 layers. Fragments that share a bucket collide:
// one is kept, the others are lost and counted.
//
// Where this differs from the paper: a bucket holds a 32-bit depth, not a color, and MAX blending
// keeps channels independently, so a color packed beside the depth could come from another
// fragment. Colors therefore take a second geometry pass: the fragment whose depth its bucket
// kept stores its color into an r32ui image layer per bucket (imageAtomicMax, so ties are
// deterministic). The paper's multi-pass remedy for collisions is left out; the `buckets` knob
// trades attachments for collisions instead.
//
// bucket-depth-peeling-adaptive, the paper's adaptive scheme (the same class, adaptive = true): a
// histogram pass ORs one bit per occupied depth bin (up to 8 x 128 bins over the pixel's range,
// logic op on RGBA32UI attachments); a fragment's bucket is then the number of occupied bins in
// front of its own, so buckets follow the depth distribution and fragments collide only when
// they share a bin or when more bins are occupied than there are buckets. One more geometry
// pass than uniform.
#pragma once

#include "techniques/technique.hpp"

namespace oit {

std::vector<Knob> bucket_knobs();

class BucketDepthPeeling : public Technique {
 public:
  // adaptive: the paper's adaptive scheme (bucket-depth-peeling-adaptive), with its histogram
  // pass; else uniform buckets over each pixel's depth range.
  explicit BucketDepthPeeling(bool adaptive) : adaptive_(adaptive) {}
  void allocate(const Gpu& gpu, const TechniqueSetup& setup) override;
  void record(FrameRecorder& frame) override;
  TechniqueStats collect(const Gpu& gpu) override;

 private:
  const bool adaptive_;

  uint32_t buckets_ = 0, depth_targets_ = 0, histogram_targets_ = 0;
  Image bounds_, colors_, unused_histogram_;
  std::vector<Image> depths_, histogram_;
  Counters counters_;
  vk::raii::Sampler sampler_{nullptr};
  std::unique_ptr<DescriptorSet> set_;
  Pipeline bounds_pass_, histogram_pass_, capture_pass_, color_pass_, resolve_pass_;
};

}  // namespace oit
