// Benchmark suites: data files under suites/ (embedded at build time) or a path to one. A suite
// lists groups; each group is the product of its scenes, techniques, extents and knob sets.
#pragma once

#include <string>
#include <vector>

#include "harness/passes.hpp"
#include "techniques/technique.hpp"

namespace oit {

struct BenchEntry {
  std::string scene, technique;
  Knobs knobs;  // as the suite gives them; the rest take their defaults
  Extent extent;
  // Every timed frame in another submission order (Session::reshuffle, untimed, before it),
  // each read back: the entry measures flicker (its group's "reshuffle": true).
  bool reshuffle = false;
  // A slow camera path: the timed frames orbit the scene's camera by this many degrees in all,
  // each against its own reference (its group's "orbit"); 0: a still camera. Named "/orbit:D".
  int orbit_degrees = 0;
  // A workload that is not a technique ("shadow": shadowing/), in place of `technique`; its
  // knobs are the workload's. Its group's "animate": degrees the geometry turns each frame.
  std::string workload;
  int animate_degrees = 0;
  // scene/technique[/knob:value...]/WIDTHxHEIGHT, e.g. teapot/freepipe/k:8/1024x768; a
  // workload's: scene/shadow[/knob:value...][/animate:D]/WIDTHxHEIGHT
  std::string name() const;
};

struct Suite {
  std::string name, description;
  int frames = 5, warmup = 1;  // timed iterations and discarded frames per entry
  // After the warm-up frames (at least one), discarded frames go on until this much wall time has
  // passed: a GPU left idle while an entry is prepared lowers its clocks, and a few frames do not
  // raise them (the H200's unchanged opaque pass read 0.2 to 1.2 ms from entry to entry without).
  double warmup_ms = 0;
  std::vector<BenchEntry> entries;  // sorted by scene and extent, so scenes upload once
  std::string shard;                // "K/N" when this is one shard of the suite (shard_suite)
};

// By name (suites/<name>.json) or by path to a .json file. Throws std::invalid_argument naming
// the problem: unknown suite, malformed JSON, unknown scene, technique or knob.
Suite load_suite(const std::string& name_or_path);
std::vector<std::string> suite_names();

// Shard K of N (1 <= K <= N, from "K/N"): the suite's entries i with i mod N == K - 1, so N
// machines each run one and together run every entry once, deterministically. Throws
// std::invalid_argument for a spec that is not K/N in range.
Suite shard_suite(Suite suite, const std::string& spec);

}  // namespace oit
