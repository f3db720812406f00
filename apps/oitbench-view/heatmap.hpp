// The viewer's depth-complexity view: a heat map of fragments per pixel.
#pragma once

#include "harness/complexity.hpp"
#include "harness/image.hpp"

namespace oit::view {

// Dark blue through green to yellow as the count grows toward the maximum; black where none.
ImageRGBA8 complexity_heatmap(const DepthComplexity& dc);

}  // namespace oit::view
