#include "harness/memory.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace oit {
namespace {

// Refuses, naming the limit, an allocation larger than the device can make in one piece.
void check_allocation_size(const Gpu& gpu, vk::DeviceSize size, const std::string& purpose) {
  vk::PhysicalDeviceMaintenance3Properties m3 =
      gpu.physical()
          .getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceMaintenance3Properties>()
          .get<vk::PhysicalDeviceMaintenance3Properties>();
  if (size > m3.maxMemoryAllocationSize)
    throw DeviceError(fmt::format("{} needs {}, past the device's maxMemoryAllocationSize of {}",
                                  purpose, format_bytes(size),
                                  format_bytes(m3.maxMemoryAllocationSize)));
}

vk::raii::DeviceMemory allocate(const Gpu& gpu, const vk::MemoryRequirements& req,
                                vk::MemoryPropertyFlags props, const std::string& purpose,
                                bool device_address = false) {
  check_allocation_size(gpu, req.size, purpose);
  try {
    const vk::MemoryAllocateFlagsInfo flags{.flags = vk::MemoryAllocateFlagBits::eDeviceAddress};
    return vk::raii::DeviceMemory(gpu.device(),
                                  {.pNext = device_address ? &flags : nullptr,
                                   .allocationSize = req.size,
                                   .memoryTypeIndex = gpu.memory_type(req.memoryTypeBits, props)});
  } catch (const vk::OutOfDeviceMemoryError&) {
    throw DeviceError(
        fmt::format("out of device memory allocating {} for {}", format_bytes(req.size), purpose));
  }
}

}  // namespace

vk::DeviceSize MemoryReport::total() const {
  vk::DeviceSize sum = 0;
  for (const auto& [purpose, bytes] : items) sum += bytes;
  return sum;
}

std::string format_bytes(vk::DeviceSize b) {
  if (b >= (1ull << 30)) return fmt::format("{:.2f} GiB", double(b) / (1ull << 30));
  if (b >= (1ull << 20)) return fmt::format("{:.2f} MiB", double(b) / (1ull << 20));
  if (b >= (1ull << 10)) return fmt::format("{:.1f} KiB", double(b) / (1ull << 10));
  return fmt::format("{} B", b);
}

Buffer make_buffer(const Gpu& gpu, vk::DeviceSize size, vk::BufferUsageFlags usage,
                   std::string purpose, MemoryUse use) {
  size = std::max<vk::DeviceSize>(size, 16);  // Vulkan forbids empty buffers
  if ((usage & vk::BufferUsageFlagBits::eStorageBuffer) &&
      size > gpu.limits().maxStorageBufferRange)
    throw DeviceError(fmt::format("{} needs {}, past the device's maxStorageBufferRange of {}",
                                  purpose, format_bytes(size),
                                  format_bytes(gpu.limits().maxStorageBufferRange)));
  Buffer b;
  b.size = size;
  b.purpose = std::move(purpose);
  // Before the buffer is made: some drivers fail vkCreateBuffer itself on a size past the limit.
  check_allocation_size(gpu, size, b.purpose);
  try {
    b.buffer = vk::raii::Buffer(gpu.device(), {.size = size, .usage = usage});
  } catch (const vk::OutOfDeviceMemoryError&) {
    throw DeviceError(fmt::format("out of device memory creating a buffer of {} for {}",
                                  format_bytes(size), b.purpose));
  }
  const auto req = b.buffer.getMemoryRequirements();
  b.bytes = req.size;
  const vk::MemoryPropertyFlags props =
      use == MemoryUse::kDevice
          ? vk::MemoryPropertyFlagBits::eDeviceLocal
          : vk::MemoryPropertyFlagBits::eHostVisible | vk::MemoryPropertyFlagBits::eHostCoherent;
  const bool device_address = bool(usage & vk::BufferUsageFlagBits::eShaderDeviceAddress);
  if (device_address && !gpu.enabled(Feature::kBufferDeviceAddress))
    throw DeviceError(
        fmt::format("{} needs bufferDeviceAddress, which {} lacks", b.purpose, gpu.info().name));
  b.memory = allocate(gpu, req, props, b.purpose, device_address);
  b.buffer.bindMemory(*b.memory, 0);
  if (device_address) b.address = gpu.device().getBufferAddress({.buffer = *b.buffer});
  if (use != MemoryUse::kDevice) b.mapped = b.memory.mapMemory(0, VK_WHOLE_SIZE);
  return b;
}

