// Host copies of the session's buffers and images, outside any frame (shadowing/session_impl.hpp).
#include <algorithm>
#include <cstring>

#include "harness/sync.hpp"
#include "shadowing/session_impl.hpp"

namespace oit::shadow_detail {

std::vector<uint8_t> read_bytes(const Gpu& gpu, const Buffer& src, vk::DeviceSize bytes) {
  const vk::DeviceSize size = bytes ? std::min(bytes, src.size) : src.size;
  Buffer dst = make_buffer(gpu, size, Usage::eTransferDst, "readback", MemoryUse::kReadback);
  gpu.submit_and_wait([&](vk::CommandBuffer cmd) {
    memory_barrier(cmd, Stage::eAllCommands, Access::eMemoryWrite, Stage::eCopy,
                   Access::eTransferRead);
    cmd.copyBuffer(*src, *dst, vk::BufferCopy{.size = size});
    memory_barrier(cmd, Stage::eCopy, Access::eTransferWrite, Stage::eHost, Access::eHostRead);
  });
  std::vector<uint8_t> out(size);
  std::memcpy(out.data(), dst.mapped, out.size());
  return out;
}

std::vector<uint8_t> read_image_bytes(const Gpu& gpu, const Image& image, size_t texel_bytes) {
  const size_t texels = size_t(image.extent.width) * image.extent.height;
  Buffer dst =
      make_buffer(gpu, texels * texel_bytes, Usage::eTransferDst, "readback", MemoryUse::kReadback);
  gpu.submit_and_wait([&](vk::CommandBuffer cmd) {
    image_barrier(cmd, image, kShaderRead, vk::ImageLayout::eTransferSrcOptimal, kPixelReaders, {},
                  Stage::eCopy, Access::eTransferRead);
    cmd.copyImageToBuffer(
        *image, vk::ImageLayout::eTransferSrcOptimal, *dst,
        vk::BufferImageCopy{.imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                            .imageExtent = {image.extent.width, image.extent.height, 1}});
    image_barrier(cmd, image, vk::ImageLayout::eTransferSrcOptimal, kShaderRead, Stage::eCopy, {},
                  kPixelReaders, Access::eShaderSampledRead);
    memory_barrier(cmd, Stage::eCopy, Access::eTransferWrite, Stage::eHost, Access::eHostRead);
  });
  std::vector<uint8_t> out(texels * texel_bytes);
  std::memcpy(out.data(), dst.mapped, out.size());
  return out;
}

}  // namespace oit::shadow_detail
