#include "techniques/multisample.hpp"

#include <fmt/format.h>

#include "shaders/common/interface.h"

namespace oit {

Knob per_pixel_resolve_knob() {
  return {"per_pixel_resolve", 0, 0, 1,
          "at samples > 1: 0 resolves per sample, 1 once per pixel averaging the samples"};
}

std::string resolve_shader(const Gpu& gpu, const TechniqueSetup& setup, const std::string& folder) {
  if (setup.extent.samples == 1) return folder + "/resolve.frag";
  if (setup.knobs.at("per_pixel_resolve") != 0) return folder + "/resolve_pixel.frag";
  if (!gpu.physical().getFeatures().sampleRateShading)
    throw DeviceError(
        fmt::format("per-sample resolve needs sampleRateShading, which {} lacks "
                    "(per_pixel_resolve=1 does without)",
                    gpu.info().name));
  return folder + "/resolve_sample.frag";
}

Knob sort_knob() {
  return {"sort",
          0,
          1,
          0,
          "the resolve's sort: network (chunks of 16 through an insertion network, a walk per "
          "chunk), register (the pixel's fragments in 8 to 64 registers, one bitonic sort; "
          "deeper pixels by network) or binned (pixels grouped by fragment count, a pass per "
          "group with its own sort; one sample)",
          {0, 1, 2},
          {{"network", 0}, {"register", 1}, {"binned", 2}}};
}

std::pair<uint32_t, uint32_t> sort_constant(const TechniqueSetup& setup) {
  return {OIT_SPEC_RESOLVE_SORT, uint32_t(setup.knobs.at("sort"))};
}

void require_single_sample(const TechniqueSetup& setup, const std::string& why) {
  if (setup.extent.samples > 1)
    throw UnsupportedError(
        fmt::format("not supported at {} samples: {}", setup.extent.samples, why));
}

}  // namespace oit
