#include "scenes/math.hpp"

namespace oit {

Mat4 Mat4::identity() {
  Mat4 r;
  for (int i = 0; i < 4; ++i) r.at(i, i) = 1;
  return r;
}

Mat4 Mat4::operator*(const Mat4& o) const {
  Mat4 r;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += at(row, k) * o.at(k, col);
      r.at(row, col) = s;
    }
  return r;
}

Vec4 Mat4::operator*(Vec4 v) const {
  float in[4] = {v.x, v.y, v.z, v.w};
  float out[4] = {};
  for (int row = 0; row < 4; ++row)
    for (int k = 0; k < 4; ++k) out[row] += at(row, k) * in[k];
  return {out[0], out[1], out[2], out[3]};
}

Vec3 Mat4::transform_point(Vec3 p) const {
  Vec4 r = *this * Vec4{p.x, p.y, p.z, 1};
  return {r.x, r.y, r.z};
}

Vec3 Mat4::transform_vector(Vec3 v) const {
  Vec4 r = *this * Vec4{v.x, v.y, v.z, 0};
  return {r.x, r.y, r.z};
}

Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) {
  Vec3 f = normalize(target - eye);
  Vec3 s = normalize(cross(f, up));
  Vec3 u = cross(s, f);
  Mat4 r = Mat4::identity();
  r.at(0, 0) = s.x, r.at(0, 1) = s.y, r.at(0, 2) = s.z, r.at(0, 3) = -dot(s, eye);
  r.at(1, 0) = u.x, r.at(1, 1) = u.y, r.at(1, 2) = u.z, r.at(1, 3) = -dot(u, eye);
  r.at(2, 0) = -f.x, r.at(2, 1) = -f.y, r.at(2, 2) = -f.z, r.at(2, 3) = dot(f, eye);
  return r;
}

Mat4 perspective(float fov_y, float aspect, float n, float f) {
  float t = 1.0f / std::tan(fov_y * 0.5f);
  Mat4 r;
  r.at(0, 0) = t / aspect;
  r.at(1, 1) = -t;  // Vulkan framebuffer y points down
  r.at(2, 2) = f / (n - f);
  r.at(2, 3) = n * f / (n - f);
  r.at(3, 2) = -1;
  return r;
}

Mat4 translate(Vec3 t) {
  Mat4 r = Mat4::identity();
  r.at(0, 3) = t.x, r.at(1, 3) = t.y, r.at(2, 3) = t.z;
  return r;
}

Mat4 scale(Vec3 s) {
  Mat4 r = Mat4::identity();
  r.at(0, 0) = s.x, r.at(1, 1) = s.y, r.at(2, 2) = s.z;
  return r;
}

Mat4 rotate(Vec3 axis, float a) {
  Vec3 k = normalize(axis);
  float c = std::cos(a), s = std::sin(a), t = 1 - c;
  Mat4 r = Mat4::identity();
  r.at(0, 0) = c + k.x * k.x * t, r.at(0, 1) = k.x * k.y * t - k.z * s;
  r.at(0, 2) = k.x * k.z * t + k.y * s;
  r.at(1, 0) = k.y * k.x * t + k.z * s, r.at(1, 1) = c + k.y * k.y * t;
  r.at(1, 2) = k.y * k.z * t - k.x * s;
  r.at(2, 0) = k.z * k.x * t - k.y * s, r.at(2, 1) = k.z * k.y * t + k.x * s;
  r.at(2, 2) = c + k.z * k.z * t;
  return r;
}

Mat4 normal_matrix(const Mat4& m) {
  // Cofactor matrix of the upper 3x3 = inverse transpose times the determinant; normals are
  // renormalized after, so the scale does not matter (its sign does, and the cofactor keeps it).
  auto a = [&](int r, int c) { return m.at(r, c); };
  Mat4 r = Mat4::identity();
  r.at(0, 0) = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
  r.at(0, 1) = a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2);
  r.at(0, 2) = a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0);
  r.at(1, 0) = a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2);
  r.at(1, 1) = a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0);
  r.at(1, 2) = a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1);
  r.at(2, 0) = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1);
  r.at(2, 1) = a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2);
  r.at(2, 2) = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
  return r;
}

}  // namespace oit
