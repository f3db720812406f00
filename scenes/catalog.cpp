#include "scenes/catalog.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "scenes/loaders.hpp"
#include "scenes/palette.hpp"

namespace oit {
namespace {

std::vector<SceneInfo>& catalog() {
  static std::vector<SceneInfo> scenes;
  return scenes;
}

std::string format_value(double v) { return fmt::format("{:g}", v); }

// The parameters every built-in scene takes, applied to the built scene by make_scene.
const SceneParam kPalette{"palette",
                          double(Palette::kVaried),
                          0,
                          1,
                          "colors of the transparent surfaces: uniform (one, as in the talk) or "
                          "varied (changing through depth, so order shows)",
                          false,
                          {"uniform", "varied"},
                          false};
const SceneParam kOrder{"order",
                        double(Order::kShuffled),
                        0,
                        4,
                        "submission order of transparent draws and their triangles: shuffled "
                        "(both, seeded), near-to-far, far-to-near, built (as the builder made "
                        "them), or draws (the draws shuffled, each mesh's triangles as authored)",
                        false,
                        {"shuffled", "near-to-far", "far-to-near", "built", "draws"},
                        false};

double parse_value(const std::string& scene, const SceneParam& p, std::string_view text) {
  if (!p.names.empty()) {
    for (size_t i = 0; i < p.names.size(); ++i)
      if (p.names[i] == text) return double(i);
    throw std::invalid_argument(fmt::format("scene '{}': {}={} is not one of {}", scene, p.name,
                                            text, fmt::join(p.names, ", ")));
  }
  double value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !(value >= p.min) ||
      !(value <= p.max))
    throw std::invalid_argument(fmt::format("scene parameter {}={} is not a number in [{}, {}]",
                                            p.name, text, format_value(p.min),
                                            format_value(p.max)));
  if (p.integer && value != std::floor(value))
    throw std::invalid_argument(
        fmt::format("scene parameter {}={} is not a whole number in "
                    "[{}, {}]",
                    p.name, text, format_value(p.min), format_value(p.max)));
  return value;
}

}  // namespace

std::string SceneParam::text(double v) const {
  return names.empty() ? format_value(v) : names.at(size_t(v));
}

const std::vector<SceneInfo>& scene_catalog() { return catalog(); }

bool register_scene(SceneInfo info) {
  auto& scenes = catalog();
  info.params.push_back(kPalette);
  SceneParam order = kOrder;
  order.value = double(info.order);
  info.params.push_back(order);
  std::sort(info.params.begin(), info.params.end(),
            [](const SceneParam& a, const SceneParam& b) { return a.name < b.name; });
  auto at = std::lower_bound(scenes.begin(), scenes.end(), info.name,
                             [](const SceneInfo& s, const std::string& n) { return s.name < n; });
  scenes.insert(at, std::move(info));
  return true;
}

Scene make_scene(std::string_view spec) {
  if (is_scene_file(spec)) return load_scene_file(std::filesystem::path(spec));
  const size_t colon = spec.find(':');
  const std::string name(spec.substr(0, colon));
  const auto& scenes = scene_catalog();
  auto it = std::find_if(scenes.begin(), scenes.end(),
                         [&](const SceneInfo& s) { return s.name == name; });
  if (it == scenes.end()) {
    std::string known;
    for (const SceneInfo& s : scenes) known += (known.empty() ? "" : ", ") + s.name;
    throw std::invalid_argument(fmt::format("unknown scene '{}' (known: {})", name, known));
  }
  SceneParams params;
  for (const SceneParam& p : it->params) params[p.name] = p.value;
  std::string_view rest = colon == std::string_view::npos ? "" : spec.substr(colon + 1);
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    std::string_view item = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? "" : rest.substr(comma + 1);
    const size_t eq = item.find('=');
    const std::string key(item.substr(0, eq));
    auto p = std::find_if(it->params.begin(), it->params.end(),
                          [&](const SceneParam& sp) { return sp.name == key; });
    if (p == it->params.end())
      throw std::invalid_argument(fmt::format("scene '{}' has no parameter '{}'", name, key));
    if (eq == std::string_view::npos)
      throw std::invalid_argument(
          fmt::format("scene parameter '{}' needs a value: {}=N", key, key));
    params[key] = parse_value(name, *p, item.substr(eq + 1));
  }
  Scene scene = it->build(params);
  apply_palette(scene, Palette(int(params.at(kPalette.name))));
  apply_order(scene, Order(int(params.at(kOrder.name))));
  scene.name = name;
  size_t i = 0;
  for (const SceneParam& p : it->params) {
    const double v = params.at(p.name);
    if (!p.in_name_at_default && v == p.value) continue;
    scene.name += fmt::format("{}{}={}", i++ == 0 ? ":" : ",", p.name, p.text(v));
  }
  scene.validate();
  return scene;
}

}  // namespace oit
