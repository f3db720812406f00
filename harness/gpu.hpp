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

// Device features beyond those every pass relies on. A Gpu enables one where its options ask
// for it and the device has it; the apps and tests ask for those the registered techniques
// need (technique_features()), so each is named once, in a technique's registration.
enum class Feature {
  kPixelInterlock,         // VK_EXT_fragment_shader_interlock, fragmentShaderPixelInterlock
  kBufferInt64Atomics,     // shaderBufferInt64Atomics (and shaderInt64)
  kBufferDeviceAddress,    // bufferDeviceAddress
  kIndependentBlend,       // independentBlend
  kLogicOp,                // logicOp
  kSampleRateShading,      // sampleRateShading
  kOcclusionQueryPrecise,  // occlusionQueryPrecise
};

struct GpuOptions {
  std::string device;       // substring of the device name; empty: discrete GPU, else any
  bool validation = false;  // VK_LAYER_KHRONOS_validation with synchronization validation
  bool quiet = false;       // do not print validation messages to stderr
  // Presentation (the viewer): more instance extensions (the window system's), and a function
  // that makes a surface on the new instance. The device picked must present to it, and gets
  // VK_KHR_swapchain.
  std::vector<std::string> instance_extensions;
  std::function<VkSurfaceKHR(VkInstance)> make_surface;
  std::vector<Feature> features;  // to enable where the device has them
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
  // Whether `feature` was asked for (GpuOptions::features) and the device has it.
  bool enabled(Feature feature) const { return (enabled_ >> unsigned(feature)) & 1u; }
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
  uint32_t enabled_ = 0;  // bit per Feature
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
