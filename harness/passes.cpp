#include "harness/passes.hpp"

#include "harness/sync.hpp"

namespace oit {

Descriptor opaque_depth(uint32_t binding, const FrameTargets& targets,
                        vk::ShaderStageFlags stages) {
  return sampled_image(binding, targets.depth, kSampledDepthLayout, *targets.nearest, stages);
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

void OpaquePass::record(FrameRecorder& frame) const {
  const FrameTargets& targets = frame.targets();
  frame.pass("opaque", [&](vk::CommandBuffer cmd) {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    // Old contents are discarded (UNDEFINED); the source stages cover the previous frame's last
    // use of each target (readback copy, fragment tests, shader reads).
    image_barrier(cmd, targets.color, vk::ImageLayout::eUndefined,
                  vk::ImageLayout::eColorAttachmentOptimal, Stage::eAllCommands, {},
                  Stage::eColorAttachmentOutput, Access::eColorAttachmentWrite);
    image_barrier(cmd, targets.depth, vk::ImageLayout::eUndefined,
                  vk::ImageLayout::eDepthAttachmentOptimal, Stage::eAllCommands, {},
                  Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
                  Access::eDepthStencilAttachmentWrite | Access::eDepthStencilAttachmentRead);
    const auto& bg = frame.scene().frame_data().background;
    const ColorTarget color{.image = &targets.color,
                            .load = vk::AttachmentLoadOp::eClear,
                            .clear = vk::ClearColorValue{std::array{bg.x, bg.y, bg.z, bg.w}}};
    begin_rendering(cmd, frame.extent().size(), {&color, 1},
                    DepthTarget{.image = &targets.depth,
                                .load = vk::AttachmentLoadOp::eClear,
                                .store = vk::AttachmentStoreOp::eStore});
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
    frame.scene().draw(cmd, *pipeline_.layout, false);
    cmd.endRendering();
  });
}

void run_frame(const Gpu& gpu, const SceneGpu& scene, const FrameTargets& targets,
               const OpaquePass& opaque, Extent extent,
               const std::function<void(FrameRecorder&)>& body) {
  PassTimer timer(gpu, 16);  // outlives the submission that writes it
  gpu.submit_and_wait([&](vk::CommandBuffer cmd) {
    FrameRecorder frame(gpu, scene, targets, extent, timer, cmd);
    frame.begin();
    opaque.record(frame);
    body(frame);
    frame.end_technique();
    frame.end();
  });
}

void copy_final_color(vk::CommandBuffer cmd, const FrameTargets& targets, const Buffer& dst) {
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  const bool resolved = targets.samples > 1;
  const Image& image = targets.final_color();
  image_barrier(
      cmd, image,
      resolved ? vk::ImageLayout::eTransferDstOptimal : vk::ImageLayout::eColorAttachmentOptimal,
      vk::ImageLayout::eTransferSrcOptimal,
      resolved ? Stage::eResolve : Stage::eColorAttachmentOutput,
      resolved ? Access::eTransferWrite : Access::eColorAttachmentWrite, Stage::eCopy,
      Access::eTransferRead);
  cmd.copyImageToBuffer(
      *image, vk::ImageLayout::eTransferSrcOptimal, *dst,
      vk::BufferImageCopy{.imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                          .imageExtent = {image.extent.width, image.extent.height, 1}});
  memory_barrier(cmd, Stage::eCopy, Access::eTransferWrite, Stage::eHost, Access::eHostRead);
}

}  // namespace oit
