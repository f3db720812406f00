// What a technique records its passes with: the frame context, the two common pass shapes,
// the opaque depth's layouts, and the opaque pass the harness records first.
//
// Contract with Technique::record: on entry `targets.color` holds the opaque image in
// COLOR_ATTACHMENT_OPTIMAL and `targets.depth` the opaque depth in DEPTH_ATTACHMENT_OPTIMAL, both
// visible to fragment tests, fragment shaders and color attachment access. On exit the
// technique's composite is in `targets.color`, still COLOR_ATTACHMENT_OPTIMAL, and depth is left
// in DEPTH_ATTACHMENT_OPTIMAL. With samples > 1 both are multisampled, and pipelines that render
// with them take samples = targets.samples; the harness resolves color afterwards.
#pragma once

#include <functional>
#include <vulkan/vulkan_raii.hpp>

#include "harness/gpu.hpp"
#include "harness/pass_timer.hpp"
#include "harness/pipeline.hpp"
#include "harness/scene_gpu.hpp"
#include "harness/targets.hpp"

namespace oit {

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
