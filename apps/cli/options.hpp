// Command-line options that oitbench's subcommands and oitbench-view share: one definition of
// each, so both programs read and check them alike.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "harness/gpu.hpp"
#include "harness/passes.hpp"
#include "techniques/technique.hpp"

namespace oit::cli {

struct DeviceOptions {
  std::string device;
  bool validate = false;
  GpuOptions gpu() const {
    return {.device = device, .validation = validate, .features = technique_features()};
  }
};
void add_device_options(CLI::App& app, DeviceOptions& options);

struct ExtentOptions {
  uint32_t width = 1024, height = 768, samples = 1;
  Extent extent() const { return {width, height, samples}; }
};
void add_extent_options(CLI::App& app, ExtentOptions& options);

// What to look at: a scene spec, a technique (default: the reference) and its knobs.
struct SelectionOptions {
  std::string scene = "quads";
  std::string technique = reference_technique().name;
  std::vector<std::string> knobs;  // name=value
};
void add_selection_options(CLI::App& app, SelectionOptions& options);

}  // namespace oit::cli
