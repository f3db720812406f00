#include "run/run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>
#include <stdexcept>

#include "harness/sync.hpp"
#include "scenes/catalog.hpp"

namespace oit {

Knobs reference_knobs() { return reference_technique().lossless.value_or(Knobs{}); }

struct Runner::Prepared {
  std::string spec;
  Extent extent;
  bool reverse;
  bool shuffled = false;  // a session reordered the draws: the next prepare() starts afresh
  std::optional<Camera> camera;
  Scene scene;
  SceneGpu gpu;
  FrameTargets targets;
  OpaquePass opaque;
  DepthComplexity complexity;

  Prepared(const Gpu& g, const std::string& s, Extent e, bool r, std::optional<Camera> c, Scene sc)
      : spec(s),
        extent(e),
        reverse(r),
        camera(std::move(c)),
        scene(std::move(sc)),
        gpu(g, scene, e),
        targets(g, e),
        opaque(g, gpu),
        complexity(measure_depth_complexity(g, gpu, targets, opaque, e)) {}

  // Another camera over the same upload: the frame data in place, depth complexity again.
  void set_camera(const Gpu& g, const Camera& c) {
    camera = c;
    scene.camera = c;
    gpu.set_camera(g, c, extent);
    complexity = measure_depth_complexity(g, gpu, targets, opaque, extent);
  }
};

Runner::Runner(const Gpu& gpu) : gpu_(gpu) {}
Runner::~Runner() = default;

const Scene& Runner::scene(const std::string& spec) {
  if (!built_ || built_spec_ != spec) {
    built_.reset();
    built_ = std::make_unique<Scene>(make_scene(spec));
    built_spec_ = spec;
  }
  return *built_;
}

Runner::Prepared& Runner::prepare(const std::string& spec, Extent extent, bool reverse,
                                  const std::optional<Camera>& camera) {
  // Only the camera differs (a camera path, an orbit): the scene stays uploaded.
  if (current_ && current_->spec == spec && current_->extent == extent &&
      current_->reverse == reverse && !current_->shuffled && camera && current_->camera != camera) {
    current_->set_camera(gpu_, *camera);
    return *current_;
  }
  if (!current_ || current_->spec != spec || current_->extent != extent ||
      current_->reverse != reverse || current_->camera != camera || current_->shuffled) {
    current_.reset();  // free the previous scene's GPU memory first
    Scene scene = this->scene(spec);
    if (reverse) scene.reverse_draw_order();
    if (camera) scene.camera = *camera;
    current_ = std::make_unique<Prepared>(gpu_, spec, extent, reverse, camera, std::move(scene));
  }
  return *current_;
}

DepthComplexity Runner::complexity(const std::string& scene, Extent extent,
                                   const std::optional<Camera>& camera) {
  return prepare(scene, extent, false, camera).complexity;
}

const ImageRGBA8& Runner::reference(const std::string& spec, Extent extent,
                                    const std::optional<Camera>& camera) {
  const ReferenceKey key{spec, extent, camera};
  for (const auto& [k, image] : references_)
    if (k == key) return image;
  RunRequest r{.scene = spec,
               .technique = reference_technique().name,
               .knobs = reference_knobs(),
               .extent = extent,
               .warmup = 0,
               .frames = 1,
               .compare = false,
               .camera = camera};
  Result res = run(r);
  if (res.stats.dropped != 0)
    throw std::logic_error(
        fmt::format("the reference dropped {} fragments on {}", res.stats.dropped, spec));
  // Bounded: a suite asks for a few, but the viewer makes one per camera it stops at.
  constexpr size_t kKept = 32;
  if (references_.size() >= kKept) references_.erase(references_.begin());
  references_.emplace_back(key, std::move(res.image));
  return references_.back().second;
}

ImageError Runner::order_sensitivity(const std::string& spec, Extent extent,
                                     const std::optional<Camera>& camera) {
  const ReferenceKey key{spec, extent, camera};
  for (const auto& [k, error] : sensitivities_)
    if (k == key) return error;
  Result res = run({.scene = spec,
                    .technique = baseline_technique().name,
                    .extent = extent,
                    .warmup = 0,
                    .frames = 1,
                    .order_sensitivity = false,
                    .camera = camera});
  constexpr size_t kKept = 32;
  if (sensitivities_.size() >= kKept) sensitivities_.erase(sensitivities_.begin());
  sensitivities_.emplace_back(key, *res.error);
  return *res.error;
}

Runner::Session::Session(const Gpu& gpu, Prepared& p, const RunRequest& req,
                         const ImageRGBA8* reference)
    : gpu_(gpu),
      prepared_(p),
      reference_(reference),
      memory_(gpu),
      timer_(gpu),
      readback_(make_buffer(gpu, req.extent.pixels() * 4, vk::BufferUsageFlagBits::eTransferDst,
                            "image readback", MemoryUse::kReadback)),
      cmd_(gpu.allocate_command_buffer()) {
  const TechniqueInfo& info = find_technique(req.technique);
  const Knobs knobs = resolve_knobs(info, req.knobs);
  result_ = {.scene = p.scene.name,
             .technique = info.name,
             .knobs = knobs,
             .extent = req.extent,
             .device = gpu.info()};
  // What the registration says it cannot take, or this device lacks, is refused here, as data,
  // before allocate: a sample count first, then the device's features.
  if (const std::string why = info.sample_refusal(req.extent.samples, knobs); !why.empty())
    throw UnsupportedError(why);
  if (const Requirement* r = unmet_requirement(info, knobs, req.extent.samples, gpu))
    throw DeviceError("not supported: " + requirement_reason(info, *r));
  technique_ = info.create();
  technique_->allocate(gpu, {.extent = req.extent,
                             .scene = p.gpu,
                             .targets = p.targets,
                             .opaque = p.opaque,
                             .complexity = p.complexity,
                             .knobs = knobs,
                             .memory = memory_});
  result_.memory = memory_.report();
  result_.shared_memory = p.gpu.memory();
  for (const auto& item : p.targets.memory().items) result_.shared_memory.items.push_back(item);
  result_.shared_memory.add(readback_);
  result_.scene_stats = {.triangles_opaque = p.scene.triangles(false),
                         .triangles_transparent = p.scene.triangles(true),
                         .draws_opaque = p.scene.draws(false),
                         .draws_transparent = p.scene.draws(true),
                         .fragments = p.complexity.total,
                         .max_depth_complexity = p.complexity.max,
                         .mean_depth_complexity = p.complexity.mean_covered(),
                         .covered_pixels = p.complexity.covered,
                         .depth_histogram = p.complexity.histogram()};
}

Runner::Session::~Session() = default;

const DepthComplexity& Runner::Session::complexity() const { return prepared_.complexity; }

void Runner::Session::set_camera(const Camera& camera, const ImageRGBA8* reference) {
  prepared_.set_camera(gpu_, camera);
  reference_ = reference;
}

void Runner::Session::reshuffle(uint64_t seed) {
  prepared_.scene.shuffle_draw_order(seed);
  prepared_.gpu.upload_geometry(gpu_, prepared_.scene);
  prepared_.shuffled = true;
}

Runner::Frame Runner::Session::render(bool read_back) {
  // A technique whose pool overflowed grows it and asks for the frame again (stats.redo): the
  // frame is redone, a few times at most, and each redo is counted (frames_redone).
  constexpr int kMaxRedos = 4;
  Frame f = render_once(read_back);
  for (int i = 0; result_.stats.redo && i < kMaxRedos; ++i) {
    ++redone_;
    f = render_once(read_back);
  }
  return f;
}

Runner::Frame Runner::Session::render_once(bool read_back) {
  const Extent extent = result_.extent;
  const FrameTargets& targets = prepared_.targets;
  vk::CommandBuffer cmd = *cmd_;
  cmd_.reset();
  cmd.begin({.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
  using Clock = std::chrono::steady_clock;
  std::optional<Clock::time_point> first_submit;  // the CPU frame starts at the first submit
  const auto wait = [&] {
    cmd.end();
    if (!first_submit) first_submit = Clock::now();
    gpu_.submit_and_wait(cmd);
    cmd_.reset();
    cmd.begin({.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
  };
  FrameRecorder frame(gpu_, prepared_.gpu, targets, extent, timer_, cmd, wait);
  frame.begin();
  prepared_.opaque.record(frame);
  technique_->record(frame);
  frame.end_technique();
  using Stage = vk::PipelineStageFlagBits2;
  using Access = vk::AccessFlagBits2;
  if (targets.samples > 1) {
    // The multisample resolve is part of the frame, and timed as such.
    frame.pass("sample resolve", [&](vk::CommandBuffer cmd) {
      image_barrier(cmd, targets.color, vk::ImageLayout::eColorAttachmentOptimal,
                    vk::ImageLayout::eTransferSrcOptimal, Stage::eColorAttachmentOutput,
                    Access::eColorAttachmentWrite, Stage::eResolve, Access::eTransferRead);
      image_barrier(cmd, targets.resolved, vk::ImageLayout::eUndefined,
                    vk::ImageLayout::eTransferDstOptimal, Stage::eCopy, {}, Stage::eResolve,
                    Access::eTransferWrite);
      const vk::ImageSubresourceLayers layer{vk::ImageAspectFlagBits::eColor, 0, 0, 1};
      cmd.resolveImage(*targets.color, vk::ImageLayout::eTransferSrcOptimal, *targets.resolved,
                       vk::ImageLayout::eTransferDstOptimal,
                       vk::ImageResolve{.srcSubresource = layer,
                                        .dstSubresource = layer,
                                        .extent = {extent.width, extent.height, 1}});
      // Back to the contract's layout for the next frame's opaque pass (which discards it).
      image_barrier(cmd, targets.color, vk::ImageLayout::eTransferSrcOptimal,
                    vk::ImageLayout::eColorAttachmentOptimal, Stage::eResolve, {},
                    Stage::eColorAttachmentOutput, Access::eColorAttachmentWrite);
    });
  }
  frame.end();  // the readback below is the harness's, not the frame's
  if (read_back) copy_final_color(cmd, targets, readback_);
  cmd.end();
  const auto t0 = first_submit.value_or(Clock::now());
  gpu_.submit_and_wait(cmd);
  const auto t1 = Clock::now();
  FrameTimes times = timer_.read();
  Frame f{.passes = std::move(times.passes),
          .frame_ms = times.frame_ms,
          .untimed_ms = times.untimed_ms,
          .cpu_ms = std::chrono::duration<double, std::milli>(t1 - t0).count()};
  if (read_back) {
    result_.image = {extent.width, extent.height, std::vector<uint8_t>(extent.pixels() * 4)};
    std::memcpy(result_.image.pixels.data(), readback_.mapped, result_.image.pixels.size());
  }
  result_.stats = technique_->collect(gpu_);
  result_.memory = memory_.report();  // with what the technique grew after its frames
  return f;
}

Result Runner::Session::finish(const std::vector<Frame>& frames) {
  if (frames.empty()) throw std::logic_error("no frames to summarize");
  Result r = result_;
  r.frames = int(frames.size());
  if (redone_ > 0) r.stats.counters.emplace_back("frames_redone", redone_);
  // Passes by name, in the order first seen: a frame may record more or fewer than another
  // (depth peeling decides per frame), and a name may recur in a frame (each wait), summed.
  std::vector<std::string> names;
  std::vector<std::map<std::string, double>> per_frame;
  std::vector<double> cpu;
  for (const Frame& f : frames) {
    std::map<std::string, double>& sum = per_frame.emplace_back();
    for (const PassTime& p : f.passes) {
      if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
      sum[p.name] += p.ms;
    }
    cpu.push_back(f.cpu_ms);
  }
  for (const std::string& name : names) {
    std::vector<double> ms;
    for (const auto& sum : per_frame) ms.push_back(sum.count(name) ? sum.at(name) : 0.0);
    r.passes.push_back({name, median(ms)});
  }
  r.cpu_ms = median(cpu);
  std::vector<double> frame_ms, untimed;
  for (const Frame& f : frames) {
    frame_ms.push_back(f.frame_ms);
    untimed.push_back(f.untimed_ms);
  }
  r.gpu_ms = median(frame_ms);
  r.untimed_ms = median(untimed);
  for (const PassTime& t : r.passes)
    if (t.name != "opaque") r.technique_ms += t.ms;
  if (reference_ && !r.image.pixels.empty()) r.error = compare_images(r.image, *reference_);
  return r;
}

std::unique_ptr<Runner::Session> Runner::open(const RunRequest& req) {
  find_technique(req.technique);  // unknown names fail before any GPU work
  // The reference is rendered (and cached) before this request's scene is prepared, so the
  // request's upload stays current afterwards.
  const ImageRGBA8* reference =
      req.compare ? &this->reference(req.scene, req.extent, req.camera) : nullptr;
  std::optional<ImageError> sensitivity;
  if (req.compare && req.order_sensitivity)
    sensitivity = order_sensitivity(req.scene, req.extent, req.camera);
  Prepared& p = prepare(req.scene, req.extent, req.reverse_order, req.camera);
  auto session = std::unique_ptr<Session>(new Session(gpu_, p, req, reference));
  session->result_.scene_stats.order_sensitivity = sensitivity;
  return session;
}

Result Runner::run(const RunRequest& req) {
  if (req.frames < 1 || req.warmup < 0)
    throw std::invalid_argument("frames must be at least 1 and warm-up at least 0");
  auto session = open(req);
  for (int i = 0; i < req.warmup; ++i) session->render(false);
  std::vector<Frame> frames;
  for (int i = 0; i < req.frames; ++i) frames.push_back(session->render(i == req.frames - 1));
  return session->finish(frames);
}

}  // namespace oit
