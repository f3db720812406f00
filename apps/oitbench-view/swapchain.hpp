// The viewer's window surface: a swapchain that shows the harness's images as they are (a
// UNORM format, no color conversion), with the panel drawn over them, and can read back the
// image it is about to present.
#pragma once

#include <functional>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "harness/gpu.hpp"
#include "harness/image.hpp"
#include "harness/memory.hpp"

namespace oit::view {

class Swapchain {
 public:
  // `size`: the window's framebuffer size, used where the surface leaves the extent to us.
  Swapchain(const Gpu& gpu, vk::Extent2D size);
  ~Swapchain();
  vk::Extent2D extent() const { return extent_; }
  vk::Format format() const { return format_; }
  uint32_t image_count() const { return uint32_t(images_.size()); }
  // Draws over a swapchain image the frame was copied into (TRANSFER_DST_OPTIMAL), leaving it
  // COLOR_ATTACHMENT_OPTIMAL: the viewer's panel.
  using Overdraw = std::function<void(vk::CommandBuffer, vk::Image, vk::Extent2D)>;
  // Copies `image` (of extent()) into the next swapchain image, draws `over` it where given,
  // and presents it; with `presented`, also reads that swapchain image back first (the panel
  // included). False: out of date, recreate.
  bool present(const ImageRGBA8& image, ImageRGBA8* presented, const Overdraw& over = {});

 private:
  const Gpu& gpu_;
  vk::Format format_ = vk::Format::eUndefined;
  bool bgra_ = false;
  vk::Extent2D extent_;
  vk::raii::SwapchainKHR swapchain_{nullptr};
  std::vector<vk::Image> images_;
  std::vector<vk::raii::Semaphore> rendered_;  // one per image: present may still hold the last
  vk::raii::Semaphore acquired_{nullptr};
  vk::raii::Fence done_{nullptr};
  vk::raii::CommandBuffer cmd_{nullptr};
  Buffer upload_, readback_;
};

}  // namespace oit::view
