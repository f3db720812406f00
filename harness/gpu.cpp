#include "harness/gpu.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <iostream>
#include <stdexcept>

namespace oit {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL on_validation_message(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* log = static_cast<ValidationLog*>(user);
  std::string text = fmt::format(
      "[{}] {}", severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning",
      data->pMessage ? data->pMessage : "");
  log->count++;
  if (!log->quiet) std::cerr << "validation: " << text << "\n";
  std::lock_guard lock(log->mutex);
  log->messages.push_back(std::move(text));
  return VK_FALSE;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

int type_rank(vk::PhysicalDeviceType t) {
  switch (t) {
    case vk::PhysicalDeviceType::eDiscreteGpu:
      return 0;
    case vk::PhysicalDeviceType::eIntegratedGpu:
      return 1;
    case vk::PhysicalDeviceType::eVirtualGpu:
      return 2;
    case vk::PhysicalDeviceType::eCpu:
      return 3;
    default:
      return 4;
  }
}

std::string type_name(vk::PhysicalDeviceType t) {
  switch (t) {
    case vk::PhysicalDeviceType::eDiscreteGpu:
      return "discrete";
    case vk::PhysicalDeviceType::eIntegratedGpu:
      return "integrated";
    case vk::PhysicalDeviceType::eVirtualGpu:
      return "virtual";
    case vk::PhysicalDeviceType::eCpu:
      return "cpu";
    default:
      return "other";
  }
}

std::string version_string(uint32_t v) {
  return fmt::format("{}.{}.{}", VK_API_VERSION_MAJOR(v), VK_API_VERSION_MINOR(v),
                     VK_API_VERSION_PATCH(v));
}

// The features every pass relies on; a device without one is refused by name.
std::vector<const char*> missing_features(const vk::raii::PhysicalDevice& pd) {
  std::vector<const char*> missing;
  if (pd.getProperties().apiVersion < VK_API_VERSION_1_3) missing.push_back("Vulkan 1.3");
  auto chain = pd.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan13Features>();
  const auto& f10 = chain.get<vk::PhysicalDeviceFeatures2>().features;
  const auto& f13 = chain.get<vk::PhysicalDeviceVulkan13Features>();
  if (!f10.fragmentStoresAndAtomics) missing.push_back("fragmentStoresAndAtomics");
  if (!f13.dynamicRendering) missing.push_back("dynamicRendering");
  if (!f13.synchronization2) missing.push_back("synchronization2");
  if (!f13.maintenance4) missing.push_back("maintenance4");
  if (!pd.getProperties().limits.timestampComputeAndGraphics)
    missing.push_back("timestampComputeAndGraphics");
  return missing;
}

}  // namespace

Gpu::Gpu(const GpuOptions& options) {
  const vk::ApplicationInfo app{.pApplicationName = "oitbench",
                                .applicationVersion = 1,
                                .pEngineName = "oitbench",
                                .apiVersion = VK_API_VERSION_1_3};
  std::vector<const char*> layers, extensions;
  const vk::ValidationFeatureEnableEXT enables[] = {
      vk::ValidationFeatureEnableEXT::eSynchronizationValidation};
  const vk::ValidationFeaturesEXT features{.enabledValidationFeatureCount = 1,
                                           .pEnabledValidationFeatures = enables};
  vk::DebugUtilsMessengerCreateInfoEXT messenger_info;
  if (options.validation) {
    const auto available = context_.enumerateInstanceLayerProperties();
    if (std::none_of(available.begin(), available.end(), [](const vk::LayerProperties& l) {
          return std::string_view(l.layerName) == kValidationLayer;
        }))
      throw DeviceError(fmt::format(
          "validation requested but {} is not installed (Debian: vulkan-validationlayers)",
          kValidationLayer));
    log_ = std::make_unique<ValidationLog>();
    log_->quiet = options.quiet;
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    messenger_info = {.pNext = &features,
                      .messageSeverity = vk::DebugUtilsMessageSeverityFlagBitsEXT::eWarning |
                                         vk::DebugUtilsMessageSeverityFlagBitsEXT::eError,
                      .messageType = vk::DebugUtilsMessageTypeFlagBitsEXT::eGeneral |
                                     vk::DebugUtilsMessageTypeFlagBitsEXT::eValidation |
                                     vk::DebugUtilsMessageTypeFlagBitsEXT::ePerformance,
                      .pfnUserCallback = on_validation_message,
                      .pUserData = log_.get()};
  }
  for (const std::string& e : options.instance_extensions) extensions.push_back(e.c_str());
  instance_ = vk::raii::Instance(
      context_, vk::InstanceCreateInfo{.pNext = options.validation ? &messenger_info : nullptr,
                                       .pApplicationInfo = &app,
                                       .enabledLayerCount = uint32_t(layers.size()),
                                       .ppEnabledLayerNames = layers.data(),
                                       .enabledExtensionCount = uint32_t(extensions.size()),
                                       .ppEnabledExtensionNames = extensions.data()});
  if (options.validation) {
    messenger_info.pNext = nullptr;
    messenger_ = vk::raii::DebugUtilsMessengerEXT(instance_, messenger_info);
  }

  if (options.make_surface)
    surface_ = vk::raii::SurfaceKHR(instance_, options.make_surface(*instance_));

  // Pick: by name when asked, else the best-ranked device type that has every needed feature.
  vk::raii::PhysicalDevices devices(instance_);
  if (devices.empty()) throw DeviceError("no Vulkan device found (Debian: mesa-vulkan-drivers)");
  std::vector<size_t> order(devices.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return type_rank(devices[a].getProperties().deviceType) <
           type_rank(devices[b].getProperties().deviceType);
  });
  std::string names, refusals;
  std::optional<size_t> chosen;
  for (size_t i : order) {
    const std::string name = devices[i].getProperties().deviceName.data();
    names += (names.empty() ? "" : ", ") + name;
    if (!options.device.empty() && lower(name).find(lower(options.device)) == std::string::npos)
      continue;
    const auto missing = missing_features(devices[i]);
    if (!missing.empty()) {
      refusals += fmt::format("; {} lacks {}", name, fmt::join(missing, ", "));
      continue;
    }
    chosen = i;
    break;
  }
  if (!chosen) {
    if (refusals.empty())
      throw DeviceError(
          fmt::format("no Vulkan device matches '{}' (devices: {})", options.device, names));
    throw DeviceError(fmt::format("no usable Vulkan device{}", refusals));
  }
  physical_ = std::move(devices[*chosen]);

