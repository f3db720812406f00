// Results as JSON: one object per run, the fields `render --json` prints, and the one
// flattening of a result into named numbers that the benchmark runner turns into counters.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "run/run.hpp"

namespace oit {

// A result's measurements by the names bench's counters, the history and the report read
// (gpu_ms, pass_<name>_ms, bytes_<purpose>, stored, dropped, rmse, frac_over_2_255, ...):
// renaming one loses its history. `render --json` prints the same under "measurements".
std::map<std::string, double> result_counters(const Result& result);

nlohmann::json to_json(const Result& result);
nlohmann::json to_json(const DeviceInfo& device);
nlohmann::json to_json(const DepthComplexity& complexity);
nlohmann::json to_json(const ImageError& error);  // `info --json`'s order sensitivity
// The registration (`list --json`, and results files' context "oitbench_techniques").
nlohmann::json to_json(const TechniqueInfo& technique);
nlohmann::json technique_registry_json();

}  // namespace oit
