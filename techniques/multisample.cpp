#include "techniques/multisample.hpp"

namespace oit {

Knob per_pixel_resolve_knob() {
  return {"per_pixel_resolve", 0, 0, 1,
          "at samples > 1: 0 resolves per sample, 1 once per pixel averaging the samples"};
}

Requirement per_sample_resolve_need() {
  return {.feature = sample_rate_shading(),
          .why = "its per-sample resolve (per_pixel_resolve=1 does without)",
          .knob = "per_pixel_resolve",
          .values = {0},
          .multisampled = true};
}

std::string resolve_shader(const TechniqueSetup& setup, const ResolveVariants& v) {
  if (setup.extent.samples == 1) return v.one;
  return setup.knobs.at("per_pixel_resolve") != 0 ? v.per_pixel : v.per_sample;
}

}  // namespace oit
