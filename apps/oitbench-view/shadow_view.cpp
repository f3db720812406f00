#include "apps/oitbench-view/shadow_view.hpp"

#include <fmt/format.h>

#include "scenes/catalog.hpp"

namespace oit::view {

ShadowView::ShadowView(const Gpu& gpu, const std::string& spec, const Camera* camera,
                       vk::Extent2D extent) {
  Scene scene = make_scene(spec);
  if (camera) scene.camera = *camera;
  session_ = std::make_unique<ShadowSession>(gpu, make_shadow_scene(std::move(scene), false),
                                             Knobs{}, Extent{extent.width, extent.height, 1});
}

const ImageRGBA8& ShadowView::render() {
  frames_.push_back(session_->render(true));
  if (frames_.size() > 16) frames_.erase(frames_.begin());
  static const char* const kNames[] = {"lighting", "direct", "indirect", "blocked", "difference"};
  part_name_ = kNames[part_];
  image_ = part_ == 0 ? session_->image() : session_->view(part_name_);
  return image_;
}

std::string ShadowView::title() {
  if (frames_.empty()) return "";
  const ShadowResult r = session_->finish(frames_);
  frames_.clear();
  std::string passes;
  for (const PassTime& p : r.passes)
    passes += fmt::format("{}{} {:.2f}", passes.empty() ? "" : ", ", p.name, p.ms);
  return fmt::format("{:.2f} ms ({}) | {:.3g} rays/s, {:.3g} triangles/s | dropped {} | {}",
                     r.gpu_ms, passes, r.rays_per_s(), r.triangles_per_s(), r.nodes_dropped,
                     part_name_);
}

}  // namespace oit::view
