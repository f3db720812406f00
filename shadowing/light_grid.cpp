// The light's view of the room and the grid's size: the projection the RSM and the rays share,
// and the cell entries the blockers will ask for (shadowing/session_impl.hpp).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "shadowing/session_impl.hpp"

namespace oit::shadow_detail {

shaderio::mat4 to_shader(const Mat4& m) {
  shaderio::mat4 out;
  std::copy(m.m.begin(), m.m.end(), out.m);
  return out;
}

Mat4 light_projection(const Bounds& b, Vec3 towards_light, float& area) {
  const Vec3 w = normalize(towards_light);
  const Vec3 up = std::fabs(w.y) < 0.9f ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
  const Vec3 u = normalize(cross(up, w)), v = cross(w, u);
  const Vec3 c = b.center();
  float ru = 0, rv = 0, rw = 0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p{i & 1 ? b.hi.x : b.lo.x, i & 2 ? b.hi.y : b.lo.y, i & 4 ? b.hi.z : b.lo.z};
    ru = std::fmax(ru, std::fabs(dot(p - c, u)));
    rv = std::fmax(rv, std::fabs(dot(p - c, v)));
    rw = std::fmax(rw, std::fabs(dot(p - c, w)));
  }
  area = 4 * ru * rv;
  Mat4 m;  // rows: clip x, clip y, depth in [0, 1] increasing away from the light, w = 1
  const Vec3 rows[3] = {u * (1 / ru), v * (1 / rv), w * (-0.5f / rw)};
  const float offsets[3] = {-dot(c, rows[0]), -dot(c, rows[1]), 0.5f - dot(c, rows[2])};
  for (int r = 0; r < 3; ++r) {
    m.at(r, 0) = rows[r].x, m.at(r, 1) = rows[r].y, m.at(r, 2) = rows[r].z;
    m.at(r, 3) = offsets[r];
  }
  m.at(3, 3) = 1;
  return m;
}

uint64_t cell_overlaps(const std::vector<shaderio::vec4>& corners,
                       const shaderio::ShadowParams& p) {
  uint64_t n = 0;
  const float pad = 1e-3f * p.grid_lo.w;
  for (size_t t = 0; t + 2 < corners.size(); t += 3) {
    uint64_t cells = 1;
    const float* lo = &p.grid_lo.x;
    const uint32_t* dims = &p.grid_dims.x;
    for (int a = 0; a < 3; ++a) {
      float mn = 1e30f, mx = -1e30f;
      for (int k = 0; k < 3; ++k) {
        const float x = (&corners[t + k].x)[a];
        mn = std::fmin(mn, x), mx = std::fmax(mx, x);
      }
      const auto cell = [&](float x) {
        return std::clamp(int(std::floor((x - lo[a]) * p.grid_hi.w)), 0, int(dims[a]) - 1);
      };
      cells *= uint64_t(cell(mx + pad) - cell(mn - pad) + 1);
    }
    n += cells;
  }
  return n;
}

}  // namespace oit::shadow_detail
