#include "scenes/catalog.hpp"

#include "scenes/loaders.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include <fmt/format.h>

namespace oit {
namespace {

std::vector<SceneInfo>& catalog() {
  static std::vector<SceneInfo> scenes;
  return scenes;
}

std::string format_value(double v) { return fmt::format("{:g}", v); }

}  // namespace

const std::vector<SceneInfo>& scene_catalog() { return catalog(); }

bool register_scene(SceneInfo info) {
  auto& scenes = catalog();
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
      throw std::invalid_argument(fmt::format("scene parameter '{}' needs a value: {}=N", key, key));
    std::string_view text = item.substr(eq + 1);
    double value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !(value >= p->min) ||
        !(value <= p->max))
      throw std::invalid_argument(fmt::format("scene parameter {}={} is not a number in [{}, {}]",
                                              key, text, format_value(p->min),
                                              format_value(p->max)));
    params[key] = value;
  }
  Scene scene = it->build(params);
  scene.name = name;
  for (size_t i = 0; const auto& [k, v] : params)
    scene.name += fmt::format("{}{}={}", i++ == 0 ? ":" : ",", k, format_value(v));
  scene.validate();
  return scene;
}

}  // namespace oit
