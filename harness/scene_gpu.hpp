// A scene on the GPU for one frame size: the frame description (Extent), the draw list, the
// geometry buffers and the set-0 frame data.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "harness/gpu.hpp"
#include "harness/memory.hpp"
#include "harness/pipeline.hpp"
#include "scenes/scene.hpp"
#include "shaders/common/interface.h"

namespace oit {

// The frame description: size and samples per pixel (1, 2, 4 or 8 where the device has them).
struct Extent {
  uint32_t width = 1024, height = 768, samples = 1;
  vk::Extent2D size() const { return {width, height}; }
  uint64_t pixels() const { return uint64_t(width) * height; }
  std::string str() const;  // "1024x768", or "1024x768x4" with samples
  friend auto operator<=>(const Extent&, const Extent&) = default;
};

struct Draw {
  uint32_t first_index = 0, index_count = 0;
  int32_t vertex_offset = 0;
  shaderio::DrawPush push{};
  bool transparent = false;
};

// A scene uploaded for one extent: geometry, the draw list, and the set-0 frame data.
class SceneGpu {
 public:
  SceneGpu(const Gpu& gpu, const Scene& scene, Extent extent);
  // Uploads the geometry and draw list again, for the same scene in another draw order
  // (Scene::shuffle_draw_order): untimed, between frames, with no frame in flight.
  void upload_geometry(const Gpu& gpu, const Scene& scene);
  // Writes another camera into the frame data, in place (the descriptor set stays).
  void set_camera(const Gpu& gpu, const Camera& camera, Extent extent);
  // Binds geometry and set 0 on `layout`, then issues the opaque or the transparent draws.
  void draw(vk::CommandBuffer cmd, vk::PipelineLayout layout, bool transparent) const;
  vk::DescriptorSetLayout frame_layout() const { return frame_set_->layout(); }
  vk::DescriptorSet frame_set() const { return frame_set_->set(); }
  const shaderio::FrameData& frame_data() const { return data_; }
  MemoryReport memory() const;
  size_t draw_count(bool transparent) const;
  uint32_t samples() const { return data_.extent.z; }

 private:
  Buffer vertices_, indices_, frame_;
  std::optional<DescriptorSet> frame_set_;  // made once frame_ holds the frame data
  std::vector<Draw> draws_;
  shaderio::FrameData data_{};
};

}  // namespace oit
