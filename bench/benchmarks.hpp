// oitbench bench: one Google Benchmark per suite entry, timed with manual time set to the GPU
// frame time from timestamps, with oitbench's measurements as counters.
#pragma once

#include "bench/suite.hpp"
#include "harness/gpu.hpp"

namespace oit {

// Registers every entry of the suite and runs them with Google Benchmark, which takes its own
// flags from argv (--benchmark_filter, --benchmark_repetitions, --benchmark_out, ...).
// Returns the process exit code.
// With `artifacts` set, also writes each entry's image, and each scene's reference image and
// depth complexity (16-bit PNG), to that folder with a manifest.json naming them: what the
// report's gallery and layers charts draw from.
int run_benchmarks(const Gpu& gpu, const Suite& suite, int argc, char** argv,
                   const std::string& artifacts = "");

}  // namespace oit
