// What every technique renders into: the scene on the GPU, the shared opaque color and depth
// targets, and the context a technique records its passes with.
//
// Contract with Technique::record: on entry `targets.color` holds the opaque image in
// COLOR_ATTACHMENT_OPTIMAL and `targets.depth` the opaque depth in DEPTH_ATTACHMENT_OPTIMAL, both
// visible to fragment tests, fragment shaders and color attachment access. On exit the
// technique's composite is in `targets.color`, still COLOR_ATTACHMENT_OPTIMAL, and depth is left
// in DEPTH_ATTACHMENT_OPTIMAL. With samples > 1 both are multisampled, and pipelines that render
// with them take samples = targets.samples; the harness resolves color afterwards.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "harness/gpu.hpp"
#include "harness/memory.hpp"
#include "harness/pass_timer.hpp"
#include "harness/pipeline.hpp"
#include "scenes/scene.hpp"
#include "shaders/common/interface.h"

namespace oit {

inline constexpr vk::Format kColorFormat = vk::Format::eR8G8B8A8Unorm;
inline constexpr vk::Format kDepthFormat = vk::Format::eD32Sfloat;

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
  // Binds geometry and set 0 on `layout`, then issues the opaque or the transparent draws.
  void draw(vk::CommandBuffer cmd, vk::PipelineLayout layout, bool transparent) const;
  vk::DescriptorSetLayout frame_layout() const { return frame_set_.layout(); }
  vk::DescriptorSet frame_set() const { return frame_set_.set(); }
  const shaderio::FrameData& frame_data() const { return data_; }
  MemoryReport memory() const;
  size_t draw_count(bool transparent) const;
  uint32_t samples() const { return data_.extent.z; }

 private:
  Buffer vertices_, indices_, frame_;
  DescriptorSet frame_set_;
  std::vector<Draw> draws_;
  shaderio::FrameData data_{};
};

// With samples > 1, color and depth are multisampled (the opaque pass renders them, techniques
// composite into color per sample or per pixel) and the harness resolves color into `resolved`
// after the technique: the final image.
struct FrameTargets {
  FrameTargets(const Gpu& gpu, Extent extent);
  uint32_t samples = 1;
  Image color;                         // opaque color, then the composite
  Image depth;                         // opaque depth, read-only for transparent passes
  Image resolved;                      // samples > 1: the resolved color
  vk::raii::Sampler nearest{nullptr};  // for passes that read these targets texel by texel
  const Image& final_color() const { return samples > 1 ? resolved : color; }
  MemoryReport memory() const;
};

// Throws DeviceError unless the device renders and samples color and depth at this count with
// the standard sample positions (which shaders/common/msaa.glsl and the CPU reference assume).
void check_samples(const Gpu& gpu, uint32_t samples);

struct FrameContext {
  vk::CommandBuffer cmd;
  const Gpu& gpu;
  const SceneGpu& scene;
  const FrameTargets& targets;
  Extent extent;
  // Submits what the frame recorded so far, waits for it, and goes on recording into the same
  // `cmd`: for frames whose CPU decides midway (depth peeling: another pass?). The harness times
  // the round trip as the frame's "readback wait" part. Empty where a frame cannot wait.
  std::function<void()> wait_for_gpu = {};
};

// The two pass shapes most techniques record (inside their own timer scopes):
// a capture pass draws the transparent geometry with `pipeline`, depth-tested against the opaque
// depth, with no color attachments; a composite pass draws one full-screen triangle blending
// onto the opaque color. `technique_set` is bound as set 1.
void record_capture_pass(const FrameContext& ctx, const Pipeline& pipeline,
                         vk::DescriptorSet technique_set);

// The opaque depth read as a texture, by passes that test it in the shader (peeling; every
// capture at samples > 1), in this layout; and back to the attachment layout record() ends with.
inline constexpr vk::ImageLayout kSampledDepthLayout = vk::ImageLayout::eDepthReadOnlyOptimal;
void opaque_depth_to_sampled(vk::CommandBuffer cmd, const FrameTargets& targets);
// Writes the opaque depth, read that way, into `binding` (a sampler2D or sampler2DMS) of `set`.
void write_opaque_depth(const DescriptorSet& set, uint32_t binding, const FrameTargets& targets);
void opaque_depth_to_attachment(vk::CommandBuffer cmd, const FrameTargets& targets);
void record_composite_pass(const FrameContext& ctx, const Pipeline& pipeline,
                           vk::DescriptorSet technique_set);

// The opaque pass shared by every technique: clears to the background, draws opaque geometry
// with depth writes, and leaves the targets as the record contract above says.
class OpaquePass {
 public:
  OpaquePass(const Gpu& gpu, const SceneGpu& scene);
  void record(const FrameContext& ctx, PassTimer& timer) const;

 private:
  Pipeline pipeline_;
};

}  // namespace oit
