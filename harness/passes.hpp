// The opaque pass the harness records first in every frame, the opaque depth read as a texture,
// and frames of their own for what is measured before a technique's first frame.
#pragma once

#include <functional>
#include <vulkan/vulkan_raii.hpp>

#include "harness/frame_recorder.hpp"
#include "harness/gpu.hpp"
#include "harness/pipeline.hpp"
#include "harness/scene_gpu.hpp"
#include "harness/targets.hpp"

namespace oit {

// The opaque depth read as a texture, by passes that test it in the shader (OpaqueDepth::kSampled;
// every capture at samples > 1), is in this layout.
inline constexpr vk::ImageLayout kSampledDepthLayout = vk::ImageLayout::eDepthReadOnlyOptimal;
// The opaque depth, read that way, as `binding` (a sampler2D or sampler2DMS).
Descriptor opaque_depth(uint32_t binding, const FrameTargets& targets, vk::ShaderStageFlags stages);

// The opaque pass shared by every technique: clears to the background, draws opaque geometry
// with depth writes, and leaves the targets as the frame contract says (frame_recorder.hpp).
class OpaquePass {
 public:
  OpaquePass(const Gpu& gpu, const SceneGpu& scene);
  void record(FrameRecorder& frame) const;

 private:
  Pipeline pipeline_;
};

// After a frame: copies its final color (resolved, when multisampled) into the host-visible
// `dst` (4 bytes a pixel), visible to the host once the frame's fence signals. The image is
// left in TRANSFER_SRC_OPTIMAL; the next frame's opaque pass discards it.
void copy_final_color(vk::CommandBuffer cmd, const FrameTargets& targets, const Buffer& dst);

// An untimed frame of its own: the opaque pass, then body's passes, submitted and waited for.
void run_frame(const Gpu& gpu, const SceneGpu& scene, const FrameTargets& targets,
               const OpaquePass& opaque, Extent extent,
               const std::function<void(FrameRecorder&)>& body);

}  // namespace oit
