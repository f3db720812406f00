// Headless Vulkan 1.3 context: instance (with validation when asked), the chosen physical
// device, one graphics+compute queue, and the device limits techniques size themselves by.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

namespace oit {

struct GpuOptions {
  std::string device;       // substring of the device name; empty: discrete GPU, else any
  bool validation = false;  // VK_LAYER_KHRONOS_validation with synchronization validation
  bool quiet = false;       // do not print validation messages to stderr
  // Presentation (the viewer): more instance extensions (the window system's), and a function
  // that makes a surface on the new instance. The device picked must present to it, and gets
  // VK_KHR_swapchain.
  std::vector<std::string> instance_extensions;
  std::function<VkSurfaceKHR(VkInstance)> make_surface;
};

struct DeviceInfo {
  std::string name;
  std::string type;    // "discrete", "integrated", "cpu", ...
  std::string driver;  // driver name and info
  std::string api_version;
  uint32_t vendor_id = 0, device_id = 0;
};

// Collects every validation message; tests fail when any arrived.
struct ValidationLog {
  std::atomic<uint32_t> count{0};
  std::mutex mutex;
  std::vector<std::string> messages;
  bool quiet = false;
};

class Gpu {
 public:
  explicit Gpu(const GpuOptions& options = {});
  Gpu(const Gpu&) = delete;
  Gpu& operator=(const Gpu&) = delete;
  ~Gpu();

  const vk::raii::Instance& instance() const { return instance_; }
  const vk::raii::Device& device() const { return device_; }
  const vk::raii::PhysicalDevice& physical() const { return physical_; }
  const vk::raii::Queue& queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  const vk::PhysicalDeviceLimits& limits() const { return properties_.limits; }
  const vk::PhysicalDeviceSubgroupProperties& subgroup() const { return subgroup_; }
  uint32_t timestamp_valid_bits() const { return timestamp_valid_bits_; }
  bool buffer_device_address() const { return buffer_device_address_; }
  // Optional features techniques check for (enabled where the device has them).
  bool buffer_int64_atomics() const { return buffer_int64_atomics_; }  // 64-bit storage atomics
  bool pixel_interlock() const { return pixel_interlock_; }  // VK_EXT_fragment_shader_interlock
  const DeviceInfo& info() const { return info_; }
  const vk::raii::SurfaceKHR& surface() const { return surface_; }  // null when headless
  bool validation_enabled() const { return log_ != nullptr; }
  // Messages so far (0 when validation is off).
  uint32_t validation_messages() const { return log_ ? log_->count.load() : 0; }
  // Throws std::runtime_error when the validation layers reported anything (each message was
  // printed as it came): a run with --validate fails on any message.
  void check_validation() const;
  std::vector<std::string> validation_log() const;

  // Index of a memory type with the given properties among the allowed bits; throws if none.
  uint32_t memory_type(uint32_t allowed_bits, vk::MemoryPropertyFlags properties) const;
  // Records commands into a fresh command buffer, submits, and waits.
  void submit_and_wait(const std::function<void(vk::CommandBuffer)>& record) const;
  vk::raii::CommandBuffer allocate_command_buffer() const;
  void submit_and_wait(vk::CommandBuffer cmd) const;

 private:
  std::unique_ptr<ValidationLog> log_;
  vk::raii::Context context_;
  vk::raii::Instance instance_{nullptr};
  vk::raii::DebugUtilsMessengerEXT messenger_{nullptr};
  vk::raii::SurfaceKHR surface_{nullptr};
  vk::raii::PhysicalDevice physical_{nullptr};
  vk::raii::Device device_{nullptr};
  vk::raii::Queue queue_{nullptr};
  vk::raii::CommandPool pool_{nullptr};
  vk::raii::Fence fence_{nullptr};
  uint32_t queue_family_ = 0;
  uint32_t timestamp_valid_bits_ = 0;
  bool buffer_device_address_ = false;
  bool buffer_int64_atomics_ = false;
  bool pixel_interlock_ = false;
  vk::PhysicalDeviceProperties properties_;
  vk::PhysicalDeviceSubgroupProperties subgroup_;
  vk::PhysicalDeviceMemoryProperties memory_;
  DeviceInfo info_;
};

// Thrown when the device cannot run something (missing feature, size past a limit): a clear,
// expected failure, reported as data by the benchmark runner.
struct DeviceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace oit
