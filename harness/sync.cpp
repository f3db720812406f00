#include "harness/sync.hpp"

namespace oit {

void memory_barrier(vk::CommandBuffer cmd, vk::PipelineStageFlags2 src_stage,
                    vk::AccessFlags2 src_access, vk::PipelineStageFlags2 dst_stage,
                    vk::AccessFlags2 dst_access) {
  const vk::MemoryBarrier2 barrier{.srcStageMask = src_stage,
                                   .srcAccessMask = src_access,
                                   .dstStageMask = dst_stage,
                                   .dstAccessMask = dst_access};
  cmd.pipelineBarrier2({.memoryBarrierCount = 1, .pMemoryBarriers = &barrier});
}

void image_barrier(vk::CommandBuffer cmd, const Image& image, vk::ImageLayout old_layout,
                   vk::ImageLayout new_layout, vk::PipelineStageFlags2 src_stage,
                   vk::AccessFlags2 src_access, vk::PipelineStageFlags2 dst_stage,
                   vk::AccessFlags2 dst_access) {
  const vk::ImageMemoryBarrier2 barrier{.srcStageMask = src_stage,
                                        .srcAccessMask = src_access,
                                        .dstStageMask = dst_stage,
                                        .dstAccessMask = dst_access,
                                        .oldLayout = old_layout,
                                        .newLayout = new_layout,
                                        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                        .image = *image,
                                        .subresourceRange = {image.aspect, 0, 1, 0, image.layers}};
  cmd.pipelineBarrier2({.imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &barrier});
}

}  // namespace oit

namespace oit {
void copy_to_host(vk::CommandBuffer cmd, const Buffer& src, const Buffer& dst,
                  vk::PipelineStageFlags2 src_stage, vk::AccessFlags2 src_access) {
  memory_barrier(cmd, src_stage, src_access, vk::PipelineStageFlagBits2::eCopy,
                 vk::AccessFlagBits2::eTransferRead);
  cmd.copyBuffer(*src, *dst, vk::BufferCopy{.size = std::min(src.size, dst.size)});
  memory_barrier(cmd, vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite,
                 vk::PipelineStageFlagBits2::eHost, vk::AccessFlagBits2::eHostRead);
}
}  // namespace oit

namespace oit {
void update_uniform(vk::CommandBuffer cmd, const Buffer& buffer, const void* data,
                    vk::DeviceSize size, vk::PipelineStageFlags2 readers) {
  memory_barrier(cmd, readers, {}, vk::PipelineStageFlagBits2::eTransfer,
                 vk::AccessFlagBits2::eTransferWrite);
  cmd.updateBuffer(*buffer, 0, size, data);
  memory_barrier(cmd, vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite,
                 readers, vk::AccessFlagBits2::eUniformRead);
}
}  // namespace oit

namespace oit {
void clear_counters(vk::CommandBuffer cmd, const Buffer& buffer, vk::PipelineStageFlags2 users) {
  memory_barrier(cmd, users | vk::PipelineStageFlagBits2::eCopy,
                 vk::AccessFlagBits2::eShaderStorageWrite, vk::PipelineStageFlagBits2::eTransfer,
                 vk::AccessFlagBits2::eTransferWrite);
  cmd.fillBuffer(*buffer, 0, VK_WHOLE_SIZE, 0);
  memory_barrier(
      cmd, vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite, users,
      vk::AccessFlagBits2::eShaderStorageRead | vk::AccessFlagBits2::eShaderStorageWrite);
}

void clear_storage_image(vk::CommandBuffer cmd, const Image& image, uint32_t value,
                         vk::PipelineStageFlags2 users) {
  image_barrier(cmd, image, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral, users, {},
                vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite);
  cmd.clearColorImage(
      *image, vk::ImageLayout::eGeneral,
      vk::ClearColorValue{std::array<uint32_t, 4>{value, 0, 0, 0}},
      vk::ImageSubresourceRange{vk::ImageAspectFlagBits::eColor, 0, 1, 0, image.layers});
  image_barrier(cmd, image, vk::ImageLayout::eGeneral, vk::ImageLayout::eGeneral,
                vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite, users,
                vk::AccessFlagBits2::eShaderStorageRead | vk::AccessFlagBits2::eShaderStorageWrite);
}
}  // namespace oit
