#include "harness/complexity.hpp"

#include <algorithm>
#include <cstring>

#include "harness/sync.hpp"

namespace oit {

uint64_t DepthComplexity::excess_over(uint32_t k) const {
  uint64_t sum = 0;
  for (uint32_t c : counts) sum += c > k ? c - k : 0;
  return sum;
}

std::vector<uint64_t> DepthComplexity::histogram() const {
  std::vector<uint64_t> h(size_t(max) + 1, 0);
  for (uint32_t c : counts) h[c]++;
  return h;
}

DepthComplexity measure_depth_complexity(const Gpu& gpu, const SceneGpu& scene,
                                         const FrameTargets& targets, const OpaquePass& opaque,
                                         Extent extent) {
  Image counts =
      make_image(gpu, vk::Format::eR32Uint, extent.size(),
                 vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst |
                     vk::ImageUsageFlagBits::eTransferSrc,
                 "depth complexity counts");
  Buffer readback =
      make_buffer(gpu, extent.pixels() * sizeof(uint32_t), vk::BufferUsageFlagBits::eTransferDst,
                  "depth complexity readback", MemoryUse::kReadback);
  const bool multisampled = extent.samples > 1;
  const auto frag = vk::ShaderStageFlagBits::eFragment;
  std::vector descriptors{storage_image(OIT_BINDING_COMPLEXITY_COUNTS, counts, frag)};
  // Declared only where written: llvmpipe crashes binding a set with an unwritten sampler.
  if (multisampled)
    descriptors.push_back(opaque_depth(OIT_BINDING_COMPLEXITY_DEPTH, targets, frag));
  DescriptorSet set(gpu, descriptors);
  // One sample: the depth attachment's early test. More: the shader's per-sample test, as the
  // multisampled captures do (FrameRecorder::geometry).
  const Pipeline count = make_graphics_pipeline(
      gpu, {.fragment = multisampled ? "harness/complexity_ms.frag" : "harness/complexity.frag",
            .set_layouts = {scene.frame_layout(), set.layout()},
            .depth_format = multisampled ? vk::Format::eUndefined : kDepthFormat,
            .depth_test = !multisampled,
            .samples = extent.samples});
  run_frame(gpu, scene, targets, opaque, extent, [&](FrameRecorder& frame) {
    frame.geometry("count",
                   {.pipeline = &count, .set = set.set(), .before = [&](vk::CommandBuffer cmd) {
                      clear_storage_image(cmd, counts, 0,
                                          vk::PipelineStageFlagBits2::eFragmentShader);
                    }});
    frame.pass("copy", [&](vk::CommandBuffer cmd) {
      image_barrier(cmd, counts, vk::ImageLayout::eGeneral, vk::ImageLayout::eTransferSrcOptimal,
                    vk::PipelineStageFlagBits2::eFragmentShader,
                    vk::AccessFlagBits2::eShaderStorageWrite, vk::PipelineStageFlagBits2::eCopy,
                    vk::AccessFlagBits2::eTransferRead);
      cmd.copyImageToBuffer(
          *counts, vk::ImageLayout::eTransferSrcOptimal, *readback,
          vk::BufferImageCopy{.imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                              .imageExtent = {extent.width, extent.height, 1}});
      memory_barrier(cmd, vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite,
                     vk::PipelineStageFlagBits2::eHost, vk::AccessFlagBits2::eHostRead);
    });
  });

  DepthComplexity dc{.extent = extent};
  dc.counts.resize(extent.pixels());
  std::memcpy(dc.counts.data(), readback.mapped, dc.counts.size() * sizeof(uint32_t));
  for (uint32_t c : dc.counts) {
    dc.total += c;
    dc.max = std::max(dc.max, c);
    dc.covered += c > 0;
  }
  return dc;
}

}  // namespace oit
