#include "techniques/multisample.hpp"

#include <fmt/format.h>

namespace oit {

Knob per_pixel_resolve_knob() {
  return {"per_pixel_resolve", 0, 0, 1,
          "at samples > 1: 0 resolves per sample, 1 once per pixel averaging the samples"};
}

std::string resolve_shader(const Gpu& gpu, const TechniqueSetup& setup, const ResolveVariants& v) {
  if (setup.extent.samples == 1) return v.one;
  if (setup.knobs.at("per_pixel_resolve") != 0) return v.per_pixel;
  if (!gpu.physical().getFeatures().sampleRateShading)
    throw DeviceError(
        fmt::format("per-sample resolve needs sampleRateShading, which {} lacks "
                    "(per_pixel_resolve=1 does without)",
                    gpu.info().name));
  return v.per_sample;
}

}  // namespace oit
