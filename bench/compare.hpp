// oitbench compare: regression check between two Google Benchmark JSON files from
// oitbench bench. Time regresses past a ratio of medians over repetitions; image error, dropped
// fragments and memory regress on any increase beyond a tiny epsilon.
#pragma once

#include <iosfwd>
#include <string>

namespace oit {

struct CompareTolerances {
  double time_ratio = 1.5;   // new / base GPU time allowed
  double time_floor_ms = 0;  // and a rise of at most this many ms is never a regression
  double error = 1e-6;       // allowed rise in rmse, max error and fraction over 2/255
  double memory = 0;         // allowed relative rise in bytes
  // Judge each entry's time ratio against the median ratio of all entries (the machine's speed
  // this run) rather than against 1: a noisy or slower machine moves every entry alike.
  bool relative = false;
};

// Prints a table; returns 0 when nothing regressed, 1 otherwise. Throws std::runtime_error on
// unreadable input.
int compare_results(const std::string& base_path, const std::string& new_path,
                    const CompareTolerances& tol, std::ostream& out);

}  // namespace oit
