// The viewer proper: a window's loop over the harness's Runner (one session at a time), the
// orbit, the keys, and the panel's Controls. main.cpp opens the window and the device.
#pragma once

#include <string>
#include <vector>

#include "apps/cli/options.hpp"
#include "harness/gpu.hpp"

struct GLFWwindow;

namespace oit::view {

struct Options {
  cli::SelectionOptions selection;
  cli::ExtentOptions extent;
  cli::DeviceOptions device;
  std::string screenshot;
  int frames = 0;
  bool cycle = false;
  bool no_overlay = false;
  std::vector<std::string> controls;  // --control settings, applied before the first frame
};

// Runs the window's loop until it closes (or --frames, --cycle end it); the exit code.
int run_viewer(const Options& o, GLFWwindow* window, const Gpu& gpu);

}  // namespace oit::view
