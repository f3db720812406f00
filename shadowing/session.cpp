// The shadowing frame on the GPU: resources through the ledger, six passes through the frame
// recorder (which times them and stamps between them), counters read back after each frame.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>

#include "shadowing/session_impl.hpp"

namespace oit {

void ShadowSession::Impl::allocate() {
  if (extent.samples != 1)
    throw std::invalid_argument(
        "shadow: one sample per pixel only (the G-buffer is not "
        "multisampled)");
  const Scene& s = scene.scene;
  // The grid: cubic cells, `grid` of them along the longest side of the blockers' box.
  const Vec3 size = scene.grid.hi - scene.grid.lo;
  const float longest = std::fmax(size.x, std::fmax(size.y, size.z));
  // A margin on every side, so no blocker face lies on the grid's boundary.
  const float margin = 0.00005f * longest;
  const float cell = (longest + 2 * margin) / float(knobs.at("grid"));
  const Vec3 lo = scene.grid.lo - Vec3{margin, margin, margin};
  uint32_t dims[3];
  for (int a = 0; a < 3; ++a)
    dims[a] = std::max(1u, uint32_t(std::ceil(((&size.x)[a] + 2 * margin) / cell)));
  const Vec3 hi = lo + Vec3{float(dims[0]), float(dims[1]), float(dims[2])} * cell;
  float area = 0;
  const Bounds room = s.bounds();
  const float room_size = length(room.hi - room.lo);
  params.light_view_proj = to_shader(light_projection(room, s.light.direction, area));
  const uint32_t samples = uint32_t(knobs.at("samples")), r = uint32_t(knobs.at("rsm"));
  // Direct shadows: a surface within two RSM texels (of its footprint) of the nearest one to
  // the light is lit, so sloped surfaces do not shadow themselves between texel centers.
  const float bias = 2.0f * std::sqrt(area) / float(r);
  params.eye = {s.camera.eye.x, s.camera.eye.y, s.camera.eye.z, bias};
  const Vec3 l = normalize(s.light.direction);
  params.light = {l.x, l.y, l.z, s.light.ambient};
  params.grid_lo = {lo.x, lo.y, lo.z, cell};
  params.grid_hi = {hi.x, hi.y, hi.z, 1.0f / cell};
  params.grid_dims = {dims[0], dims[1], dims[2], dims[0] * dims[1] * dims[2]};
  // The least distance of a bounce: a tenth of the room, or the nearest samples' light (and
  // their noise) would swamp the rest.
  params.indirect = {area / (std::numbers::pi_v<float> * float(samples)),
                     (0.1f * room_size) * (0.1f * room_size),
                     knobs.at("ray") == 100 ? 3e38f : float(knobs.at("ray")) / 100.0f * room_size,
                     1e-4f * room_size};
  const std::vector<shaderio::vec4> corners = blocker_corners(scene);
  const uint64_t asked_k = uint64_t(knobs.at("nodes"));
  // Animated: the most the blockers need turned by any eighth of a half turn (turned boxes
  // overlap more cells).
  uint64_t overlaps = cell_overlaps(corners, params);
  for (int k = 1; animate_degrees && k < 8; ++k) {
    ShadowScene turned = scene;
    turn_blockers(turned, float(k) * std::numbers::pi_v<float> / 8);
    overlaps = std::max(overlaps, cell_overlaps(blocker_corners(turned), params));
  }
  const uint64_t capacity = asked_k ? asked_k * 1000 : overlaps * 5 / 4 + 1024;
  if (capacity > 0xFFFFFFFEull)
    throw DeviceError(fmt::format("shadow: {} grid nodes are past 32-bit indices", capacity));
  params.counts = {uint32_t(corners.size() / 3), uint32_t(capacity), samples, r};
  params.view = {shaderio::kShadowViewFinal, extent.width, extent.height, 0};

  const auto attachment =
      ImageUsage::eColorAttachment | ImageUsage::eSampled | ImageUsage::eTransferSrc;
  g_position = memory.image(kPositionFormat, extent.size(), attachment, "g-buffer position");
  g_normal = memory.image(kPositionFormat, extent.size(), attachment, "g-buffer normal");
  g_albedo = memory.image(kAlbedoFormat, extent.size(), attachment, "g-buffer albedo");
  r_position = memory.image(kPositionFormat, {r, r}, attachment, "rsm position");
  r_normal = memory.image(kPositionFormat, {r, r}, attachment, "rsm normal");
  r_albedo = memory.image(kAlbedoFormat, {r, r}, attachment, "rsm albedo");
  r_depth = memory.image(kDepthFormat, {r, r}, ImageUsage::eDepthStencilAttachment, "rsm depth");
  const auto storage = Usage::eStorageBuffer | Usage::eTransferDst | Usage::eTransferSrc;
  params_buffer =
      memory.buffer(sizeof(params), Usage::eUniformBuffer | Usage::eTransferDst, "parameters");
  triangles = memory.buffer(std::max<size_t>(corners.size(), 3) * sizeof(shaderio::vec4), storage,
                            "blocker triangles");
  heads = memory.buffer(uint64_t(params.grid_dims.w) * 4, storage, "grid heads");
  nodes = memory.buffer(capacity * sizeof(shaderio::GridNode), storage, "grid nodes");
  indirect = memory.buffer(extent.pixels() * 16, storage, "indirect light");
  blocked = memory.buffer(extent.pixels() * 16, storage, "blocked light");
  masks = memory.buffer(extent.pixels() * 4, storage, "ray masks");
  counters = memory.counters(sizeof(shaderio::ShadowCounters));
  readback = memory.buffer(extent.pixels() * 4, Usage::eTransferDst, "image readback",
                           MemoryUse::kReadback);
  upload_triangles();
  gpu.submit_and_wait([&](vk::CommandBuffer c) {
    update_uniform(c, params_buffer, &params, sizeof(params), Stage::eAllCommands);
  });

  const Image* g[3] = {&g_position, &g_normal, &g_albedo};
  const Image* rs[3] = {&r_position, &r_normal, &r_albedo};
  set.emplace(
      gpu, std::vector{
               uniform_buffer(OIT_BINDING_SHADOW_PARAMS, params_buffer, kAll),
               storage_buffer(OIT_BINDING_SHADOW_COUNTERS, counters.device, kAll),
               storage_buffer(OIT_BINDING_SHADOW_TRIANGLES, triangles, kAll),
               storage_buffer(OIT_BINDING_SHADOW_HEADS, heads, kAll),
               storage_buffer(OIT_BINDING_SHADOW_NODES, nodes, kAll),
               sampled_images(OIT_BINDING_SHADOW_GBUFFER, g, kShaderRead, *targets.nearest, kAll),
               sampled_images(OIT_BINDING_SHADOW_RSM, rs, kShaderRead, *targets.nearest, kAll),
               storage_buffer(OIT_BINDING_SHADOW_INDIRECT, indirect, kAll),
               storage_buffer(OIT_BINDING_SHADOW_BLOCKED, blocked, kAll),
               storage_buffer(OIT_BINDING_SHADOW_MASKS, masks, kAll)});

  const std::vector<vk::DescriptorSetLayout> layouts = {scene_gpu.frame_layout(), set->layout()};
  GraphicsPipelineDesc d{.fragment = "shadowing/gbuffer.frag",
                         .set_layouts = layouts,
                         .color_formats = {kPositionFormat, kPositionFormat, kAlbedoFormat},
                         .blends = {blend_none(), blend_none(), blend_none()},
                         .depth_format = kDepthFormat,
                         .depth_test = true,
                         .depth_write = true};
  gbuffer = make_graphics_pipeline(gpu, d);
  d.vertex = "shadowing/light.vert";
  d.fragment_constants = {{OIT_SHADOW_CONSTANT_RSM, 1}};
  rsm = make_graphics_pipeline(gpu, d);
  build = make_compute_pipeline(gpu, "shadowing/build_grid.comp", layouts);
  gather = make_compute_pipeline(gpu, "shadowing/indirect.comp", layouts);
  rays = make_compute_pipeline(gpu, "shadowing/rays.comp", layouts);
  composite = make_graphics_pipeline(gpu, {.vertex = "common/fullscreen.vert",
                                           .fragment = "shadowing/composite.frag",
                                           .set_layouts = layouts,
                                           .color_formats = {kColorFormat},
                                           .blends = {blend_none()}});
}

void ShadowSession::Impl::upload_triangles() {
  const std::vector<shaderio::vec4> corners = blocker_corners(scene);
  const size_t bytes = corners.size() * sizeof(shaderio::vec4);
  if (bytes == 0) return;
  Buffer staging = make_buffer(gpu, bytes, Usage::eTransferSrc, "staging", MemoryUse::kUpload);
  std::memcpy(staging.mapped, corners.data(), bytes);
  gpu.submit_and_wait([&](vk::CommandBuffer c) {
    memory_barrier(c, Stage::eComputeShader, Access::eShaderStorageRead, Stage::eCopy,
                   Access::eTransferWrite);
    c.copyBuffer(*staging, *triangles, vk::BufferCopy{.size = bytes});
    memory_barrier(c, Stage::eCopy, Access::eTransferWrite, Stage::eComputeShader,
                   Access::eShaderStorageRead);
  });
}

void ShadowSession::Impl::record_composite(vk::CommandBuffer c) {
  image_barrier(c, targets.color, vk::ImageLayout::eUndefined,
                vk::ImageLayout::eColorAttachmentOptimal, Stage::eAllCommands, {},
                Stage::eColorAttachmentOutput, Access::eColorAttachmentWrite);
  const ColorTarget color{.image = &targets.color, .load = vk::AttachmentLoadOp::eDontCare};
  begin_rendering(c, extent.size(), {&color, 1}, std::nullopt);
  c.bindPipeline(vk::PipelineBindPoint::eGraphics, *composite);
  c.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *composite.layout, OIT_SET_FRAME,
                       {scene_gpu.frame_set(), set->set()}, nullptr);
  c.draw(3, 1, 0, 0);
  c.endRendering();
}

