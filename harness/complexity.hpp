// Depth complexity: the number of transparent fragments that survive the opaque depth test at
// each pixel, counted on the GPU by a dedicated pass. These are the exact numbers that
// reference sizing, drop counts and the "Layers" statistics are measured against.
#pragma once

#include <cstdint>
#include <vector>

#include "harness/passes.hpp"

namespace oit {

struct DepthComplexity {
  Extent extent;
  std::vector<uint32_t> counts;  // row-major, one per pixel
  uint64_t total = 0;            // transparent fragments in the frame
  uint32_t max = 0;              // per-pixel maximum
  uint64_t covered = 0;          // pixels with at least one fragment
  double mean_covered() const { return covered ? double(total) / double(covered) : 0.0; }
  // Fragments past the first k of each pixel: what a k-deep per-pixel array must drop.
  uint64_t excess_over(uint32_t k) const;
  // histogram[i] = pixels with exactly i fragments, for i in [0, max].
  std::vector<uint64_t> histogram() const;
};

DepthComplexity measure_depth_complexity(const Gpu& gpu, const SceneGpu& scene,
                                         const FrameTargets& targets, const OpaquePass& opaque,
                                         Extent extent);

}  // namespace oit
