// oitbench bench: one Google Benchmark per suite entry, timed with manual time set to the GPU
// frame time from timestamps, with oitbench's measurements as counters.
#pragma once

#include <chrono>

#include "bench/suite.hpp"
#include "harness/gpu.hpp"

namespace oit {

struct BenchOutput {
  // The results file (--benchmark_out, JSON only): journaled entry by entry, written through a
  // temporary file (bench/results_file.hpp). Empty: results go to the display only.
  std::string results;
  bool resume = false;  // continue from the results' journal, skipping what it holds
  // With `artifacts` set, also writes each entry's image, and each scene's reference image and
  // depth complexity (16-bit PNG), to that folder with a manifest.json naming them: what the
  // report's gallery and layers charts draw from.
  std::string artifacts;
};

// One session's warm-up (Suite::warmup, Suite::warmup_ms): `frames` discarded frames, then more
// until `ms` of wall time has passed since the first. `render` draws one discarded frame.
template <class Render>
void warm_up(int frames, double ms, Render render) {
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) render();
  if (frames == 0)
    return;  // a suite that asks for no warm-up (temporal: its first frame) gets none
  while (
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() <
      ms)
    render();
}

// Registers every entry of the suite and runs them with Google Benchmark, which takes its own
// flags from argv (--benchmark_filter, --benchmark_repetitions, ...). SIGINT and SIGTERM stop
// the run after the entry in flight (a second one stops it at once); what finished is written,
// marked incomplete. Returns the process exit code: 0, or 128 + the signal when stopped.
int run_benchmarks(const Gpu& gpu, const Suite& suite, int argc, char** argv,
                   const BenchOutput& output);

}  // namespace oit
