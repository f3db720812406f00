#include "harness/targets.hpp"

#include <fmt/format.h>

namespace oit {

void check_samples(const Gpu& gpu, uint32_t samples) {
  if (samples != 1 && samples != 2 && samples != 4 && samples != 8)
    throw DeviceError(fmt::format("{} samples per pixel: oitbench takes 1, 2, 4 or 8", samples));
  if (samples == 1) return;
  const auto& l = gpu.limits();
  const auto bit = vk::SampleCountFlagBits(samples);
  if (!(l.framebufferColorSampleCounts & bit) || !(l.framebufferDepthSampleCounts & bit) ||
      !(l.sampledImageDepthSampleCounts & bit) || !(l.framebufferNoAttachmentsSampleCounts & bit))
    throw DeviceError(
        fmt::format("{} cannot render {} samples per pixel", gpu.info().name, samples));
  if (!l.standardSampleLocations)
    throw DeviceError(fmt::format("{} lacks the standard sample positions", gpu.info().name));
}

FrameTargets::FrameTargets(const Gpu& gpu, Extent extent) : samples(extent.samples) {
  check_samples(gpu, samples);
  using Usage = vk::ImageUsageFlagBits;
  // Storage on a multisampled image would need shaderStorageImageMultisample; nothing uses it.
  color = make_image(gpu, kColorFormat, extent.size(),
                     Usage::eColorAttachment | Usage::eTransferSrc | Usage::eSampled |
                         (samples == 1 ? Usage::eStorage : Usage{}),
                     samples == 1 ? "opaque color" : "multisampled color", 0, samples);
  depth =
      make_image(gpu, kDepthFormat, extent.size(), Usage::eDepthStencilAttachment | Usage::eSampled,
                 samples == 1 ? "opaque depth" : "multisampled depth", 0, samples);
  nearest = make_nearest_sampler(gpu);
  if (samples > 1)
    resolved =
        make_image(gpu, kColorFormat, extent.size(),
                   Usage::eTransferDst | Usage::eTransferSrc | Usage::eSampled, "resolved color");
}

MemoryReport FrameTargets::memory() const {
  MemoryReport r;
  r.add(color);
  r.add(depth);
  if (samples > 1) r.add(resolved);
  return r;
}

}  // namespace oit