Image make_image(const Gpu& gpu, vk::Format format, vk::Extent2D extent, vk::ImageUsageFlags usage,
                 std::string purpose, uint32_t array_layers, uint32_t samples) {
  const auto& limits = gpu.limits();
  if (extent.width == 0 || extent.height == 0 || extent.width > limits.maxImageDimension2D ||
      extent.height > limits.maxImageDimension2D)
    throw DeviceError(fmt::format("{} of {}x{} is outside the device's 1..{} pixels", purpose,
                                  extent.width, extent.height, limits.maxImageDimension2D));
  const uint32_t layers = std::max(array_layers, 1u);
  if (layers > limits.maxImageArrayLayers)
    throw DeviceError(fmt::format("{} of {} layers is outside the device's 1..{}", purpose, layers,
                                  limits.maxImageArrayLayers));
  Image img;
  img.layers = layers;
  img.samples = samples;
  img.format = format;
  img.extent = extent;
  img.purpose = std::move(purpose);
  const bool depth = format == vk::Format::eD32Sfloat || format == vk::Format::eD24UnormS8Uint ||
                     format == vk::Format::eD16Unorm;
  img.aspect = depth ? vk::ImageAspectFlagBits::eDepth : vk::ImageAspectFlagBits::eColor;
  img.image = vk::raii::Image(gpu.device(), {.imageType = vk::ImageType::e2D,
                                             .format = format,
                                             .extent = {extent.width, extent.height, 1},
                                             .mipLevels = 1,
                                             .arrayLayers = layers,
                                             .samples = vk::SampleCountFlagBits(samples),
                                             .tiling = vk::ImageTiling::eOptimal,
                                             .usage = usage,
                                             .initialLayout = vk::ImageLayout::eUndefined});
  const auto req = img.image.getMemoryRequirements();
  img.bytes = req.size;
  img.memory = allocate(gpu, req, vk::MemoryPropertyFlagBits::eDeviceLocal, img.purpose);
  img.image.bindMemory(*img.memory, 0);
  img.view = vk::raii::ImageView(
      gpu.device(),
      {.image = *img.image,
       .viewType = array_layers ? vk::ImageViewType::e2DArray : vk::ImageViewType::e2D,
       .format = format,
       .subresourceRange = {img.aspect, 0, 1, 0, layers}});
  return img;
}

Buffer MemoryLedger::buffer(vk::DeviceSize size, vk::BufferUsageFlags usage, std::string purpose,
                            MemoryUse use) {
  Buffer b = make_buffer(gpu_, size, usage, std::move(purpose), use);
  count(b.purpose, b.bytes);
  return b;
}

Image MemoryLedger::image(vk::Format format, vk::Extent2D extent, vk::ImageUsageFlags usage,
                          std::string purpose, uint32_t array_layers, uint32_t samples) {
  Image i = make_image(gpu_, format, extent, usage, std::move(purpose), array_layers, samples);
  count(i.purpose, i.bytes);
  return i;
}

void MemoryLedger::count(const std::string& purpose, vk::DeviceSize bytes) {
  for (auto& [p, b] : report_.items)
    if (p == purpose) {
      b = bytes;
      return;
    }
  report_.items.emplace_back(purpose, bytes);
}

Counters MemoryLedger::counters(vk::DeviceSize size) {
  using Usage = vk::BufferUsageFlagBits;
  return {.device = buffer(size, Usage::eStorageBuffer | Usage::eTransferDst | Usage::eTransferSrc,
                           "counters"),
          .host = buffer(size, Usage::eTransferDst, "counter readback", MemoryUse::kReadback)};
}

}  // namespace oit