ShadowFrame ShadowSession::Impl::render(bool read_back) {
  vk::CommandBuffer c = *cmd;
  cmd.reset();
  c.begin({.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
  // Between passes the recorder's stamp is a full dependency (harness/pass_timer.cpp): the
  // barriers below order work inside a pass.
  FrameRecorder frame(gpu, scene_gpu, targets, extent, timer, c);
  frame.begin();
  // Passes 1 and 2: the G-buffer from the camera, the RSM from the light, all geometry opaque.
  const auto geometry = [&](const Pipeline& p, std::array<const Image*, 3> colors,
                            const Image& depth, vk::Extent2D size) {
    return [&, colors, size](vk::CommandBuffer c) {
      std::vector<ColorTarget> targets_;
      for (const Image* image : colors) {
        image_barrier(c, *image, vk::ImageLayout::eUndefined,
                      vk::ImageLayout::eColorAttachmentOptimal, Stage::eAllCommands, {},
                      Stage::eColorAttachmentOutput, Access::eColorAttachmentWrite);
        targets_.push_back(cleared(*image, 0.0f));
      }
      image_barrier(c, depth, vk::ImageLayout::eUndefined, vk::ImageLayout::eDepthAttachmentOptimal,
                    Stage::eAllCommands, {}, Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
                    Access::eDepthStencilAttachmentWrite | Access::eDepthStencilAttachmentRead);
      begin_rendering(c, size, targets_,
                      DepthTarget{.image = &depth,
                                  .load = vk::AttachmentLoadOp::eClear,
                                  .store = vk::AttachmentStoreOp::eStore});
      c.bindPipeline(vk::PipelineBindPoint::eGraphics, *p);
      c.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *p.layout, OIT_SET_TECHNIQUE,
                           set->set(), nullptr);
      scene_gpu.draw(c, *p.layout, false);
      scene_gpu.draw(c, *p.layout, true);
      c.endRendering();
      for (const Image* image : colors)
        image_barrier(c, *image, vk::ImageLayout::eColorAttachmentOptimal, kShaderRead,
                      Stage::eColorAttachmentOutput, Access::eColorAttachmentWrite, kPixelReaders,
                      Access::eShaderSampledRead);
    };
  };
  frame.pass("gbuffer",
             geometry(gbuffer, {&g_position, &g_normal, &g_albedo}, targets.depth, extent.size()));
  const uint32_t r = params.counts.w;
  frame.pass("rsm", geometry(rsm, {&r_position, &r_normal, &r_albedo}, r_depth, {r, r}));
  const auto bind = [&](vk::CommandBuffer c, const Pipeline& p) {
    c.bindPipeline(vk::PipelineBindPoint::eCompute, *p);
    c.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *p.layout, OIT_SET_FRAME,
                         {scene_gpu.frame_set(), set->set()}, nullptr);
  };
  const uint32_t gx = (extent.width + 7) / 8, gy = (extent.height + 7) / 8;
  // Pass 3: every head to end-of-list, the counters to zero, then each triangle into its cells.
  frame.pass("grid build", [&](vk::CommandBuffer c) {
    c.fillBuffer(*heads, 0, VK_WHOLE_SIZE, shaderio::kListEnd);
    clear_counters(c, counters.device, Stage::eComputeShader);
    memory_barrier(c, Stage::eClear, Access::eTransferWrite, Stage::eComputeShader,
                   Access::eShaderStorageRead | Access::eShaderStorageWrite);
    bind(c, build);
    c.dispatch((params.counts.x + 63) / 64, 1, 1);
  });
  // Pass 4: the one-bounce light, nothing blocked.
  frame.pass("indirect", [&](vk::CommandBuffer c) {
    bind(c, gather);
    c.dispatch(gx, gy, 1);
  });
  // Pass 5: a shadow ray per (pixel, sample) through the grid.
  frame.pass("rays", [&](vk::CommandBuffer c) {
    bind(c, rays);
    c.dispatch(gx, gy, 1);
  });
  // Pass 6: direct light plus the indirect less what was blocked.
  frame.pass("composite", [&](vk::CommandBuffer c) { record_composite(c); });
  frame.read_back(counters);
  frame.end_technique();
  frame.end();
  if (read_back) copy_final_color(c, targets, readback);
  c.end();
  const auto t0 = std::chrono::steady_clock::now();
  gpu.submit_and_wait(c);
  const auto t1 = std::chrono::steady_clock::now();
  const FrameTimes times = timer.read();
  last = counters.read<shaderio::ShadowCounters>();
  ++rendered;
  if (read_back) {
    image = {extent.width, extent.height, std::vector<uint8_t>(extent.pixels() * 4)};
    std::memcpy(image.pixels.data(), readback.mapped, image.pixels.size());
  }
  return {.passes = times.passes,
          .frame_ms = times.frame_ms,
          .untimed_ms = times.untimed_ms,
          .cpu_ms = std::chrono::duration<double, std::milli>(t1 - t0).count()};
}

ListStats ShadowSession::Impl::walk_lists() {
  const std::vector<uint32_t> h = as_vector<uint32_t>(read_bytes(gpu, heads));
  const uint64_t written = std::min<uint64_t>(last.nodes_asked, params.counts.y);
  const std::vector<shaderio::GridNode> n = as_vector<shaderio::GridNode>(
      read_bytes(gpu, nodes, std::max<uint64_t>(written, 1) * sizeof(shaderio::GridNode)));
  ListStats s;
  s.cells = h.size();
  uint64_t total = 0;
  for (uint32_t head : h) {
    uint32_t len = 0;
    for (uint32_t i = head; i != shaderio::kListEnd; i = n[i].next) {
      if (i >= written || len > written)
        throw std::runtime_error(fmt::format("shadow: the grid holds a bad node index {}", i));
      ++len;
    }
    const size_t bucket = len == 0 ? 0 : size_t(std::bit_width(len));
    if (s.histogram.size() <= bucket) s.histogram.resize(bucket + 1);
    ++s.histogram[bucket];
    s.occupied += len > 0;
    s.max = std::max(s.max, len);
    total += len;
  }
  s.mean = s.occupied ? double(total) / double(s.occupied) : 0.0;
  return s;
}

}  // namespace oit
