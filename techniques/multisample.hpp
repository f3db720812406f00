// What the techniques share about sample counts and resolves: the single-sample check, the
// multisampled resolves (shaders/common/msaa_resolve.glsl) of the array and list techniques and
// their sort.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "techniques/technique.hpp"

namespace oit {

// Throws UnsupportedError unless the frame has one sample per pixel.
void require_single_sample(const TechniqueSetup& setup, const std::string& why);

// The knob that picks per-sample or per-pixel resolve, and the resolve shader for the frame,
// "<folder>/resolve.frag" at one sample, else its resolve_sample or resolve_pixel variant.
// Throws DeviceError when per-sample needs sampleRateShading and the device lacks it.
Knob per_pixel_resolve_knob();
std::string resolve_shader(const Gpu& gpu, const TechniqueSetup& setup, const std::string& folder);

// The knob that picks the resolve's sort (shaders/common/register_sort.glsl), shared by every
// array and list technique, and the specialization constant that carries it.
Knob sort_knob();
std::pair<uint32_t, uint32_t> sort_constant(const TechniqueSetup& setup);

}  // namespace oit
