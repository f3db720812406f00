// Buffers and images that account every byte they hold, by purpose. A technique creates its
// resources through the MemoryLedger the harness gives it, which counts each one: nothing is
// allocated behind the harness's back, and nothing is listed by hand.
#pragma once

#include <cstring>
#include <string>
#include <utility>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "harness/gpu.hpp"

namespace oit {

struct MemoryReport {
  std::vector<std::pair<std::string, vk::DeviceSize>> items;  // purpose, bytes allocated
  vk::DeviceSize total() const;
  template <class Resource>
  void add(const Resource& r) {
    items.emplace_back(r.purpose, r.bytes);
  }
};

struct Buffer {
  vk::raii::Buffer buffer{nullptr};
  vk::raii::DeviceMemory memory{nullptr};
  vk::DeviceSize size = 0;   // bytes asked for
  vk::DeviceSize bytes = 0;  // bytes allocated (the memory requirement)
  std::string purpose;
  void* mapped = nullptr;         // host-visible buffers stay mapped
  vk::DeviceAddress address = 0;  // for buffers made with eShaderDeviceAddress
  vk::Buffer operator*() const { return *buffer; }
};

struct Image {
  vk::raii::Image image{nullptr};
  vk::raii::DeviceMemory memory{nullptr};
  vk::raii::ImageView view{nullptr};
  vk::Format format = vk::Format::eUndefined;
  vk::Extent2D extent;
  vk::ImageAspectFlags aspect;
  uint32_t layers = 1;  // array layers, all in its one view
  uint32_t samples = 1;
  vk::DeviceSize bytes = 0;
  std::string purpose;
  vk::Image operator*() const { return *image; }
};

enum class MemoryUse { kDevice, kReadback, kUpload };

// Throws DeviceError naming the limit when a storage buffer would exceed maxStorageBufferRange
// or an allocation maxMemoryAllocationSize. With eShaderDeviceAddress in `usage` the buffer gets
// a device address, and, when it is not also a storage buffer, only the allocation limit holds.
Buffer make_buffer(const Gpu& gpu, vk::DeviceSize size, vk::BufferUsageFlags usage,
                   std::string purpose, MemoryUse use = MemoryUse::kDevice);
// array_layers: 0 for a plain 2D image, else a 2D array image (and view) of that many layers.
Image make_image(const Gpu& gpu, vk::Format format, vk::Extent2D extent, vk::ImageUsageFlags usage,
                 std::string purpose, uint32_t array_layers = 0, uint32_t samples = 1);

std::string format_bytes(vk::DeviceSize bytes);

// The harness's allocator for one technique. Every buffer and image, readbacks included, is made
// here and counted by purpose; making one again under a purpose already counted (a pool grown
// after a frame) replaces its count, as the new resource replaces the old.
// A technique's counters: the storage buffer its shaders add to (cleared and copied by
// transfers) and the host-visible copy collect() reads after a frame (FrameRecorder::read_back).
struct Counters {
  Buffer device, host;
  template <class T>
  T read() const;
};

class MemoryLedger {
 public:
  explicit MemoryLedger(const Gpu& gpu) : gpu_(gpu) {}
  Buffer buffer(vk::DeviceSize size, vk::BufferUsageFlags usage, std::string purpose,
                MemoryUse use = MemoryUse::kDevice);
  Image image(vk::Format format, vk::Extent2D extent, vk::ImageUsageFlags usage,
              std::string purpose, uint32_t array_layers = 0, uint32_t samples = 1);
  // Counted as "counters" and "counter readback".
  Counters counters(vk::DeviceSize size);
  const MemoryReport& report() const { return report_; }

 private:
  void count(const std::string& purpose, vk::DeviceSize bytes);
  const Gpu& gpu_;
  MemoryReport report_;
};

// The contents of a mapped (readback) buffer as a T, e.g. a technique's counters after a frame.
template <class T>
T read_mapped(const Buffer& buffer) {
  T value;
  std::memcpy(&value, buffer.mapped, sizeof(T));
  return value;
}

template <class T>
T Counters::read() const {
  return read_mapped<T>(host);
}

}  // namespace oit
