#include "reference/visibility.hpp"

#include <algorithm>
#include <cmath>

#include "shaders/common/hash.h"

namespace oit {
namespace {

Vec3 xyz(const float* p) { return {p[0], p[1], p[2]}; }
Vec3 xyz(const shaderio::vec4& v) { return {v.x, v.y, v.z}; }

// shaders/shadowing/shadow.glsl's shadow_sample_texel.
uint32_t sample_texel(const ShadowCapture& c, uint32_t x, uint32_t y, uint32_t i) {
  const uint32_t h = shaderio::hash(x + y * 65536u);
  const uint32_t sx = ((h & 0xffffu) + i * 49471u) & 0xffffu;
  const uint32_t sy = ((h >> 16) + i * 37345u) & 0xffffu;
  const uint32_t r = c.params.counts.w;
  return ((sy * r) >> 16) * r + ((sx * r) >> 16);
}

float bounce(const ShadowCapture& c, Vec3 x, Vec3 n, Vec3 xp, Vec3 np) {
  const Vec3 d = xp - x;
  const float d2 = dot(d, d);
  const float len = std::sqrt(d2);
  const float cos_x = dot(n, d) / len;
  const float cos_p = -dot(np, d) / len;
  if (!(cos_x > 0.0f) || !(cos_p > 0.0f)) return 0.0f;
  return c.params.indirect.x * cos_x * cos_p / std::max(d2, c.params.indirect.y);
}

bool hits(Vec3 o, Vec3 d, Vec3 a, Vec3 b, Vec3 cc, float tmin, float tmax) {
  const Vec3 e1 = b - a, e2 = cc - a;
  const Vec3 p = cross(d, e2);
  const float det = dot(e1, p);
  if (det == 0.0f) return false;
  const float inv = 1.0f / det;
  const Vec3 s = o - a;
  const float u = dot(s, p) * inv;
  if (u < 0.0f || u > 1.0f) return false;
  const Vec3 q = cross(s, e1);
  const float v = dot(d, q) * inv;
  if (v < 0.0f || u + v > 1.0f) return false;
  const float t = dot(e2, q) * inv;
  return t > tmin && t < tmax;
}

float segment_distance(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const float t = std::clamp(dot(p - a, ab) / std::max(dot(ab, ab), 1e-30f), 0.0f, 1.0f);
  return length(p - (a + ab * t));
}

Vec3 unorm(const uint8_t* rgba) {
  return Vec3{float(rgba[0]), float(rgba[1]), float(rgba[2])} * (1.0f / 255.0f);
}

}  // namespace

bool cpu_shadow_ray(const ShadowCapture& c, uint32_t x, uint32_t y, uint32_t i, ShadowRay& ray) {
  const size_t p = size_t(y) * c.params.view.y + x;
  if (c.gbuffer_position[4 * p + 3] == 0.0f) return false;
  const uint32_t s = sample_texel(c, x, y, i);
  if (c.rsm_position[4 * size_t(s) + 3] == 0.0f) return false;
  const Vec3 px = xyz(&c.gbuffer_position[4 * p]), n = xyz(&c.gbuffer_normal[4 * p]);
  const Vec3 xp = xyz(&c.rsm_position[4 * size_t(s)]), np = xyz(&c.rsm_normal[4 * size_t(s)]);
  if (bounce(c, px, n, xp, np) == 0.0f) return false;
  const float w = c.params.indirect.w;
  ray.origin = px + n * w;
  ray.delta = (xp + np * w) - ray.origin;
  ray.tmax = std::min(1.0f, c.params.indirect.z / length(ray.delta));
  return true;
}

std::vector<uint32_t> cpu_blocked_masks(const ShadowCapture& c) {
  const uint32_t width = c.params.view.y, height = c.params.view.z;
  std::vector<uint32_t> masks(size_t(width) * height, 0);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x)
      for (uint32_t i = 0; i < c.params.counts.z; ++i) {
        ShadowRay r;
        if (!cpu_shadow_ray(c, x, y, i, r)) continue;
        for (size_t t = 0; t + 2 < c.corners.size(); t += 3)
          if (hits(r.origin, r.delta, xyz(c.corners[t]), xyz(c.corners[t + 1]),
                   xyz(c.corners[t + 2]), 0.0f, r.tmax)) {
            masks[size_t(y) * width + x] |= 1u << i;
            break;
          }
      }
  return masks;
}

