// Scenes by name. Each builder registers itself with OIT_REGISTER_SCENE in its own file; a spec
// on the command line is "name" or "name:param=value,param=value".
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "scenes/palette.hpp"
#include "scenes/scene.hpp"

namespace oit {

inline constexpr bool kInteger = true;

struct SceneParam {
  std::string name;
  double value, min, max;  // default and inclusive range
  std::string help;
  bool integer = false;            // only whole numbers (kInteger)
  std::vector<std::string> names;  // named values: the value is the index of its name
  // False for a parameter added after results named scenes without it: at its default it stays
  // out of the scene's name, so those names (and baselines) still match.
  bool in_name_at_default = true;
  // The value's text as specs carry it: its name, or the number.
  std::string text(double v) const;
};
using SceneParams = std::map<std::string, double>;

struct SceneInfo {
  std::string name;
  std::string summary;
  std::vector<SceneParam> params;
  std::function<Scene(const SceneParams&)> build;
  // Its default submission order: authored meshes keep their triangles (Order::kDraws), so a
  // benchmark measures the methods rather than lost triangle locality; synthetic scenes shuffle
  // everything.
  Order order = Order::kShuffled;
};

const std::vector<SceneInfo>& scene_catalog();  // sorted by name
bool register_scene(SceneInfo info);

// Builds the scene a spec names; throws std::invalid_argument with a clear message for an
// unknown name, an unknown parameter, a value out of range, a fraction where a whole number is
// meant or an unknown named value. The returned scene's name is the canonical spec (parameters
// in name order, defaults included, but for `palette` and `order` at their defaults). Every
// built-in scene takes `palette` and `order` (scenes/palette.hpp), applied after it is built.
Scene make_scene(std::string_view spec);

}  // namespace oit

#define OIT_SCENE_CONCAT2(a, b) a##b
#define OIT_SCENE_CONCAT(a, b) OIT_SCENE_CONCAT2(a, b)
#define OIT_REGISTER_SCENE(...)                                         \
  static const bool OIT_SCENE_CONCAT(oit_scene_registered_, __LINE__) = \
      ::oit::register_scene(__VA_ARGS__)
