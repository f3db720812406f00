// The shadowing session's interface: frames, animation, the summary of a run, the parts of its
// image and the capture the CPU reference checks.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "scenes/catalog.hpp"
#include "shadowing/session_impl.hpp"

namespace oit {

ShadowSession::ShadowSession(const Gpu& gpu, ShadowScene scene, const Knobs& knobs, Extent extent,
                             int animate_degrees)
    : impl_(std::make_unique<Impl>(gpu, std::move(scene), knobs, extent, animate_degrees)) {}
ShadowSession::~ShadowSession() = default;

ShadowFrame ShadowSession::render(bool read_back) { return impl_->render(read_back); }

void ShadowSession::animate(float radians) {
  turn_blockers(impl_->scene, radians);
  impl_->scene_gpu.upload_geometry(impl_->gpu, impl_->scene.scene);
  impl_->upload_triangles();
}

ShadowResult ShadowSession::finish(const std::vector<ShadowFrame>& frames) {
  if (frames.empty()) throw std::logic_error("no frames to summarize");
  Impl& m = *impl_;
  ShadowResult r{.scene = m.scene.scene.name,
                 .knobs = m.knobs,
                 .extent = m.extent,
                 .device = m.gpu.info(),
                 .animate_degrees = m.animate_degrees,
                 .frames = int(frames.size())};
  for (const PassTime& p : frames.front().passes) {
    std::vector<double> ms;
    for (const ShadowFrame& f : frames)
      for (const PassTime& q : f.passes)
        if (q.name == p.name) ms.push_back(q.ms);
    r.passes.push_back({p.name, median(ms)});
  }
  std::vector<double> gpu_ms, untimed, cpu;
  for (const ShadowFrame& f : frames) {
    gpu_ms.push_back(f.frame_ms);
    untimed.push_back(f.untimed_ms);
    cpu.push_back(f.cpu_ms);
  }
  r.gpu_ms = median(gpu_ms), r.untimed_ms = median(untimed), r.cpu_ms = median(cpu);
  r.memory = m.memory.report();
  r.triangles = m.scene.scene.triangles(false) + m.scene.scene.triangles(true);
  r.blocker_triangles = m.params.counts.x;
  const shaderio::ShadowCounters& c = m.last;
  r.triangles_inserted = c.triangles_inserted;
  // Every entry either took a node (at most the capacity) or was dropped.
  r.cell_entries = std::min<uint64_t>(c.nodes_asked, m.params.counts.y) + c.nodes_dropped;
  r.node_capacity = m.params.counts.y;
  r.nodes_dropped = c.nodes_dropped;
  r.rays_blocked = c.rays_blocked;
  r.pixels_unfinished = c.pixels_unfinished;
  for (uint32_t i = 0; i < shaderio::kShadowSlots; ++i) {
    r.rays_cast += c.rays_cast[i];
    r.tri_tests += c.tri_tests[i];
    r.cells_visited += c.cells_visited[i];
  }
  r.lists = m.walk_lists();
  for (int a = 0; a < 3; ++a) r.grid_dims[a] = (&m.params.grid_dims.x)[a];
  r.image = m.image;
  return r;
}

namespace {
constexpr std::pair<const char*, uint32_t> kParts[] = {
    {"direct", shaderio::kShadowViewDirect},
    {"indirect", shaderio::kShadowViewIndirect},
    {"blocked", shaderio::kShadowViewBlocked},
    {"difference", shaderio::kShadowViewDifference}};
}  // namespace

// The last frame's images composited again with another view, then the frame's view restored.
ImageRGBA8 ShadowSession::Impl::part(uint32_t view) {
  if (rendered == 0) throw std::logic_error("shadow: no frame rendered yet");
  shaderio::ShadowParams p = params;
  p.view.x = view;
  gpu.submit_and_wait([&](vk::CommandBuffer c) {
    update_uniform(c, params_buffer, &p, sizeof(p), Stage::eAllCommands);
    record_composite(c);
    copy_final_color(c, targets, readback);
    update_uniform(c, params_buffer, &params, sizeof(params), Stage::eAllCommands);
  });
  ImageRGBA8 out{extent.width, extent.height, std::vector<uint8_t>(extent.pixels() * 4)};
  std::memcpy(out.pixels.data(), readback.mapped, out.pixels.size());
  return out;
}

std::vector<std::pair<std::string, ImageRGBA8>> ShadowSession::views() {
  std::vector<std::pair<std::string, ImageRGBA8>> out;
  for (const auto& [name, view] : kParts) out.emplace_back(name, impl_->part(view));
  return out;
}

ImageRGBA8 ShadowSession::view(const std::string& name) {
  for (const auto& [n, view] : kParts)
    if (n == name) return impl_->part(view);
  throw std::invalid_argument("shadow: no part named " + name);
}

const ImageRGBA8& ShadowSession::image() const { return impl_->image; }

ShadowCapture ShadowSession::capture() {
  Impl& m = *impl_;
  if (m.rendered == 0) throw std::logic_error("shadow: no frame rendered yet");
  ShadowCapture c{.params = m.params};
  c.gbuffer_position = as_vector<float>(read_image_bytes(m.gpu, m.g_position, 16));
  c.gbuffer_normal = as_vector<float>(read_image_bytes(m.gpu, m.g_normal, 16));
  c.gbuffer_albedo = read_image_bytes(m.gpu, m.g_albedo, 4);
  c.rsm_position = as_vector<float>(read_image_bytes(m.gpu, m.r_position, 16));
  c.rsm_normal = as_vector<float>(read_image_bytes(m.gpu, m.r_normal, 16));
  c.rsm_albedo = read_image_bytes(m.gpu, m.r_albedo, 4);
  c.masks = as_vector<uint32_t>(read_bytes(m.gpu, m.masks));
  c.indirect = as_vector<float>(read_bytes(m.gpu, m.indirect));
  c.blocked = as_vector<float>(read_bytes(m.gpu, m.blocked));
  c.corners = blocker_corners(m.scene);
  c.image = m.image;
  return c;
}

ShadowResult run_shadow(const Gpu& gpu, const ShadowRequest& req,
                        std::vector<std::pair<std::string, ImageRGBA8>>* views) {
  if (req.frames < 1 || req.warmup < 0)
    throw std::invalid_argument("frames must be at least 1 and warm-up at least 0");
  ShadowSession session(gpu, make_shadow_scene(make_scene(req.scene), req.animate_degrees != 0),
                        req.knobs, req.extent, req.animate_degrees);
  const float step = float(req.animate_degrees) * std::numbers::pi_v<float> / 180.0f;
  int turn = 0;
  for (int i = 0; i < req.warmup; ++i) {
    if (step != 0) session.animate(step * float(++turn));
    session.render(false);
  }
  std::vector<ShadowFrame> frames;
  for (int i = 0; i < req.frames; ++i) {
    if (step != 0) session.animate(step * float(++turn));
    frames.push_back(session.render(i + 1 == req.frames));
  }
  ShadowResult r = session.finish(frames);
  if (views) *views = session.views();
  return r;
}

}  // namespace oit