  auto props =
      physical_.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceSubgroupProperties,
                               vk::PhysicalDeviceDriverProperties>();
  properties_ = props.get<vk::PhysicalDeviceProperties2>().properties;
  subgroup_ = props.get<vk::PhysicalDeviceSubgroupProperties>();
  const auto& driver = props.get<vk::PhysicalDeviceDriverProperties>();
  memory_ = physical_.getMemoryProperties();
  info_ = {.name = properties_.deviceName.data(),
           .type = type_name(properties_.deviceType),
           .driver = fmt::format("{} {}", driver.driverName.data(), driver.driverInfo.data()),
           .api_version = version_string(properties_.apiVersion),
           .vendor_id = properties_.vendorID,
           .device_id = properties_.deviceID};

  const auto families = physical_.getQueueFamilyProperties();
  const auto wanted = vk::QueueFlagBits::eGraphics | vk::QueueFlagBits::eCompute;
  auto family =
      std::find_if(families.begin(), families.end(), [&](const vk::QueueFamilyProperties& q) {
        return (q.queueFlags & wanted) == wanted && q.timestampValidBits > 0;
      });
  if (family == families.end())
    throw DeviceError(fmt::format("{} has no graphics+compute queue with timestamps", info_.name));
  queue_family_ = uint32_t(family - families.begin());
  if (*surface_ && !physical_.getSurfaceSupportKHR(queue_family_, *surface_))
    throw DeviceError(
        fmt::format("{} cannot present to this window from its graphics queue", info_.name));
  timestamp_valid_bits_ = family->timestampValidBits;

