#include "apps/oitbench-view/swapchain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "harness/sync.hpp"

namespace oit::view {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

Swapchain::Swapchain(const Gpu& gpu, vk::Extent2D size) : gpu_(gpu) {
  const auto& surface = gpu.surface();
  const auto caps = gpu.physical().getSurfaceCapabilitiesKHR(*surface);
  const auto usage = vk::ImageUsageFlagBits::eTransferDst | vk::ImageUsageFlagBits::eTransferSrc |
                     vk::ImageUsageFlagBits::eColorAttachment;
  if ((caps.supportedUsageFlags & usage) != usage)
    throw DeviceError(fmt::format(
        "{} cannot copy to and from this window's images and draw into them", gpu.info().name));
  for (const auto& f : gpu.physical().getSurfaceFormatsKHR(*surface))
    if (f.format == vk::Format::eB8G8R8A8Unorm || f.format == vk::Format::eR8G8B8A8Unorm) {
      format_ = f.format;
      bgra_ = f.format == vk::Format::eB8G8R8A8Unorm;
      break;
    }
  if (format_ == vk::Format::eUndefined)
    throw DeviceError("the window offers no 8-bit UNORM format (B8G8R8A8 or R8G8B8A8)");
  extent_ =
      caps.currentExtent.width != 0xFFFFFFFFu
          ? caps.currentExtent
          : vk::Extent2D{
                std::clamp(size.width, caps.minImageExtent.width, caps.maxImageExtent.width),
                std::clamp(size.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
  uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount) count = std::min(count, caps.maxImageCount);
  swapchain_ = vk::raii::SwapchainKHR(gpu.device(),
                                      {.surface = *surface,
                                       .minImageCount = count,
                                       .imageFormat = format_,
                                       .imageColorSpace = vk::ColorSpaceKHR::eSrgbNonlinear,
                                       .imageExtent = extent_,
                                       .imageArrayLayers = 1,
                                       .imageUsage = usage,
                                       .imageSharingMode = vk::SharingMode::eExclusive,
                                       .preTransform = caps.currentTransform,
                                       .compositeAlpha = vk::CompositeAlphaFlagBitsKHR::eOpaque,
                                       .presentMode = vk::PresentModeKHR::eFifo,  // always there
                                       .clipped = VK_TRUE});
  images_ = swapchain_.getImages();
  for (size_t i = 0; i < images_.size(); ++i)
    rendered_.emplace_back(gpu.device(), vk::SemaphoreCreateInfo{});
  acquired_ = vk::raii::Semaphore(gpu.device(), vk::SemaphoreCreateInfo{});
  done_ = vk::raii::Fence(gpu.device(), vk::FenceCreateInfo{});
  cmd_ = gpu.allocate_command_buffer();
  const vk::DeviceSize bytes = vk::DeviceSize(extent_.width) * extent_.height * 4;
  upload_ = make_buffer(gpu, bytes, vk::BufferUsageFlagBits::eTransferSrc, "window upload",
                        MemoryUse::kUpload);
  readback_ = make_buffer(gpu, bytes, vk::BufferUsageFlagBits::eTransferDst, "window readback",
                          MemoryUse::kReadback);
}

Swapchain::~Swapchain() { gpu_.queue().waitIdle(); }

namespace {
void swizzle_copy(uint8_t* dst, const uint8_t* src, size_t bytes, bool swap_red_blue) {
  if (!swap_red_blue) {
    std::memcpy(dst, src, bytes);
    return;
  }
  for (size_t i = 0; i + 3 < bytes; i += 4) {
    dst[i] = src[i + 2];
    dst[i + 1] = src[i + 1];
    dst[i + 2] = src[i];
    dst[i + 3] = src[i + 3];
  }
}
}  // namespace

bool Swapchain::present(const ImageRGBA8& image, ImageRGBA8* presented, const Overdraw& over) {
  if (image.width != extent_.width || image.height != extent_.height)
    throw std::logic_error("image and swapchain differ in size");
  uint32_t index = 0;
  try {
    index = swapchain_.acquireNextImage(UINT64_MAX, *acquired_).second;
  } catch (const vk::OutOfDateKHRError&) {
    return false;
  }
  swizzle_copy(static_cast<uint8_t*>(upload_.mapped), image.pixels.data(), image.pixels.size(),
               bgra_);

  const vk::Image target = images_[index];
  auto barrier = [&](vk::ImageLayout from, vk::ImageLayout to, vk::PipelineStageFlags2 src_stage,
                     vk::AccessFlags2 src, vk::PipelineStageFlags2 dst_stage,
                     vk::AccessFlags2 dst) {
    const vk::ImageMemoryBarrier2 b{
        .srcStageMask = src_stage,
        .srcAccessMask = src,
        .dstStageMask = dst_stage,
        .dstAccessMask = dst,
        .oldLayout = from,
        .newLayout = to,
        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .image = target,
        .subresourceRange = {vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1}};
    cmd_.pipelineBarrier2({.imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &b});
  };
  const vk::BufferImageCopy region{.imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                                   .imageExtent = {extent_.width, extent_.height, 1}};
  cmd_.reset();
  cmd_.begin({.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
  // The acquire semaphore is waited at the copy stage, so the layout change happens after it.
  barrier(vk::ImageLayout::eUndefined, vk::ImageLayout::eTransferDstOptimal, Stage::eCopy, {},
          Stage::eCopy, Access::eTransferWrite);
  cmd_.copyBufferToImage(*upload_, target, vk::ImageLayout::eTransferDstOptimal, region);
  vk::ImageLayout layout = vk::ImageLayout::eTransferDstOptimal;
  // What last wrote the image: the copy, or the panel's draw over it.
  vk::PipelineStageFlags2 written = Stage::eCopy;
  vk::AccessFlags2 write = Access::eTransferWrite;
  if (over) {
    over(*cmd_, target, extent_);
    layout = vk::ImageLayout::eColorAttachmentOptimal;
    written = Stage::eColorAttachmentOutput;
    write = Access::eColorAttachmentWrite;
  }
  if (presented) {
    barrier(layout, vk::ImageLayout::eTransferSrcOptimal, written, write, Stage::eCopy,
            Access::eTransferRead);
    layout = vk::ImageLayout::eTransferSrcOptimal;
    cmd_.copyImageToBuffer(target, layout, *readback_, region);
    memory_barrier(*cmd_, Stage::eCopy, Access::eTransferWrite, Stage::eHost, Access::eHostRead);
  }
  barrier(layout, vk::ImageLayout::ePresentSrcKHR, presented ? Stage::eCopy : written,
          presented ? Access::eNone : write, Stage::eNone, {});
  cmd_.end();
  const vk::SemaphoreSubmitInfo wait{.semaphore = *acquired_, .stageMask = Stage::eCopy};
  const vk::SemaphoreSubmitInfo signal{.semaphore = *rendered_[index],
                                       .stageMask = Stage::eAllCommands};
  const vk::CommandBufferSubmitInfo cb{.commandBuffer = *cmd_};
  gpu_.queue().submit2(vk::SubmitInfo2{.waitSemaphoreInfoCount = 1,
                                       .pWaitSemaphoreInfos = &wait,
                                       .commandBufferInfoCount = 1,
                                       .pCommandBufferInfos = &cb,
                                       .signalSemaphoreInfoCount = 1,
                                       .pSignalSemaphoreInfos = &signal},
                       *done_);
  const vk::Result waited = gpu_.device().waitForFences(*done_, VK_TRUE, UINT64_MAX);
  if (waited != vk::Result::eSuccess) throw DeviceError("waiting for the window copy failed");
  gpu_.device().resetFences(*done_);
  if (presented) {
    presented->width = extent_.width;
    presented->height = extent_.height;
    presented->pixels.resize(image.pixels.size());
    swizzle_copy(presented->pixels.data(), static_cast<const uint8_t*>(readback_.mapped),
                 image.pixels.size(), bgra_);
  }
  const vk::SwapchainKHR chain = *swapchain_;
  const vk::Semaphore ready = *rendered_[index];
  // Out of date or suboptimal: vulkan.hpp throws on the first, returns the second.
  try {
    const vk::Result r = gpu_.queue().presentKHR({.waitSemaphoreCount = 1,
                                                  .pWaitSemaphores = &ready,
                                                  .swapchainCount = 1,
                                                  .pSwapchains = &chain,
                                                  .pImageIndices = &index});
    return r == vk::Result::eSuccess;
  } catch (const vk::OutOfDateKHRError&) {
    return false;
  }
}

}  // namespace oit::view
