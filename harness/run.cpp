#include "harness/run.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "harness/sync.hpp"
#include "scenes/catalog.hpp"

namespace oit {

Knobs reference_knobs() { return {{"nodes_per_pixel", 0}, {"node_capacity", 0}, {"array_size", 0}}; }

struct Runner::Prepared {
  std::string spec;
  Extent extent;
  bool reverse;
  Scene scene;
  SceneGpu gpu;
  FrameTargets targets;
  OpaquePass opaque;
  DepthComplexity complexity;

  Prepared(const Gpu& g, const std::string& s, Extent e, bool r, Scene sc)
      : spec(s), extent(e), reverse(r), scene(std::move(sc)), gpu(g, scene, e), targets(g, e),
        opaque(g, gpu), complexity(measure_depth_complexity(g, gpu, targets, opaque, e)) {}
};

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct FrameTimes {
  std::vector<PassTime> passes;
  double cpu_ms = 0;
};

// Renders warmup + frames frames of one technique; the last frame's image is read back.
FrameTimes execute(const Gpu& gpu, const SceneGpu& scene, const FrameTargets& targets,
                   const OpaquePass& opaque, Technique& technique, Extent extent, int warmup,
                   int frames, ImageRGBA8& image) {
  PassTimer timer(gpu);
  Buffer readback = make_buffer(gpu, extent.pixels() * 4, vk::BufferUsageFlagBits::eTransferDst,
                                "image readback", MemoryUse::kReadback);
  vk::raii::CommandBuffer cmd = gpu.allocate_command_buffer();
  std::vector<std::vector<double>> pass_ms;
  std::vector<std::string> names;
  std::vector<double> cpu_ms;
  const int total = warmup + frames;
  for (int i = 0; i < total; ++i) {
    const bool last = i == total - 1;
    cmd.reset();
    cmd.begin({.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
    timer.reset(*cmd);
    const FrameContext ctx{*cmd, gpu, scene, targets, extent};
    opaque.record(ctx, timer);
    technique.record(ctx, timer);
    if (last) {
      image_barrier(*cmd, targets.color, vk::ImageLayout::eColorAttachmentOptimal,
                    vk::ImageLayout::eTransferSrcOptimal,
                    vk::PipelineStageFlagBits2::eColorAttachmentOutput,
                    vk::AccessFlagBits2::eColorAttachmentWrite, vk::PipelineStageFlagBits2::eCopy,
                    vk::AccessFlagBits2::eTransferRead);
      cmd.copyImageToBuffer(*targets.color, vk::ImageLayout::eTransferSrcOptimal, *readback,
                            vk::BufferImageCopy{
                                .imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                                .imageExtent = {extent.width, extent.height, 1}});
      memory_barrier(*cmd, vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite,
                     vk::PipelineStageFlagBits2::eHost, vk::AccessFlagBits2::eHostRead);
    }
    cmd.end();
    const auto t0 = std::chrono::steady_clock::now();
    gpu.submit_and_wait(*cmd);
    const auto t1 = std::chrono::steady_clock::now();
    if (i < warmup) continue;
    cpu_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    const auto times = timer.read();
    if (pass_ms.empty()) {
      pass_ms.resize(times.size());
      for (const auto& t : times) names.push_back(t.name);
    }
    if (times.size() != pass_ms.size())
      throw std::logic_error("a technique recorded a different number of passes across frames");
    for (size_t p = 0; p < times.size(); ++p) pass_ms[p].push_back(times[p].ms);
  }
  FrameTimes out;
  for (size_t p = 0; p < names.size(); ++p) out.passes.push_back({names[p], median(pass_ms[p])});
  out.cpu_ms = median(cpu_ms);
  image.width = extent.width;
  image.height = extent.height;
  image.pixels.resize(extent.pixels() * 4);
  std::memcpy(image.pixels.data(), readback.mapped, image.pixels.size());
  return out;
}

}  // namespace

Runner::Runner(const Gpu& gpu) : gpu_(gpu) {}
Runner::~Runner() = default;

Runner::Prepared& Runner::prepare(const std::string& spec, Extent extent, bool reverse) {
  if (!current_ || current_->spec != spec || current_->extent != extent ||
      current_->reverse != reverse) {
    current_.reset();  // free the previous scene's GPU memory first
    Scene scene = make_scene(spec);
    if (reverse) scene.reverse_draw_order();
    current_ = std::make_unique<Prepared>(gpu_, spec, extent, reverse, std::move(scene));
  }
  return *current_;
}

DepthComplexity Runner::complexity(const std::string& scene, Extent extent) {
  return prepare(scene, extent, false).complexity;
}

const ImageRGBA8& Runner::reference(const std::string& spec, Extent extent) {
  const auto key = std::make_pair(spec, extent);
  if (auto it = references_.find(key); it != references_.end()) return it->second;
  RunRequest r{.scene = spec,
               .technique = kReferenceTechnique,
               .knobs = reference_knobs(),
               .extent = extent,
               .warmup = 0,
               .frames = 1,
               .compare = false};
  Result res = run(r);
  if (res.stats.dropped != 0)
    throw std::logic_error(fmt::format("the reference dropped {} fragments on {}",
                                       res.stats.dropped, spec));
  return references_.emplace(key, std::move(res.image)).first->second;
}

Result Runner::run(const RunRequest& req) {
  const TechniqueInfo& info = find_technique(req.technique);
  const Knobs knobs = resolve_knobs(info, req.knobs);
  if (req.frames < 1 || req.warmup < 0)
    throw std::invalid_argument("frames must be at least 1 and warm-up at least 0");
  // The reference is rendered (and cached) before this request's scene is prepared, so the
  // request's upload stays current afterwards.
  const ImageRGBA8* reference = req.compare ? &this->reference(req.scene, req.extent) : nullptr;
  Prepared& p = prepare(req.scene, req.extent, req.reverse_order);

  Result r{.scene = p.scene.name, .technique = info.name, .knobs = knobs, .extent = req.extent,
           .device = gpu_.info(), .frames = req.frames};
  std::unique_ptr<Technique> technique = info.create();
  r.memory = technique->allocate(
      gpu_, {.extent = req.extent, .scene = p.gpu, .targets = p.targets, .opaque = p.opaque,
             .complexity = p.complexity, .knobs = knobs});
  r.shared_memory = p.gpu.memory();
  for (const auto& item : p.targets.memory().items) r.shared_memory.items.push_back(item);

  const FrameTimes times = execute(gpu_, p.gpu, p.targets, p.opaque, *technique, req.extent,
                                   req.warmup, req.frames, r.image);
  r.passes = times.passes;
  r.cpu_ms = times.cpu_ms;
  for (const PassTime& t : r.passes) {
    r.gpu_ms += t.ms;
    if (t.name != "opaque") r.technique_ms += t.ms;
  }
  r.stats = technique->collect(gpu_);
  r.scene_stats = {.triangles_opaque = p.scene.triangles(false),
                   .triangles_transparent = p.scene.triangles(true),
                   .draws_opaque = p.scene.draws(false),
                   .draws_transparent = p.scene.draws(true),
                   .fragments = p.complexity.total,
                   .max_depth_complexity = p.complexity.max,
                   .mean_depth_complexity = p.complexity.mean_covered(),
                   .covered_pixels = p.complexity.covered,
                   .depth_histogram = p.complexity.histogram()};
  if (reference) r.error = compare_images(r.image, *reference);
  return r;
}

}  // namespace oit
