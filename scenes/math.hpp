// Minimal vector math for scenes and the CPU reference. Matrices are column-major, like GLSL.
#pragma once

#include <array>
#include <cmath>

namespace oit {

struct Vec3 {
  float x = 0, y = 0, z = 0;
  Vec3 operator+(Vec3 o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(Vec3 o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(float s) const { return {x * s, y * s, z * s}; }
  Vec3 operator-() const { return {-x, -y, -z}; }
  friend bool operator==(Vec3, Vec3) = default;
};
struct Vec4 {
  float x = 0, y = 0, z = 0, w = 0;
  Vec4 operator+(Vec4 o) const { return {x + o.x, y + o.y, z + o.z, w + o.w}; }
  Vec4 operator-(Vec4 o) const { return {x - o.x, y - o.y, z - o.z, w - o.w}; }
  Vec4 operator*(float s) const { return {x * s, y * s, z * s, w * s}; }
};

inline float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float length(Vec3 v) { return std::sqrt(dot(v, v)); }
inline Vec3 normalize(Vec3 v) { return v * (1.0f / length(v)); }
inline Vec3 min(Vec3 a, Vec3 b) {
  return {std::fmin(a.x, b.x), std::fmin(a.y, b.y), std::fmin(a.z, b.z)};
}
inline Vec3 max(Vec3 a, Vec3 b) {
  return {std::fmax(a.x, b.x), std::fmax(a.y, b.y), std::fmax(a.z, b.z)};
}

struct Mat4 {
  std::array<float, 16> m{};  // m[column * 4 + row]
  float& at(int row, int col) { return m[col * 4 + row]; }
  float at(int row, int col) const { return m[col * 4 + row]; }
  static Mat4 identity();
  Mat4 operator*(const Mat4& o) const;
  Vec4 operator*(Vec4 v) const;
  Vec3 transform_point(Vec3 p) const;   // w = 1, no divide
  Vec3 transform_vector(Vec3 v) const;  // w = 0
};

// Right-handed view matrix looking from eye to target.
Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up);
// Vulkan clip space: y points down in framebuffer coordinates, depth in [0, 1].
Mat4 perspective(float fov_y_radians, float aspect, float z_near, float z_far);
Mat4 translate(Vec3 t);
Mat4 scale(Vec3 s);
Mat4 rotate(Vec3 axis, float radians);
// Inverse transpose of the upper 3x3, for normals.
Mat4 normal_matrix(const Mat4& m);

}  // namespace oit
