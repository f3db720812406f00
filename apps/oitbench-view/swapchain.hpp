// The viewer's window surface: a swapchain that shows the harness's images as they are (a
// UNORM format, no color conversion), and can read back the image it is about to present.
#pragma once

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
  // Copies `image` (of extent()) into the next swapchain image and presents it; with
  // `presented`, also reads that swapchain image back first. False: out of date, recreate.
  bool present(const ImageRGBA8& image, ImageRGBA8* presented);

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
