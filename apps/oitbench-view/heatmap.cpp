#include "apps/oitbench-view/heatmap.hpp"

#include <algorithm>

namespace oit::view {

ImageRGBA8 complexity_heatmap(const DepthComplexity& dc) {
  ImageRGBA8 out{dc.extent.width, dc.extent.height, std::vector<uint8_t>(dc.counts.size() * 4)};
  const float max = float(std::max(dc.max, 1u));
  for (size_t i = 0; i < dc.counts.size(); ++i) {
    // Dark blue through green to yellow as the fragment count grows; black where none.
    const float t = float(dc.counts[i]) / max;
    uint8_t* p = &out.pixels[i * 4];
    p[0] = uint8_t(255 * std::clamp(2 * t - 1, 0.0f, 1.0f));
    p[1] = dc.counts[i] ? uint8_t(64 + 191 * t) : 0;
    p[2] = dc.counts[i] ? uint8_t(160 * (1 - t)) : 0;
    p[3] = 255;
  }
  return out;
}

}  // namespace oit::view
