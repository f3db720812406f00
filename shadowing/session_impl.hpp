// The shadowing session's state, shared by its recording (session.cpp) and its read-backs and
// summaries (session_results.cpp). Private to shadowing/.
#pragma once

#include <array>
#include <cstring>
#include <optional>
#include <vector>

#include "harness/frame_recorder.hpp"
#include "harness/passes.hpp"
#include "harness/pipeline.hpp"
#include "harness/sync.hpp"
#include "harness/targets.hpp"
#include "shadowing/session.hpp"

namespace oit::shadow_detail {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;
using Usage = vk::BufferUsageFlagBits;
using ImageUsage = vk::ImageUsageFlagBits;
constexpr vk::Format kPositionFormat = vk::Format::eR32G32B32A32Sfloat;  // position, normal
constexpr vk::Format kAlbedoFormat = vk::Format::eR8G8B8A8Unorm;
constexpr auto kShaderRead = vk::ImageLayout::eShaderReadOnlyOptimal;
constexpr auto kPixelReaders = Stage::eComputeShader | Stage::eFragmentShader;

shaderio::mat4 to_shader(const Mat4& m);
// An orthographic projection from the light that holds the whole scene: x, y across the light's
// footprint, depth from the side nearest the light. `area` gets the footprint's area.
Mat4 light_projection(const Bounds& b, Vec3 towards_light, float& area);
// Cell entries the build will ask for: the padded boxes' cells, counted on the CPU to size the
// pool (the GPU's own count is what results report).
uint64_t cell_overlaps(const std::vector<shaderio::vec4>& corners, const shaderio::ShadowParams& p);
// Host-visible copies of a device buffer or image, outside any frame: measurement, not part of
// the workload, so not in its ledger. Images are left as they were (shader-readable).
// `bytes`: the first that many (0: all).
std::vector<uint8_t> read_bytes(const Gpu& gpu, const Buffer& src, vk::DeviceSize bytes = 0);
std::vector<uint8_t> read_image_bytes(const Gpu& gpu, const Image& image, size_t texel_bytes);
template <class T>
std::vector<T> as_vector(const std::vector<uint8_t>& bytes) {
  std::vector<T> out(bytes.size() / sizeof(T));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

}  // namespace oit::shadow_detail

namespace oit {
using namespace shadow_detail;

struct ShadowSession::Impl {
  const Gpu& gpu;
  ShadowScene scene;
  Knobs knobs;
  Extent extent;
  int animate_degrees;
  SceneGpu scene_gpu;
  FrameTargets targets;
  MemoryLedger memory;
  PassTimer timer;
  shaderio::ShadowParams params{};
  Image g_position, g_normal, g_albedo, r_position, r_normal, r_albedo, r_depth;
  Buffer params_buffer, triangles, heads, nodes, indirect, blocked, masks, readback;
  Counters counters;
  std::optional<DescriptorSet> set;  // made in allocate(), once its resources exist
  Pipeline gbuffer, rsm, build, gather, rays, composite;
  vk::raii::CommandBuffer cmd;
  shaderio::ShadowCounters last{};
  uint64_t rendered = 0;  // frames so far; views and captures need one
  ImageRGBA8 image;       // the last frame read back

  Impl(const Gpu& g, ShadowScene s, const Knobs& k, Extent e, int animate)
      : gpu(g),
        scene(std::move(s)),
        knobs(resolve_knobs(kShadowWorkload, shadow_knobs(), k)),
        extent(e),
        animate_degrees(animate),
        scene_gpu(g, scene.scene, e),
        targets(g, e),
        memory(g),
        timer(g),
        cmd(g.allocate_command_buffer()) {
    allocate();
  }

  static constexpr vk::ShaderStageFlags kAll = vk::ShaderStageFlagBits::eVertex |
                                               vk::ShaderStageFlagBits::eFragment |
                                               vk::ShaderStageFlagBits::eCompute;

  void allocate();
  void upload_triangles();
  void record_composite(vk::CommandBuffer c);
  ImageRGBA8 part(uint32_t view);
  ShadowFrame render(bool read_back);
  ListStats walk_lists();
};

}  // namespace oit
