#include "harness/pipeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "harness/targets.hpp"
#include "scenes/scene.hpp"
#include "shaders/common/interface.h"

namespace oit {

const std::map<std::string, std::span<const uint32_t>>& shader_table();  // generated

std::span<const uint32_t> shader_code(const std::string& name) {
  auto it = shader_table().find(name);
  if (it == shader_table().end())
    throw std::logic_error(fmt::format("no shader named '{}' was compiled", name));
  return it->second;
}

namespace {

vk::raii::ShaderModule make_module(const Gpu& gpu, const std::string& name) {
  const auto code = shader_code(name);
  return vk::raii::ShaderModule(gpu.device(),
                                {.codeSize = code.size_bytes(), .pCode = code.data()});
}

struct Specialization {
  std::vector<vk::SpecializationMapEntry> entries;
  std::vector<uint32_t> data;
  vk::SpecializationInfo info;
  explicit Specialization(const SpecConstants& constants) {
    for (const auto& [id, value] : constants) {
      entries.push_back({.constantID = id,
                         .offset = uint32_t(data.size() * sizeof(uint32_t)),
                         .size = sizeof(uint32_t)});
      data.push_back(value);
    }
    info = {.mapEntryCount = uint32_t(entries.size()),
            .pMapEntries = entries.data(),
            .dataSize = data.size() * sizeof(uint32_t),
            .pData = data.data()};
  }
};

}  // namespace

vk::PipelineColorBlendAttachmentState blend_over() {
  const auto all = vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG |
                   vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA;
  return {.blendEnable = VK_TRUE,
          .srcColorBlendFactor = vk::BlendFactor::eOne,
          .dstColorBlendFactor = vk::BlendFactor::eOneMinusSrcAlpha,
          .colorBlendOp = vk::BlendOp::eAdd,
          .srcAlphaBlendFactor = vk::BlendFactor::eOne,
          .dstAlphaBlendFactor = vk::BlendFactor::eOneMinusSrcAlpha,
          .alphaBlendOp = vk::BlendOp::eAdd,
          .colorWriteMask = all};
}

vk::PipelineColorBlendAttachmentState blend_none() {
  return {.blendEnable = VK_FALSE,
          .colorWriteMask = vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG |
                            vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA};
}

vk::PipelineColorBlendAttachmentState blend_op(vk::BlendOp op, vk::BlendFactor src,
                                               vk::BlendFactor dst) {
  vk::PipelineColorBlendAttachmentState b = blend_over();
  b.colorBlendOp = b.alphaBlendOp = op;
  b.srcColorBlendFactor = b.srcAlphaBlendFactor = src;
  b.dstColorBlendFactor = b.dstAlphaBlendFactor = dst;
  return b;
}

vk::PipelineColorBlendAttachmentState blend_sum() {
  return blend_op(vk::BlendOp::eAdd, vk::BlendFactor::eOne, vk::BlendFactor::eOne);
}

vk::PipelineColorBlendAttachmentState blend_revealage() {
  return blend_op(vk::BlendOp::eAdd, vk::BlendFactor::eZero, vk::BlendFactor::eOneMinusSrcColor);
}

ColorTarget cleared(const Image& image, float value) {
  return {.image = &image,
          .load = vk::AttachmentLoadOp::eClear,
          .clear = vk::ClearColorValue{std::array{value, value, value, value}}};
}

bool color_blendable(const Gpu& gpu, vk::Format format) {
  const auto features = gpu.physical().getFormatProperties(format).optimalTilingFeatures;
  return bool(features & vk::FormatFeatureFlagBits::eColorAttachmentBlend);
}

Pipeline make_graphics_pipeline(const Gpu& gpu, const GraphicsPipelineDesc& d) {
  if (d.blends.size() != d.color_formats.size())
    throw std::logic_error("one blend state per color attachment");
  Pipeline p;
  const vk::PushConstantRange push{.stageFlags = vk::ShaderStageFlagBits::eFragment,
                                   .offset = 0,
                                   .size = sizeof(shaderio::DrawPush)};
  p.layout =
      vk::raii::PipelineLayout(gpu.device(), {.setLayoutCount = uint32_t(d.set_layouts.size()),
                                              .pSetLayouts = d.set_layouts.data(),
                                              .pushConstantRangeCount = 1,
                                              .pPushConstantRanges = &push});

  const auto vs = make_module(gpu, d.vertex);
  const auto fs = make_module(gpu, d.fragment);
  const Specialization spec(d.fragment_constants), vertex_spec(d.vertex_constants);
  const vk::PipelineShaderStageCreateInfo stages[] = {
      {.stage = vk::ShaderStageFlagBits::eVertex,
       .module = *vs,
       .pName = "main",
       .pSpecializationInfo = d.vertex_constants.empty() ? nullptr : &vertex_spec.info},
      {.stage = vk::ShaderStageFlagBits::eFragment,
       .module = *fs,
       .pName = "main",
       .pSpecializationInfo = d.fragment_constants.empty() ? nullptr : &spec.info}};

  // Every vertex shader but the full-screen triangle reads scene vertices.
  const bool scene_geometry = d.vertex != "common/fullscreen.vert";
  const vk::VertexInputBindingDescription vertex_binding{
      .binding = 0, .stride = sizeof(Vertex), .inputRate = vk::VertexInputRate::eVertex};
  const vk::VertexInputAttributeDescription attributes[] = {{.location = 0,
                                                             .binding = 0,
                                                             .format = vk::Format::eR32G32B32Sfloat,
                                                             .offset = offsetof(Vertex, position)},
                                                            {.location = 1,
                                                             .binding = 0,
                                                             .format = vk::Format::eR32G32B32Sfloat,
                                                             .offset = offsetof(Vertex, normal)}};
  const vk::PipelineVertexInputStateCreateInfo vertex_input =
      scene_geometry
          ? vk::PipelineVertexInputStateCreateInfo{.vertexBindingDescriptionCount = 1,
                                                   .pVertexBindingDescriptions = &vertex_binding,
                                                   .vertexAttributeDescriptionCount = 2,
                                                   .pVertexAttributeDescriptions = attributes}
          : vk::PipelineVertexInputStateCreateInfo{};
  const vk::PipelineInputAssemblyStateCreateInfo assembly{.topology =
                                                              vk::PrimitiveTopology::eTriangleList};
  const vk::PipelineViewportStateCreateInfo viewport{.viewportCount = 1, .scissorCount = 1};
  const vk::PipelineRasterizationStateCreateInfo raster{
      .polygonMode = vk::PolygonMode::eFill,
      .cullMode = vk::CullModeFlagBits::eNone,
      .frontFace = vk::FrontFace::eCounterClockwise,
      .lineWidth = 1.0f};
  const vk::PipelineMultisampleStateCreateInfo multisample{.rasterizationSamples =
                                                               vk::SampleCountFlagBits(d.samples)};
  const vk::PipelineDepthStencilStateCreateInfo depth{.depthTestEnable = d.depth_test,
                                                      .depthWriteEnable = d.depth_write,
                                                      .depthCompareOp = d.depth_compare};
  const vk::PipelineColorBlendStateCreateInfo blend{
      .logicOpEnable = d.logic_op.has_value(),
      .logicOp = d.logic_op.value_or(vk::LogicOp::eCopy),
      .attachmentCount = uint32_t(d.blends.size()),
      .pAttachments = d.blends.data()};
  const vk::DynamicState dynamic_states[] = {vk::DynamicState::eViewport,
                                             vk::DynamicState::eScissor};
  const vk::PipelineDynamicStateCreateInfo dynamic{.dynamicStateCount = 2,
                                                   .pDynamicStates = dynamic_states};
  const vk::PipelineRenderingCreateInfo rendering{
      .colorAttachmentCount = uint32_t(d.color_formats.size()),
      .pColorAttachmentFormats = d.color_formats.data(),
      .depthAttachmentFormat = d.depth_format};
  p.pipeline = vk::raii::Pipeline(gpu.device(), nullptr,
                                  vk::GraphicsPipelineCreateInfo{.pNext = &rendering,
                                                                 .stageCount = 2,
                                                                 .pStages = stages,
                                                                 .pVertexInputState = &vertex_input,
                                                                 .pInputAssemblyState = &assembly,
                                                                 .pViewportState = &viewport,
                                                                 .pRasterizationState = &raster,
                                                                 .pMultisampleState = &multisample,
                                                                 .pDepthStencilState = &depth,
                                                                 .pColorBlendState = &blend,
                                                                 .pDynamicState = &dynamic,
                                                                 .layout = *p.layout});
  return p;
}

Pipeline make_composite_pipeline(const Gpu& gpu, const std::string& fragment,
                                 const std::vector<vk::DescriptorSetLayout>& set_layouts,
                                 const SpecConstants& constants) {
  return make_graphics_pipeline(gpu, {.vertex = "common/fullscreen.vert",
                                      .fragment = fragment,
                                      .set_layouts = set_layouts,
                                      .color_formats = {kColorFormat},
                                      .blends = {blend_over()},
                                      .fragment_constants = constants});
}

Pipeline make_compute_pipeline(const Gpu& gpu, const std::string& shader,
                               const std::vector<vk::DescriptorSetLayout>& set_layouts,
                               const SpecConstants& constants, uint32_t push_bytes) {
  Pipeline p;
  const vk::PushConstantRange push{
      .stageFlags = vk::ShaderStageFlagBits::eCompute, .offset = 0, .size = push_bytes};
  p.layout = vk::raii::PipelineLayout(gpu.device(), {.setLayoutCount = uint32_t(set_layouts.size()),
                                                     .pSetLayouts = set_layouts.data(),
                                                     .pushConstantRangeCount = push_bytes ? 1u : 0u,
                                                     .pPushConstantRanges = &push});
  const auto module = make_module(gpu, shader);
  const Specialization spec(constants);
  p.pipeline = vk::raii::Pipeline(
      gpu.device(), nullptr,
      vk::ComputePipelineCreateInfo{
          .stage = {.stage = vk::ShaderStageFlagBits::eCompute,
                    .module = *module,
                    .pName = "main",
                    .pSpecializationInfo = constants.empty() ? nullptr : &spec.info},
          .layout = *p.layout});
  return p;
}

vk::raii::Sampler make_nearest_sampler(const Gpu& gpu) {
  return vk::raii::Sampler(
      gpu.device(), vk::SamplerCreateInfo{.magFilter = vk::Filter::eNearest,
                                          .minFilter = vk::Filter::eNearest,
                                          .addressModeU = vk::SamplerAddressMode::eClampToEdge,
                                          .addressModeV = vk::SamplerAddressMode::eClampToEdge});
}

namespace {

Descriptor buffer_descriptor(uint32_t index, vk::DescriptorType type, const Buffer& buffer,
                             vk::ShaderStageFlags stages) {
  return {.binding = {.binding = index,
                      .descriptorType = type,
                      .descriptorCount = 1,
                      .stageFlags = stages},
          .buffers = {{.buffer = *buffer, .offset = 0, .range = VK_WHOLE_SIZE}}};
}

}  // namespace

Descriptor uniform_buffer(uint32_t index, const Buffer& buffer, vk::ShaderStageFlags stages) {
  return buffer_descriptor(index, vk::DescriptorType::eUniformBuffer, buffer, stages);
}

Descriptor storage_buffer(uint32_t index, const Buffer& buffer, vk::ShaderStageFlags stages) {
  return buffer_descriptor(index, vk::DescriptorType::eStorageBuffer, buffer, stages);
}

Descriptor storage_image(uint32_t index, const Image& image, vk::ShaderStageFlags stages) {
  return {.binding = {.binding = index,
                      .descriptorType = vk::DescriptorType::eStorageImage,
                      .descriptorCount = 1,
                      .stageFlags = stages},
          .images = {{.imageView = *image.view, .imageLayout = vk::ImageLayout::eGeneral}}};
}

Descriptor sampled_image(uint32_t index, const Image& image, vk::ImageLayout layout,
                         vk::Sampler sampler, vk::ShaderStageFlags stages) {
  const Image* one[] = {&image};
  return sampled_images(index, one, layout, sampler, stages);
}

Descriptor sampled_images(uint32_t index, std::span<const Image* const> images,
                          vk::ImageLayout layout, vk::Sampler sampler,
                          vk::ShaderStageFlags stages) {
  Descriptor d{.binding = {.binding = index,
                           .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                           .descriptorCount = uint32_t(images.size()),
                           .stageFlags = stages}};
  for (const Image* image : images)
    d.images.push_back({.sampler = sampler, .imageView = *image->view, .imageLayout = layout});
  return d;
}

DescriptorSet::DescriptorSet(const Gpu& gpu, const std::vector<Descriptor>& descriptors)
    : gpu_(&gpu) {
  for (const Descriptor& d : descriptors) bindings_.push_back(d.binding);
  layout_ = vk::raii::DescriptorSetLayout(
      gpu.device(), {.bindingCount = uint32_t(bindings_.size()), .pBindings = bindings_.data()});
  std::map<vk::DescriptorType, uint32_t> counts;
  for (const auto& b : bindings_) counts[b.descriptorType] += b.descriptorCount;
  std::vector<vk::DescriptorPoolSize> sizes;
  for (const auto& [type, n] : counts) sizes.push_back({.type = type, .descriptorCount = n});
  pool_ = vk::raii::DescriptorPool(gpu.device(),
                                   {.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                    .maxSets = 1,
                                    .poolSizeCount = uint32_t(sizes.size()),
                                    .pPoolSizes = sizes.data()});
  const vk::DescriptorSetLayout layout = *layout_;
  set_ = std::move(
      vk::raii::DescriptorSets(
          gpu.device(), {.descriptorPool = *pool_, .descriptorSetCount = 1, .pSetLayouts = &layout})
          .front());
  update(descriptors);
}

void DescriptorSet::update(const std::vector<Descriptor>& descriptors) const {
  std::vector<vk::WriteDescriptorSet> writes;
  for (const Descriptor& d : descriptors) {
    const auto same = [&](const vk::DescriptorSetLayoutBinding& b) {
      return b.binding == d.binding.binding && b.descriptorType == d.binding.descriptorType &&
             b.descriptorCount == d.binding.descriptorCount;
    };
    if (std::find_if(bindings_.begin(), bindings_.end(), same) == bindings_.end() ||
        d.buffers.size() + d.images.size() != d.binding.descriptorCount)
      throw std::logic_error(fmt::format("descriptor set has no binding {} of that type and count",
                                         d.binding.binding));
    writes.push_back({.dstSet = *set_,
                      .dstBinding = d.binding.binding,
                      .descriptorCount = d.binding.descriptorCount,
                      .descriptorType = d.binding.descriptorType,
                      .pImageInfo = d.images.empty() ? nullptr : d.images.data(),
                      .pBufferInfo = d.buffers.empty() ? nullptr : d.buffers.data()});
  }
  gpu_->device().updateDescriptorSets(writes, nullptr);
}

void begin_rendering(vk::CommandBuffer cmd, vk::Extent2D extent,
                     std::span<const ColorTarget> colors, std::optional<DepthTarget> depth) {
  std::vector<vk::RenderingAttachmentInfo> color_infos;
  for (const ColorTarget& c : colors)
    color_infos.push_back({.imageView = *c.image->view,
                           .imageLayout = vk::ImageLayout::eColorAttachmentOptimal,
                           .loadOp = c.load,
                           .storeOp = vk::AttachmentStoreOp::eStore,
                           .clearValue = vk::ClearValue(c.clear)});
  vk::RenderingAttachmentInfo depth_info;
  if (depth)
    depth_info = {.imageView = *depth->image->view,
                  .imageLayout = depth->layout,
                  .loadOp = depth->load,
                  .storeOp = depth->store,
                  .clearValue = vk::ClearValue(vk::ClearDepthStencilValue{depth->clear, 0})};
  cmd.beginRendering({.renderArea = {{0, 0}, extent},
                      .layerCount = 1,
                      .colorAttachmentCount = uint32_t(color_infos.size()),
                      .pColorAttachments = color_infos.data(),
                      .pDepthAttachment = depth ? &depth_info : nullptr});
  cmd.setViewport(0, vk::Viewport{0, 0, float(extent.width), float(extent.height), 0, 1});
  cmd.setScissor(0, vk::Rect2D{{0, 0}, extent});
}

}  // namespace oit
