// What the techniques share about sample counts: the multisampled resolves
// (shaders/common/msaa_resolve.glsl) of the array and list techniques. Which sample counts a
// technique takes its registration says (samples, one_sample_why, one_sample_at).
#pragma once

#include <string>

#include "techniques/technique.hpp"

namespace oit {

// The knob that picks per-sample or per-pixel resolve, what the per-sample one needs of the
// device (a registration's `needs`), and the resolve shader for the frame: `one` at one sample,
// else `per_sample` or `per_pixel` (whole names, as the build checks them).
Knob per_pixel_resolve_knob();
Requirement per_sample_resolve_need();
struct ResolveVariants {
  const char* one;
  const char* per_sample;
  const char* per_pixel;
};
std::string resolve_shader(const TechniqueSetup& setup, const ResolveVariants& v);

}  // namespace oit
