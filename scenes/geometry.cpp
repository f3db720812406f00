#include "scenes/geometry.hpp"

#include <cmath>
#include <numbers>

namespace oit {

Vec3 hue(float h) {
  const float r = std::fabs(h * 6 - 3) - 1, g = 2 - std::fabs(h * 6 - 2),
              b = 2 - std::fabs(h * 6 - 4);
  auto c = [](float v) { return 0.15f + 0.8f * std::fmin(std::fmax(v, 0.0f), 1.0f); };
  return {c(r), c(g), c(b)};
}

void append_quad(Mesh& mesh, Vec3 c, Vec3 u, Vec3 v) {
  const Vec3 n = normalize(cross(u, v));
  const uint32_t b = uint32_t(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(),
                       {{c - u - v, n}, {c + u - v, n}, {c + u + v, n}, {c - u + v, n}});
  mesh.indices.insert(mesh.indices.end(), {b, b + 1, b + 2, b, b + 2, b + 3});
}

void compute_smooth_normals(Mesh& mesh) {
  std::vector<Vec3> n(mesh.vertices.size());
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const Vec3 face = cross(mesh.vertices[b].position - mesh.vertices[a].position,
                            mesh.vertices[c].position - mesh.vertices[a].position);
    n[a] = n[a] + face, n[b] = n[b] + face, n[c] = n[c] + face;
  }
  for (size_t i = 0; i < n.size(); ++i) {
    const float len = length(n[i]);
    mesh.vertices[i].normal = len > 1e-20f ? n[i] * (1.0f / len) : Vec3{0, 1, 0};
  }
}

void transform_mesh(Mesh& mesh, const Mat4& m) {
  const Mat4 nm = normal_matrix(m);
  for (Vertex& v : mesh.vertices) {
    v.position = m.transform_point(v.position);
    const Vec3 n = nm.transform_vector(v.normal);
    const float len = length(n);
    v.normal = len > 1e-20f ? n * (1.0f / len) : Vec3{0, 1, 0};
  }
}

Bounds mesh_bounds(const Mesh& mesh) {
  Bounds b;
  for (const Vertex& v : mesh.vertices) b.lo = min(b.lo, v.position), b.hi = max(b.hi, v.position);
  return b;
}

size_t add_sphere(Scene& scene, uint32_t material, Vec3 c, float r, int stacks, int slices,
                  std::string name) {
  Mesh m{.name = std::move(name), .material = material};
  const float pi = std::numbers::pi_v<float>;
  for (int i = 0; i <= stacks; ++i) {
    const float phi = pi * float(i) / float(stacks);
    for (int j = 0; j <= slices; ++j) {
      const float theta = 2 * pi * float(j) / float(slices);
      const Vec3 n{std::sin(phi) * std::cos(theta), std::cos(phi), std::sin(phi) * std::sin(theta)};
      m.vertices.push_back({c + n * r, n});
    }
  }
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = uint32_t(i * (slices + 1) + j), b = a + uint32_t(slices + 1);
      if (i > 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
      if (i < stacks - 1) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  scene.meshes.push_back(std::move(m));
  return scene.meshes.size() - 1;
}

size_t add_cylinder(Scene& scene, uint32_t material, Vec3 base, float r, float h, int slices,
                    int rings, std::string name) {
  Mesh m{.name = std::move(name), .material = material};
  const float pi = std::numbers::pi_v<float>;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= slices; ++j) {
      const float theta = 2 * pi * float(j) / float(slices);
      const Vec3 n{std::cos(theta), 0, std::sin(theta)};
      m.vertices.push_back({base + n * r + Vec3{0, h * float(i) / float(rings), 0}, n});
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = uint32_t(i * (slices + 1) + j), b = a + uint32_t(slices + 1);
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  scene.meshes.push_back(std::move(m));
  return scene.meshes.size() - 1;
}

void add_floor(Scene& scene, const Bounds& b, Vec3 color) {
  const uint32_t mat = add_material(scene, {.name = "floor", .color = color});
  const Vec3 c = b.center();
  const float extent = 4.0f * std::fmax(b.hi.x - b.lo.x, b.hi.z - b.lo.z);
  // Slightly below the bounds, so no surface is coplanar with the floor.
  const float y = b.lo.y - 0.01f * (b.hi.y - b.lo.y);
  add_quad(scene, mat, {c.x, y, c.z}, {extent, 0, 0}, {0, 0, -extent}, "floor");
}

void frame_camera(Scene& scene, const Bounds& b, Vec3 direction, float fov_y) {
  const Vec3 c = b.center();
  const float radius = 0.5f * length(b.hi - b.lo);
  const float distance = radius / std::sin(fov_y * 0.5f) * 1.05f;
  scene.camera.target = c;
  scene.camera.eye = c + normalize(direction) * distance;
  scene.camera.fov_y = fov_y;
  scene.camera.z_near = std::fmax(distance - radius * 1.5f, distance * 0.02f);
  scene.camera.z_far = distance + radius * 8.0f;
}

float Random::uniform(float lo, float hi) {
  state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
  const uint32_t bits = uint32_t(state_ >> 40);  // 24 random bits
  return lo + (hi - lo) * float(bits) / float(1u << 24);
}

}  // namespace oit