float edge_margin(const ShadowCapture& c, const ShadowRay& r) {
  const float len = length(r.delta);
  float best = 1e30f;
  for (size_t t = 0; t + 2 < c.corners.size(); t += 3) {
    const Vec3 a = xyz(c.corners[t]), b = xyz(c.corners[t + 1]), cc = xyz(c.corners[t + 2]);
    const Vec3 normal = normalize(cross(b - a, cc - a));
    const float along = dot(normal, r.delta);
    const float from = dot(normal, a - r.origin);
    if (std::fabs(along) < 1e-12f) {  // parallel: in the plane, or apart from it
      if (std::fabs(from) < 1e-6f) return 0.0f;
      continue;
    }
    const float tc = from / along;
    // The ends' distances to the plane, where the crossing is near the segment's span.
    const float end_gap = std::min(std::fabs(tc), std::fabs(tc - r.tmax)) * std::fabs(along);
    if (tc < 0.0f || tc > r.tmax) {
      const Vec3 end = r.origin + r.delta * (tc < 0.0f ? 0.0f : r.tmax);
      const float dist_end = std::min({segment_distance(end, a, b), segment_distance(end, b, cc),
                                       segment_distance(end, cc, a)});
      if (dist_end < 1e-2f * len) best = std::min(best, end_gap);
      continue;
    }
    const Vec3 p = r.origin + r.delta * tc;
    const float edge = std::min(
        {segment_distance(p, a, b), segment_distance(p, b, cc), segment_distance(p, cc, a)});
    best = std::min({best, edge, end_gap});
  }
  return best;
}

ImageRGBA8 cpu_lighting(const ShadowCapture& c, const std::vector<uint32_t>& masks,
                        Vec3 background) {
  const uint32_t width = c.params.view.y, height = c.params.view.z, r = c.params.counts.w;
  ImageRGBA8 out{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
  const Vec3 light = xyz(c.params.light);
  const float ambient = c.params.light.w;
  const auto& m = c.params.light_view_proj.m;  // column-major
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      const size_t p = size_t(y) * width + x;
      Vec3 rgb = background;
      if (c.gbuffer_position[4 * p + 3] != 0.0f) {
        const Vec3 px = xyz(&c.gbuffer_position[4 * p]), n = xyz(&c.gbuffer_normal[4 * p]);
        const Vec3 albedo = unorm(&c.gbuffer_albedo[4 * p]);
        // lit(): the RSM's nearest surface along the light at x.
        const float cx = m[0] * px.x + m[4] * px.y + m[8] * px.z + m[12];
        const float cy = m[1] * px.x + m[5] * px.y + m[9] * px.z + m[13];
        const int tx = std::clamp(int((cx * 0.5f + 0.5f) * float(r)), 0, int(r) - 1);
        const int ty = std::clamp(int((cy * 0.5f + 0.5f) * float(r)), 0, int(r) - 1);
        const float* first = &c.rsm_position[4 * (size_t(ty) * r + size_t(tx))];
        const float lit =
            first[3] == 0.0f || dot(px - xyz(first), light) >= -c.params.eye.w ? 1.0f : 0.0f;
        const float shade = ambient + (1.0f - ambient) * std::max(dot(n, light), 0.0f) * lit;
        Vec3 e{}, b{};
        for (uint32_t i = 0; i < c.params.counts.z; ++i) {
          const uint32_t s = sample_texel(c, x, y, i);
          if (c.rsm_position[4 * size_t(s) + 3] == 0.0f) continue;
          const float k = bounce(c, px, n, xyz(&c.rsm_position[4 * size_t(s)]),
                                 xyz(&c.rsm_normal[4 * size_t(s)]));
          const Vec3 contribution = unorm(&c.rsm_albedo[4 * size_t(s)]) * k;
          e = e + contribution;
          if (masks[p] >> i & 1u) b = b + contribution;
        }
        const Vec3 rest = e - b;
        rgb = {albedo.x * (shade + rest.x), albedo.y * (shade + rest.y),
               albedo.z * (shade + rest.z)};
      }
      const float v[3] = {rgb.x, rgb.y, rgb.z};
      for (int k = 0; k < 3; ++k)
        out.pixels[4 * p + k] = uint8_t(std::lround(std::clamp(v[k], 0.0f, 1.0f) * 255.0f));
      out.pixels[4 * p + 3] = 255;
    }
  return out;
}

}  // namespace oit
