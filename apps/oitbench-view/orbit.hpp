// The viewer's camera: an orbit about the scene camera's target (left drag turns it, scroll
// zooms), from which each frame's Camera is made.
#pragma once

#include <algorithm>
#include <cmath>

#include "scenes/scene.hpp"

namespace oit::view {

struct Orbit {
  Vec3 target;
  float yaw = 0, pitch = 0, distance = 1;
  Camera base;
  static Orbit from(const Camera& c) {
    Orbit o{.target = c.target, .base = c};
    const Vec3 d = c.eye - c.target;
    o.distance = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    o.yaw = std::atan2(d.x, d.z);
    o.pitch = std::asin(std::clamp(d.y / o.distance, -1.0f, 1.0f));
    return o;
  }
  Camera camera() const {
    Camera c = base;
    c.eye = target + Vec3{std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                          std::cos(pitch) * std::cos(yaw)} *
                         distance;
    return c;
  }
};

}  // namespace oit::view
