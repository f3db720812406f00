#include "bench/shadow_entry.hpp"

#include <numbers>

#include "bench/benchmarks.hpp"
#include "scenes/catalog.hpp"
#include "shadowing/session.hpp"

namespace oit {

void run_shadow_entry(const Gpu& gpu, const BenchEntry& e, const Suite& suite,
                      benchmark::State& state, Artifacts* artifacts) {
  const bool animated = e.animate_degrees != 0;
  ShadowSession session(gpu, make_shadow_scene(make_scene(e.scene), animated), e.knobs, e.extent,
                        e.animate_degrees);
  // An animated entry turns the blockers before every frame, untimed: the frame rebuilds the
  // grid from the moved geometry.
  const float step = float(e.animate_degrees) * std::numbers::pi_v<float> / 180.0f;
  int turn = 0;
  const auto next = [&] {
    if (animated) session.animate(step * float(++turn));
  };
  // Past the warm-up frames (each turning the blockers) the geometry stays where it is, so the
  // timed frames' turns do not depend on the clock.
  int warmed = 0;
  warm_up(suite.warmup, suite.warmup_ms, [&] {
    if (warmed++ < suite.warmup) next();
    session.render(false);
  });
  std::vector<ShadowFrame> frames;
  for (auto _ : state) {
    next();
    frames.push_back(session.render(false));
    state.SetIterationTime(frames.back().frame_ms * 1e-3);
  }
  session.render(true);  // read back once, untimed, for the image and the grid's lists
  const ShadowResult r = session.finish(frames);
  for (const auto& [name, value] : r.counters()) state.counters[name] = value;
  if (artifacts) artifacts->add_views(e, r.image, session.views());
}

}  // namespace oit
