// What the techniques share about sample counts: the multisampled resolves
// (shaders/common/msaa_resolve.glsl) of the array and list techniques. Which sample counts a
// technique takes its registration says (samples, one_sample_why, one_sample_at).
#pragma once

#include <string>

#include "techniques/technique.hpp"

namespace oit {

// The knob that picks per-sample or per-pixel resolve, and the resolve shader for the frame:
// `one` at one sample, else `per_sample` or `per_pixel` (whole names, as the build checks them).
// Throws DeviceError when per-sample needs sampleRateShading and the device lacks it.
Knob per_pixel_resolve_knob();
struct ResolveVariants {
  const char* one;
  const char* per_sample;
  const char* per_pixel;
};
std::string resolve_shader(const Gpu& gpu, const TechniqueSetup& setup, const ResolveVariants& v);

}  // namespace oit