  // Enable what every pass needs, and the optional features asked for that the device has.
  const auto available = physical_.enumerateDeviceExtensionProperties();
  const auto has_extension = [&](const char* name) {
    return std::any_of(available.begin(), available.end(), [&](const vk::ExtensionProperties& e) {
      return std::string_view(e.extensionName.data()) == name;
    });
  };
  const bool interlock_extension = has_extension(VK_EXT_FRAGMENT_SHADER_INTERLOCK_EXTENSION_NAME);
  using InterlockFeatures = vk::PhysicalDeviceFragmentShaderInterlockFeaturesEXT;
  const auto supported =
      physical_.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features,
                             vk::PhysicalDeviceVulkan13Features>();
  const auto& s10 = supported.get<vk::PhysicalDeviceFeatures2>().features;
  const auto& s12 = supported.get<vk::PhysicalDeviceVulkan12Features>();
  const auto& s13 = supported.get<vk::PhysicalDeviceVulkan13Features>();
  vk::StructureChain<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features,
                     vk::PhysicalDeviceVulkan13Features, InterlockFeatures>
      enable;
  auto& e10 = enable.get<vk::PhysicalDeviceFeatures2>().features;
  auto& e12 = enable.get<vk::PhysicalDeviceVulkan12Features>();
  e10.fragmentStoresAndAtomics = VK_TRUE;
  enable.get<vk::PhysicalDeviceVulkan13Features>().dynamicRendering = VK_TRUE;
  enable.get<vk::PhysicalDeviceVulkan13Features>().synchronization2 = VK_TRUE;
  // glslang emits LocalSizeId for SPIR-V 1.6 compute shaders, which needs maintenance4.
  enable.get<vk::PhysicalDeviceVulkan13Features>().maintenance4 = s13.maintenance4;
  const bool pixel_interlock =  // asked only of a device that has the extension
      interlock_extension &&
      physical_.getFeatures2<vk::PhysicalDeviceFeatures2, InterlockFeatures>()
          .get<InterlockFeatures>()
          .fragmentShaderPixelInterlock;
  // Turns a feature on where the device has it; says whether it did.
  const auto take = [](VkBool32& feature, bool supported) {
    feature = supported;
    return supported;
  };
  auto& interlock = enable.get<InterlockFeatures>().fragmentShaderPixelInterlock;
  for (const Feature f : options.features) {
    bool on = false;
    switch (f) {  // a Vulkan feature bit per Feature: the one place they meet
      case Feature::kPixelInterlock:
        on = take(interlock, pixel_interlock);
        break;
      case Feature::kBufferInt64Atomics:
        on = take(e12.shaderBufferInt64Atomics, s12.shaderBufferInt64Atomics && s10.shaderInt64);
        e10.shaderInt64 = on;
        break;
      case Feature::kBufferDeviceAddress:
        on = take(e12.bufferDeviceAddress, s12.bufferDeviceAddress);
        break;
      case Feature::kIndependentBlend:
        on = take(e10.independentBlend, s10.independentBlend);
        break;
      case Feature::kLogicOp:
        on = take(e10.logicOp, s10.logicOp);
        break;
      case Feature::kSampleRateShading:
        on = take(e10.sampleRateShading, s10.sampleRateShading);
        break;
      case Feature::kOcclusionQueryPrecise:
        on = take(e10.occlusionQueryPrecise, s10.occlusionQueryPrecise);
        break;
    }
    if (on) enabled_ |= 1u << unsigned(f);
  }
  if (!enabled(Feature::kPixelInterlock)) enable.unlink<InterlockFeatures>();
  std::vector<const char*> device_extensions;
  if (*surface_) device_extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  if (enabled(Feature::kPixelInterlock))
    device_extensions.push_back(VK_EXT_FRAGMENT_SHADER_INTERLOCK_EXTENSION_NAME);

  const float priority = 1.0f;
  const vk::DeviceQueueCreateInfo queue_info{
      .queueFamilyIndex = queue_family_, .queueCount = 1, .pQueuePriorities = &priority};
  device_ = vk::raii::Device(
      physical_, vk::DeviceCreateInfo{.pNext = &enable.get<vk::PhysicalDeviceFeatures2>(),
                                      .queueCreateInfoCount = 1,
                                      .pQueueCreateInfos = &queue_info,
                                      .enabledExtensionCount = uint32_t(device_extensions.size()),
                                      .ppEnabledExtensionNames = device_extensions.data()});
  queue_ = device_.getQueue(queue_family_, 0);
  pool_ =
      vk::raii::CommandPool(device_, {.flags = vk::CommandPoolCreateFlagBits::eResetCommandBuffer,
                                      .queueFamilyIndex = queue_family_});
  fence_ = vk::raii::Fence(device_, vk::FenceCreateInfo{});
}

Gpu::~Gpu() {
  if (*device_) device_.waitIdle();
}

std::vector<std::string> Gpu::validation_log() const {
  if (!log_) return {};
  std::lock_guard lock(log_->mutex);
  return log_->messages;
}

uint32_t Gpu::memory_type(uint32_t allowed, vk::MemoryPropertyFlags wanted) const {
  for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((allowed & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & wanted) == wanted)
      return i;
  throw DeviceError(
      fmt::format("{} has no memory type with {}", info_.name, vk::to_string(wanted)));
}

vk::raii::CommandBuffer Gpu::allocate_command_buffer() const {
  auto buffers = vk::raii::CommandBuffers(
      device_,
      {.commandPool = *pool_, .level = vk::CommandBufferLevel::ePrimary, .commandBufferCount = 1});
  return std::move(buffers.front());
}

void Gpu::submit_and_wait(vk::CommandBuffer cmd) const {
  const vk::CommandBufferSubmitInfo cmd_info{.commandBuffer = cmd};
  queue_.submit2(vk::SubmitInfo2{.commandBufferInfoCount = 1, .pCommandBufferInfos = &cmd_info},
                 *fence_);
  const vk::Result r = device_.waitForFences(*fence_, VK_TRUE, UINT64_MAX);
  if (r != vk::Result::eSuccess)
    throw DeviceError(fmt::format("waiting for the GPU failed: {}", vk::to_string(r)));
  device_.resetFences(*fence_);
}

void Gpu::submit_and_wait(const std::function<void(vk::CommandBuffer)>& record) const {
  vk::raii::CommandBuffer cmd = allocate_command_buffer();
  cmd.begin({.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
  record(*cmd);
  cmd.end();
  submit_and_wait(*cmd);
}

void Gpu::check_validation() const {
  if (const uint32_t n = validation_messages())
    throw std::runtime_error(
        fmt::format("{} validation message{} (printed above)", n, n == 1 ? "" : "s"));
}

}  // namespace oit
