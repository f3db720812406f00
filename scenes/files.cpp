#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "scenes/geometry.hpp"
#include "scenes/loaders.hpp"

namespace oit {

namespace {
std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}
}  // namespace

bool is_scene_file(std::string_view spec) {
  const std::string e = lower_extension(std::filesystem::path(spec));
  return e == ".ply" || e == ".gltf" || e == ".glb";
}

Scene load_scene_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error(fmt::format("{}: no such file", path.string()));
  const std::string e = lower_extension(path);
  Scene s;
  if (e == ".ply") {
    Mesh mesh = read_ply_mesh(path);
    mesh.material = add_material(
        s, {.name = "ply", .color = {0.35f, 0.75f, 0.95f}, .alpha = 0.5f, .transparent = true});
    s.meshes.push_back(std::move(mesh));
    frame_camera(s, s.bounds());
  } else {
    s = load_gltf(path);
  }
  s.name = path.string();
  try {
    s.validate();
  } catch (const std::exception& err) {
    throw std::runtime_error(fmt::format("{}: {}", path.string(), err.what()));
  }
  return s;
}

}  // namespace oit
