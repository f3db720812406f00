// sort=binned, shared by the array and list techniques: pixels grouped by their fragment count
// (in the spirit of Knowles et al.'s backwards memory allocation) and each group resolved by the
// sort that suits it. One "resolve" pass: a classifying draw (`classify`) writes each
// pixel's bin into a depth image of the pass's own, then one full-screen draw per bin at that
// bin's depth, tested EQUAL, runs the technique's resolve specialized to the bin
// (shaders/common/register_sort.glsl). Pixels without fragments are never shaded.
#pragma once

#include <string>
#include <vector>

#include "harness/frame_recorder.hpp"
#include "techniques/technique.hpp"

namespace oit {

class BinnedResolve {
 public:
  // `classify` and `resolve` are the technique's shaders (the resolve's source with
  // OIT_CLASSIFY defined, and itself), `constants` their specialization, the sort and bin
  // constants added here. Throws UnsupportedError above one sample.
  void allocate(const Gpu& gpu, const TechniqueSetup& setup, const std::string& classify,
                const std::string& resolve, const std::vector<vk::DescriptorSetLayout>& layouts,
                const SpecConstants& constants);
  void record(FrameRecorder& frame, vk::DescriptorSet set) const;

 private:
  Image bins_;
  Pipeline classify_;
  std::vector<Pipeline> resolves_;  // bin 1 (up to 8 fragments) to 5 (past 64: the network)
};

// The sort knob's value for binned, and why it does not take tail=1.
inline constexpr int kBinnedSort = 2;
inline constexpr const char* kBinnedTail =
    "sort=binned with tail=1: a pixel whose fragments all went to the tail would not be shaded";

}  // namespace oit
