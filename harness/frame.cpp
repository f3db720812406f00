#include "harness/frame.hpp"

#include <fmt/format.h>

#include <cstring>

#include "harness/sync.hpp"

namespace oit {

std::string Extent::str() const {
  return samples > 1 ? fmt::format("{}x{}x{}", width, height, samples)
                     : fmt::format("{}x{}", width, height);
}

namespace {

// Uploads through a host-visible staging buffer into device-local memory.
Buffer upload(const Gpu& gpu, const void* data, vk::DeviceSize size, vk::BufferUsageFlags usage,
              std::string purpose) {
  Buffer staging =
      make_buffer(gpu, size, vk::BufferUsageFlagBits::eTransferSrc, "staging", MemoryUse::kUpload);
  if (size) std::memcpy(staging.mapped, data, size);
  Buffer dst =
      make_buffer(gpu, size, usage | vk::BufferUsageFlagBits::eTransferDst, std::move(purpose));
  gpu.submit_and_wait([&](vk::CommandBuffer cmd) {
    cmd.copyBuffer(*staging, *dst, vk::BufferCopy{.size = std::max<vk::DeviceSize>(size, 16)});
    memory_barrier(cmd, vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite,
                   vk::PipelineStageFlagBits2::eAllCommands, vk::AccessFlagBits2::eMemoryRead);
  });
  return dst;
}

shaderio::mat4 to_shader(const Mat4& m) {
  shaderio::mat4 r;
  std::memcpy(r.m, m.m.data(), sizeof(r.m));
  return r;
}

}  // namespace

SceneGpu::SceneGpu(const Gpu& gpu, const Scene& scene, Extent extent)
    : frame_set_(gpu,
                 {binding(OIT_BINDING_FRAME_DATA, vk::DescriptorType::eUniformBuffer,
                          vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment |
                              vk::ShaderStageFlagBits::eCompute)}) {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  // Opaque draws first, then transparent ones in scene order (the submission order).
  for (bool transparent : {false, true})
    for (const Mesh& m : scene.meshes) {
      if (scene.is_transparent(m) != transparent) continue;
      const Material& mat = scene.materials[m.material];
      draws_.push_back({.first_index = uint32_t(indices.size()),
                        .index_count = uint32_t(m.indices.size()),
                        .vertex_offset = int32_t(vertices.size()),
                        .push = {.color = {mat.color.x, mat.color.y, mat.color.z,
                                           transparent ? mat.alpha : 1.0f},
                                 .space = {mat.center.x, mat.center.y, mat.center.z,
                                           transparent ? mat.inv_half_size : 0.0f},
                                 .variation = {mat.hue, mat.hue_turns, mat.alpha_swing, 0.0f}},
                        .transparent = transparent});
      vertices.insert(vertices.end(), m.vertices.begin(), m.vertices.end());
      indices.insert(indices.end(), m.indices.begin(), m.indices.end());
    }
  vertices_ = upload(gpu, vertices.data(), vertices.size() * sizeof(Vertex),
                     vk::BufferUsageFlagBits::eVertexBuffer, "scene vertices");
  indices_ = upload(gpu, indices.data(), indices.size() * sizeof(uint32_t),
                    vk::BufferUsageFlagBits::eIndexBuffer, "scene indices");

  const Vec3 l = scene.light.direction;
  data_.view_proj = to_shader(scene.camera.view_proj(float(extent.width) / float(extent.height)));
  data_.light_dir = {l.x, l.y, l.z, scene.light.ambient};
  data_.background = {scene.background.x, scene.background.y, scene.background.z,
                      scene.background.w};
  data_.extent = {extent.width, extent.height, extent.samples, uint32_t(extent.pixels())};
  frame_ =
      upload(gpu, &data_, sizeof(data_), vk::BufferUsageFlagBits::eUniformBuffer, "frame data");
  frame_set_.write(OIT_BINDING_FRAME_DATA, frame_);
}

void SceneGpu::draw(vk::CommandBuffer cmd, vk::PipelineLayout layout, bool transparent) const {
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, layout, OIT_SET_FRAME, frame_set(),
                         nullptr);
  cmd.bindVertexBuffers(0, *vertices_, vk::DeviceSize{0});
  cmd.bindIndexBuffer(*indices_, 0, vk::IndexType::eUint32);
  for (const Draw& d : draws_) {
    if (d.transparent != transparent) continue;
    cmd.pushConstants(layout, vk::ShaderStageFlagBits::eFragment, 0, sizeof(d.push), &d.push);
    cmd.drawIndexed(d.index_count, 1, d.first_index, d.vertex_offset, 0);
  }
}

size_t SceneGpu::draw_count(bool transparent) const {
  return std::count_if(draws_.begin(), draws_.end(),
                       [&](const Draw& d) { return d.transparent == transparent; });
}

MemoryReport SceneGpu::memory() const {
  MemoryReport r;
  r.add(vertices_);
  r.add(indices_);
  r.add(frame_);
  return r;
}

void check_samples(const Gpu& gpu, uint32_t samples) {
  if (samples != 1 && samples != 2 && samples != 4 && samples != 8)
    throw DeviceError(fmt::format("{} samples per pixel: oitbench takes 1, 2, 4 or 8", samples));
  if (samples == 1) return;
  const auto& l = gpu.limits();
  const auto bit = vk::SampleCountFlagBits(samples);
  if (!(l.framebufferColorSampleCounts & bit) || !(l.framebufferDepthSampleCounts & bit) ||
      !(l.sampledImageDepthSampleCounts & bit) || !(l.framebufferNoAttachmentsSampleCounts & bit))
    throw DeviceError(
        fmt::format("{} cannot render {} samples per pixel", gpu.info().name, samples));
  if (!l.standardSampleLocations)
    throw DeviceError(fmt::format("{} lacks the standard sample positions", gpu.info().name));
}

FrameTargets::FrameTargets(const Gpu& gpu, Extent extent) : samples(extent.samples) {
  check_samples(gpu, samples);
  using Usage = vk::ImageUsageFlagBits;
  // Storage on a multisampled image would need shaderStorageImageMultisample; nothing uses it.
  color = make_image(gpu, kColorFormat, extent.size(),
                     Usage::eColorAttachment | Usage::eTransferSrc | Usage::eSampled |
                         (samples == 1 ? Usage::eStorage : Usage{}),
                     samples == 1 ? "opaque color" : "multisampled color", 0, samples);
  depth =
      make_image(gpu, kDepthFormat, extent.size(), Usage::eDepthStencilAttachment | Usage::eSampled,
                 samples == 1 ? "opaque depth" : "multisampled depth", 0, samples);
  nearest = make_nearest_sampler(gpu);
  if (samples > 1)
    resolved =
        make_image(gpu, kColorFormat, extent.size(),
                   Usage::eTransferDst | Usage::eTransferSrc | Usage::eSampled, "resolved color");
}

MemoryReport FrameTargets::memory() const {
  MemoryReport r;
  r.add(color);
  r.add(depth);
  if (samples > 1) r.add(resolved);
  return r;
}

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
