#include "harness/passes.hpp"

#include "harness/sync.hpp"

namespace oit {

void opaque_depth_to_sampled(vk::CommandBuffer cmd, const FrameTargets& targets) {
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  // Read-only depth may still be tested as an attachment (depth peeling's count pass).
  image_barrier(cmd, targets.depth, vk::ImageLayout::eDepthAttachmentOptimal, kSampledDepthLayout,
                Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
                Access::eDepthStencilAttachmentWrite,
                Stage::eFragmentShader | Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
                Access::eShaderSampledRead | Access::eDepthStencilAttachmentRead);
}

void write_opaque_depth(const DescriptorSet& set, uint32_t binding, const FrameTargets& targets) {
  set.write(binding, targets.depth, kSampledDepthLayout, *targets.nearest);
}

void opaque_depth_to_attachment(vk::CommandBuffer cmd, const FrameTargets& targets) {
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  image_barrier(cmd, targets.depth, kSampledDepthLayout, vk::ImageLayout::eDepthAttachmentOptimal,
                Stage::eFragmentShader | Stage::eEarlyFragmentTests | Stage::eLateFragmentTests, {},
                Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
                Access::eDepthStencilAttachmentRead | Access::eDepthStencilAttachmentWrite);
}

void record_capture_pass(const FrameContext& ctx, const Pipeline& pipeline,
                         vk::DescriptorSet technique_set) {
  const bool multisampled = ctx.targets.samples > 1;
  // Multisampled: no depth attachment; the shader tests each sample against the opaque depth
  // itself (common/msaa.glsl), reading it as a texture.
  if (multisampled) opaque_depth_to_sampled(ctx.cmd, ctx.targets);
  begin_rendering(
      ctx.cmd, ctx.extent.size(), {},
      multisampled ? std::nullopt : std::optional(DepthTarget{.image = &ctx.targets.depth}));
  ctx.cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline);
  ctx.cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *pipeline.layout, OIT_SET_TECHNIQUE,
                             technique_set, nullptr);
  ctx.scene.draw(ctx.cmd, *pipeline.layout, true);
  ctx.cmd.endRendering();
  if (multisampled) opaque_depth_to_attachment(ctx.cmd, ctx.targets);
}

void record_composite_pass(const FrameContext& ctx, const Pipeline& pipeline,
                           vk::DescriptorSet technique_set) {
  const ColorTarget color{.image = &ctx.targets.color};
  begin_rendering(ctx.cmd, ctx.extent.size(), {&color, 1}, std::nullopt);
  ctx.cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline);
  ctx.cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *pipeline.layout, OIT_SET_FRAME,
                             {ctx.scene.frame_set(), technique_set}, nullptr);
  ctx.cmd.draw(3, 1, 0, 0);
  ctx.cmd.endRendering();
}

OpaquePass::OpaquePass(const Gpu& gpu, const SceneGpu& scene)
    : pipeline_(make_graphics_pipeline(gpu, {.fragment = "harness/opaque.frag",
                                             .set_layouts = {scene.frame_layout()},
                                             .color_formats = {kColorFormat},
                                             .blends = {blend_none()},
                                             .depth_format = kDepthFormat,
                                             .depth_test = true,
                                             .depth_write = true,
                                             .samples = scene.samples()})) {}

void OpaquePass::record(const FrameContext& ctx, PassTimer& timer) const {
  const vk::CommandBuffer cmd = ctx.cmd;
  // Old contents are discarded (UNDEFINED); the source stages cover the previous frame's last
  // use of each target (readback copy, fragment tests, shader reads).
  image_barrier(cmd, ctx.targets.color, vk::ImageLayout::eUndefined,
                vk::ImageLayout::eColorAttachmentOptimal, vk::PipelineStageFlagBits2::eAllCommands,
                {}, vk::PipelineStageFlagBits2::eColorAttachmentOutput,
                vk::AccessFlagBits2::eColorAttachmentWrite);
  image_barrier(cmd, ctx.targets.depth, vk::ImageLayout::eUndefined,
                vk::ImageLayout::eDepthAttachmentOptimal, vk::PipelineStageFlagBits2::eAllCommands,
                {},
                vk::PipelineStageFlagBits2::eEarlyFragmentTests |
                    vk::PipelineStageFlagBits2::eLateFragmentTests,
                vk::AccessFlagBits2::eDepthStencilAttachmentWrite |
                    vk::AccessFlagBits2::eDepthStencilAttachmentRead);
  {
    auto scope = timer.scope(cmd, "opaque");
    const auto& bg = ctx.scene.frame_data().background;
    const ColorTarget color{.image = &ctx.targets.color,
                            .load = vk::AttachmentLoadOp::eClear,
                            .clear = vk::ClearColorValue{std::array{bg.x, bg.y, bg.z, bg.w}}};
    begin_rendering(cmd, ctx.extent.size(), {&color, 1},
                    DepthTarget{.image = &ctx.targets.depth,
                                .load = vk::AttachmentLoadOp::eClear,
                                .store = vk::AttachmentStoreOp::eStore});
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
    ctx.scene.draw(cmd, *pipeline_.layout, false);
    cmd.endRendering();
  }
  memory_barrier(
      cmd,
      vk::PipelineStageFlagBits2::eColorAttachmentOutput |
          vk::PipelineStageFlagBits2::eEarlyFragmentTests |
          vk::PipelineStageFlagBits2::eLateFragmentTests,
      vk::AccessFlagBits2::eColorAttachmentWrite |
          vk::AccessFlagBits2::eDepthStencilAttachmentWrite,
      vk::PipelineStageFlagBits2::eColorAttachmentOutput |
          vk::PipelineStageFlagBits2::eEarlyFragmentTests |
          vk::PipelineStageFlagBits2::eLateFragmentTests |
          vk::PipelineStageFlagBits2::eFragmentShader | vk::PipelineStageFlagBits2::eComputeShader,
      vk::AccessFlagBits2::eColorAttachmentRead | vk::AccessFlagBits2::eColorAttachmentWrite |
          vk::AccessFlagBits2::eDepthStencilAttachmentRead |
          vk::AccessFlagBits2::eShaderSampledRead | vk::AccessFlagBits2::eShaderStorageRead);
}

}  // namespace oit
