// The talk's second half, a workload beside the transparency techniques (not one of them): one
// frame renders a G-buffer from the camera and a reflective shadow map (RSM) from the light,
// rebuilds a 3D grid whose cells hold linked lists of the blocker triangles (the fragment lists'
// primitive), gathers one-bounce light from RSM samples at each pixel, casts a shadow ray through
// the grid for each (pixel, sample) pair and takes the blocked light away. Six timed passes:
// gbuffer, rsm, grid build, indirect, rays, composite.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "harness/image.hpp"
#include "harness/knobs.hpp"
#include "harness/memory.hpp"
#include "harness/pass_timer.hpp"
#include "harness/scene_gpu.hpp"
#include "scenes/scene.hpp"
#include "shaders/shadowing/interface.h"
#include "shadowing/capture.hpp"

namespace oit {

inline constexpr const char* kShadowWorkload = "shadow";
// grid (cells along the grid's longest side), rsm (texels a side), samples (RSM samples per
// pixel), ray (the ray length bound, percent of the scene's diagonal; 100: none), nodes (the node
// pool, in thousands; auto sizes it from the blockers' cell overlaps).
const std::vector<Knob>& shadow_knobs();
// The frame's passes in the order it records them, as a technique's registration names its own:
// results files say so in their context (oitbench_workloads), for the report's order; a test
// holds the frame to it.
const std::vector<std::string>& shadow_passes();

// A catalog scene made ready for shadowing: its floor replaced by a room (a floor and two walls
// that receive light and bounce it), every other mesh a blocker.
struct ShadowScene {
  Scene scene;
  std::vector<size_t> blockers;  // mesh indices
  std::vector<Mesh> resting;     // the blockers as built, which animation turns
  Vec3 pivot;                    // animation turns the blockers about the vertical through it
  Bounds grid;                   // the box the grid covers: the blockers, or all they sweep
  size_t blocker_triangles() const;
};
// `animated`: the grid covers the blockers turned any amount (the cylinder they sweep).
ShadowScene make_shadow_scene(Scene scene, bool animated);
// The blockers turned by `radians` from rest about the pivot.
void turn_blockers(ShadowScene& s, float radians);
// The blockers' corners, three per triangle (w = 1): what the grid build reads.
std::vector<shaderio::vec4> blocker_corners(const ShadowScene& s);

struct ListStats {
  uint64_t cells = 0, occupied = 0;  // cells in the grid; those with a non-empty list
  double mean = 0;                   // list length, mean over occupied cells
  uint32_t max = 0;
  std::vector<uint64_t> histogram;  // [0]: empty; [i > 0]: lengths in [2^(i-1), 2^i)
};

struct ShadowFrame {
  std::vector<PassTime> passes;
  double frame_ms = 0, untimed_ms = 0, cpu_ms = 0;
};

struct ShadowResult {
  std::string scene;
  Knobs knobs;  // every knob, defaults filled in
  Extent extent;
  DeviceInfo device;
  int animate_degrees = 0, frames = 0;
  std::vector<PassTime> passes;  // median ms per pass, in frame order
  double gpu_ms = 0, untimed_ms = 0, cpu_ms = 0;
  MemoryReport memory;
  uint64_t triangles = 0, blocker_triangles = 0;
  // Observed on the GPU in the last frame.
  uint64_t triangles_inserted = 0, cell_entries = 0, node_capacity = 0, nodes_dropped = 0;
  uint64_t rays_cast = 0, rays_blocked = 0, tri_tests = 0, cells_visited = 0;
  uint64_t pixels_unfinished = 0;  // pixels whose rays did not all finish (shaders/shadowing)
  ListStats lists;                 // walked on the CPU from the last frame's grid
  uint32_t grid_dims[3] = {0, 0, 0};
  ImageRGBA8 image;  // the final lighting
  double pass_ms(const std::string& name) const;
  double rays_per_s() const;       // rays cast over the rays pass
  double triangles_per_s() const;  // triangles inserted over the grid build pass
  // Every number above as (name, value): the bench counters and `shadow --json`.
  std::vector<std::pair<std::string, double>> counters() const;
};

class ShadowSession {
 public:
  // Throws std::invalid_argument for bad knobs or extents, DeviceError past a device limit.
  ShadowSession(const Gpu& gpu, ShadowScene scene, const Knobs& knobs, Extent extent,
                int animate_degrees = 0);
  ~ShadowSession();
  ShadowFrame render(bool read_back);
  // Turns the blockers (untimed, between frames: the geometry is uploaded again outside the
  // frame; the grid is rebuilt from it inside the next one).
  void animate(float radians);
  ShadowResult finish(const std::vector<ShadowFrame>& frames);
  // The last frame's parts, each composited again untimed: direct, indirect, blocked, difference.
  std::vector<std::pair<std::string, ImageRGBA8>> views();
  ImageRGBA8 view(const std::string& name);  // one of them
  // The image of the last frame read back (render(true)).
  const ImageRGBA8& image() const;
  ShadowCapture capture();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct ShadowRequest {
  std::string scene;
  Knobs knobs;
  Extent extent{512, 384, 1};
  int warmup = 1, frames = 3;
  int animate_degrees = 0;  // per frame
};
// Warm-up, timed frames (each turned by animate_degrees first), the last read back; with
// `views`, also the last frame's parts (ShadowSession::views).
ShadowResult run_shadow(const Gpu& gpu, const ShadowRequest& request,
                        std::vector<std::pair<std::string, ImageRGBA8>>* views = nullptr);

}  // namespace oit
