// The shared frame targets every technique renders into: the opaque color and depth (and,
// multisampled, the resolved color), and the sample counts a device can give them.
#pragma once

#include <vulkan/vulkan_raii.hpp>

#include "harness/gpu.hpp"
#include "harness/memory.hpp"
#include "harness/scene_gpu.hpp"

namespace oit {

inline constexpr vk::Format kColorFormat = vk::Format::eR8G8B8A8Unorm;
inline constexpr vk::Format kDepthFormat = vk::Format::eD32Sfloat;

// With samples > 1, color and depth are multisampled (the opaque pass renders them, techniques
// composite into color per sample or per pixel) and the harness resolves color into `resolved`
// after the technique: the final image.
struct FrameTargets {
  FrameTargets(const Gpu& gpu, Extent extent);
  uint32_t samples = 1;
  Image color;                         // opaque color, then the composite
  Image depth;                         // opaque depth, read-only for transparent passes
  Image resolved;                      // samples > 1: the resolved color
  vk::raii::Sampler nearest{nullptr};  // for passes that read these targets texel by texel
  const Image& final_color() const { return samples > 1 ? resolved : color; }
  MemoryReport memory() const;
};

// Throws DeviceError unless the device renders and samples color and depth at this count with
// the standard sample positions (which shaders/common/msaa.glsl and the CPU reference assume).
void check_samples(const Gpu& gpu, uint32_t samples);

}  // namespace oit
