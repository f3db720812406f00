// oitbench bench: one Google Benchmark per suite entry, timed with manual time set to the GPU
// frame time from timestamps, with oitbench's measurements as counters.
#pragma once

#include "bench/suite.hpp"
#include "harness/gpu.hpp"

namespace oit {

// Registers every entry of the suite and runs them with Google Benchmark, which takes its own
// flags from argv (--benchmark_filter, --benchmark_repetitions, --benchmark_out, ...).
// Returns the process exit code.
int run_benchmarks(const Gpu& gpu, const Suite& suite, int argc, char** argv);

}  // namespace oit
