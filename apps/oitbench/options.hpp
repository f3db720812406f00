// Command-line options shared by the oitbench subcommands.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "harness/frame.hpp"
#include "harness/gpu.hpp"
#include "techniques/technique.hpp"

namespace oit::cli {

struct DeviceOptions {
  std::string device;
  bool validate = false;
  GpuOptions gpu() const { return {.device = device, .validation = validate}; }
};
void add_device_options(CLI::App& app, DeviceOptions& options);

struct ExtentOptions {
  uint32_t width = 1024, height = 768, samples = 1;
  Extent extent() const { return {width, height, samples}; }
};
void add_extent_options(CLI::App& app, ExtentOptions& options);

void setup_list(CLI::App& app);
void setup_render(CLI::App& app);
void setup_info(CLI::App& app);
void setup_bench(CLI::App& app, int& exit_code);  // bench and compare
void setup_report(CLI::App& app);

}  // namespace oit::cli
