#include "apps/cli/options.hpp"

namespace oit::cli {

void add_device_options(CLI::App& app, DeviceOptions& o) {
  app.add_option("--device", o.device,
                 "pick the Vulkan device whose name contains this (default: a discrete GPU, "
                 "else the first usable device, e.g. lavapipe)");
  app.add_flag("--validate", o.validate,
               "enable the Khronos validation layer with synchronization validation");
}

void add_extent_options(CLI::App& app, ExtentOptions& o) {
  app.add_option("--width", o.width, "image width in pixels")
      ->check(CLI::Range(1u, 16384u))
      ->capture_default_str();
  app.add_option("--height", o.height, "image height in pixels")
      ->check(CLI::Range(1u, 16384u))
      ->capture_default_str();
  app.add_option("--samples", o.samples,
                 "samples per pixel (MSAA); techniques that cannot say 'not supported'")
      ->check(CLI::IsMember({1u, 2u, 4u, 8u}))
      ->capture_default_str();
}

void add_selection_options(CLI::App& app, SelectionOptions& o) {
  app.add_option("--scene", o.scene, "scene spec, e.g. quads or layers:n=64 (see 'oitbench list')")
      ->capture_default_str();
  app.add_option("--technique", o.technique, "technique name (see 'oitbench list')")
      ->capture_default_str();
  app.add_option("--knob", o.knobs, "technique knob as name=value; repeatable");
}

}  // namespace oit::cli
