// Pipelines from the embedded SPIR-V, and descriptor sets, with the defaults every OIT pass
// shares: scene vertex layout, dynamic viewport, no culling (transparent surfaces are two-sided).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "harness/gpu.hpp"
#include "harness/memory.hpp"

namespace oit {

// SPIR-V compiled at build time, by "<folder>/<name>.<stage>" under shaders/.
std::span<const uint32_t> shader_code(const std::string& name);

using SpecConstants = std::vector<std::pair<uint32_t, uint32_t>>;  // constant_id, value

// Blend states for the one blend equation of oitbench: premultiplied-alpha "over".
vk::PipelineColorBlendAttachmentState blend_over();
vk::PipelineColorBlendAttachmentState blend_none();
// One operation and factor pair for color and alpha alike, e.g. MAX (ONE, ONE) for min-max depth.
vk::PipelineColorBlendAttachmentState blend_op(vk::BlendOp op, vk::BlendFactor src,
                                               vk::BlendFactor dst);
// The order-independent sums of the blended methods: dst + src, and dst * (1 - src) (a
// revealage: the product of every fragment's 1 - alpha, written as src).
vk::PipelineColorBlendAttachmentState blend_sum();
vk::PipelineColorBlendAttachmentState blend_revealage();
// Whether the device blends into this format as an optimally tiled color attachment.
bool color_blendable(const Gpu& gpu, vk::Format format);

struct GraphicsPipelineDesc {
  std::string vertex =
      "common/scene.vert";  // scene geometry (or another reading it); "common/fullscreen.vert"
  std::string fragment;
  std::vector<vk::DescriptorSetLayout> set_layouts;  // set 0 is the harness's frame set
  std::vector<vk::Format> color_formats;
  std::vector<vk::PipelineColorBlendAttachmentState> blends;  // one per color format
  vk::Format depth_format = vk::Format::eUndefined;
  bool depth_test = false;
  bool depth_write = false;
  vk::CompareOp depth_compare = vk::CompareOp::eLess;
  SpecConstants fragment_constants;
  SpecConstants vertex_constants;       // fullscreen.vert: its depth (float bits) at id 0
  std::optional<vk::LogicOp> logic_op;  // for every attachment; needs the logicOp feature
  uint32_t samples = 1;                 // rasterization samples: the frame's, for its targets
};

struct Pipeline {
  vk::raii::PipelineLayout layout{nullptr};
  vk::raii::Pipeline pipeline{nullptr};
  vk::Pipeline operator*() const { return *pipeline; }
};

Pipeline make_graphics_pipeline(const Gpu& gpu, const GraphicsPipelineDesc& desc);
// A full-screen pass blended over the frame's color (premultiplied "over", no depth): the last
// pass of most techniques, compositing what the earlier ones gathered.
Pipeline make_composite_pipeline(const Gpu& gpu, const std::string& fragment,
                                 const std::vector<vk::DescriptorSetLayout>& set_layouts,
                                 const SpecConstants& constants = {});
Pipeline make_compute_pipeline(const Gpu& gpu, const std::string& shader,
                               const std::vector<vk::DescriptorSetLayout>& set_layouts,
                               const SpecConstants& constants = {}, uint32_t push_bytes = 0);

// The layout a technique's images are sampled in, once a pass has written them (the frame
// recorder leaves every color target there).
inline constexpr vk::ImageLayout kShaderReadLayout = vk::ImageLayout::eShaderReadOnlyOptimal;

// One binding of a descriptor set and what it holds, said together (the binding index is
// written once). Made by the functions below; an array binding holds several images.
struct Descriptor {
  vk::DescriptorSetLayoutBinding binding;
  std::vector<vk::DescriptorBufferInfo> buffers;  // a buffer binding's one buffer
  std::vector<vk::DescriptorImageInfo> images;    // an image binding's images, element by element
};
Descriptor uniform_buffer(uint32_t index, const Buffer& buffer, vk::ShaderStageFlags stages);
Descriptor storage_buffer(uint32_t index, const Buffer& buffer, vk::ShaderStageFlags stages);
// Read and written texel by texel (image2D, uimage2D, ...), in the GENERAL layout.
Descriptor storage_image(uint32_t index, const Image& image, vk::ShaderStageFlags stages);
// Sampled (sampler2D and the like) in `layout`; several images: an array (sampler2D name[n]).
Descriptor sampled_image(uint32_t index, const Image& image, vk::ImageLayout layout,
                         vk::Sampler sampler, vk::ShaderStageFlags stages);
Descriptor sampled_images(uint32_t index, std::span<const Image* const> images,
                          vk::ImageLayout layout, vk::Sampler sampler, vk::ShaderStageFlags stages);

// One descriptor set with its own layout and pool, every binding written from its description.
class DescriptorSet {
 public:
  DescriptorSet(const Gpu& gpu, const std::vector<Descriptor>& descriptors);
  vk::DescriptorSetLayout layout() const { return *layout_; }
  vk::DescriptorSet set() const { return *set_; }
  // Points bindings at other resources (a pool that grew); each must be one of the set's, alike.
  void update(const std::vector<Descriptor>& descriptors) const;

 private:
  const Gpu* gpu_;
  std::vector<vk::DescriptorSetLayoutBinding> bindings_;
  vk::raii::DescriptorSetLayout layout_{nullptr};
  vk::raii::DescriptorPool pool_{nullptr};
  vk::raii::DescriptorSet set_{nullptr};
};

// Nearest filtering, clamped: for passes that read other passes' targets texel by texel.
vk::raii::Sampler make_nearest_sampler(const Gpu& gpu);

// Dynamic rendering over the given attachments, with viewport and scissor set to the extent.
struct ColorTarget {
  const Image* image;
  vk::AttachmentLoadOp load = vk::AttachmentLoadOp::eLoad;
  vk::ClearColorValue clear{};
};
// A color target cleared to `value` in every channel when rendering begins.
ColorTarget cleared(const Image& image, float value = 0.0f);
struct DepthTarget {
  const Image* image;
  vk::ImageLayout layout = vk::ImageLayout::eDepthAttachmentOptimal;
  vk::AttachmentLoadOp load = vk::AttachmentLoadOp::eLoad;
  // NONE: transparent passes only test against the opaque depth, so they neither write it nor
  // make synchronization see a store.
  vk::AttachmentStoreOp store = vk::AttachmentStoreOp::eNone;
  float clear = 1.0f;
};
void begin_rendering(vk::CommandBuffer cmd, vk::Extent2D extent,
                     std::span<const ColorTarget> colors, std::optional<DepthTarget> depth);

}  // namespace oit
