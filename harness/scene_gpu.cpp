#include "harness/scene_gpu.hpp"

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

SceneGpu::SceneGpu(const Gpu& gpu, const Scene& scene, Extent extent) {
  upload_geometry(gpu, scene);

  const Vec3 l = scene.light.direction;
  data_.view_proj = to_shader(scene.camera.view_proj(float(extent.width) / float(extent.height)));
  data_.light_dir = {l.x, l.y, l.z, scene.light.ambient};
  data_.background = {scene.background.x, scene.background.y, scene.background.z,
                      scene.background.w};
  data_.extent = {extent.width, extent.height, extent.samples, uint32_t(extent.pixels())};
  frame_ =
      upload(gpu, &data_, sizeof(data_), vk::BufferUsageFlagBits::eUniformBuffer, "frame data");
  frame_set_.emplace(gpu, std::vector{uniform_buffer(OIT_BINDING_FRAME_DATA, frame_,
                                                     vk::ShaderStageFlagBits::eVertex |
                                                         vk::ShaderStageFlagBits::eFragment |
                                                         vk::ShaderStageFlagBits::eCompute)});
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

void SceneGpu::upload_geometry(const Gpu& gpu, const Scene& scene) {
  draws_.clear();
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
}

void SceneGpu::set_camera(const Gpu& gpu, const Camera& camera, Extent extent) {
  data_.view_proj = to_shader(camera.view_proj(float(extent.width) / float(extent.height)));
  gpu.submit_and_wait([&](vk::CommandBuffer cmd) {
    cmd.updateBuffer(*frame_, 0, sizeof(data_), &data_);
    memory_barrier(cmd, vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite,
                   vk::PipelineStageFlagBits2::eAllCommands, vk::AccessFlagBits2::eUniformRead);
  });
}

}  // namespace oit
