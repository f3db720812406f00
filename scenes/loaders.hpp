// Scenes from files: PLY (one mesh, a default transparent material) and glTF 2.0 through tinygltf
// (meshes, node transforms, baseColorFactor; alphaMode BLEND is transparent; the first camera).
// Every problem throws std::runtime_error("<file>: <problem>").
#pragma once

#include <filesystem>

#include "scenes/scene.hpp"

namespace oit {

bool is_scene_file(std::string_view spec);  // by extension: .ply, .gltf, .glb
Scene load_scene_file(const std::filesystem::path& path);

// The triangles of a PLY file (ASCII or binary, vertex x/y/z, face vertex_indices); polygons are
// fanned into triangles. Normals are computed.
Mesh read_ply_mesh(const std::filesystem::path& path);
Scene load_gltf(const std::filesystem::path& path);

}  // namespace oit
