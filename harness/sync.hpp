// Barrier helpers over synchronization2. Every hand-off between passes goes through these, so
// synchronization validation sees one explicit dependency per hand-off.
#pragma once

#include <vulkan/vulkan_raii.hpp>

#include "harness/memory.hpp"

namespace oit {

void memory_barrier(vk::CommandBuffer cmd, vk::PipelineStageFlags2 src_stage,
                    vk::AccessFlags2 src_access, vk::PipelineStageFlags2 dst_stage,
                    vk::AccessFlags2 dst_access);

void image_barrier(vk::CommandBuffer cmd, const Image& image, vk::ImageLayout old_layout,
                   vk::ImageLayout new_layout, vk::PipelineStageFlags2 src_stage,
                   vk::AccessFlags2 src_access, vk::PipelineStageFlags2 dst_stage,
                   vk::AccessFlags2 dst_access);

}  // namespace oit

namespace oit {
// Copies a device buffer (last written at src_stage/src_access) into a host-visible one and
// makes the copy visible to the host once the frame's fence signals.
void copy_to_host(vk::CommandBuffer cmd, const Buffer& src, const Buffer& dst,
                  vk::PipelineStageFlags2 src_stage, vk::AccessFlags2 src_access);
}  // namespace oit

namespace oit {
// Rewrites a small uniform buffer between passes of one command buffer (vkCmdUpdateBuffer),
// ordered after the previous pass's uniform reads and before the next pass's.
void update_uniform(vk::CommandBuffer cmd, const Buffer& buffer, const void* data,
                    vk::DeviceSize size, vk::PipelineStageFlags2 readers);
}  // namespace oit

namespace oit {
// Zeroes a counter buffer at the start of a frame: after `users` (and the last readback copy)
// are done with it, and before `users` read and write it again.
void clear_counters(vk::CommandBuffer cmd, const Buffer& buffer, vk::PipelineStageFlags2 users);
// Fills an r32ui storage image with `value` (old contents discarded) and leaves it in GENERAL
// for `users` to read and write.
void clear_storage_image(vk::CommandBuffer cmd, const Image& image, uint32_t value,
                         vk::PipelineStageFlags2 users);
}  // namespace oit
