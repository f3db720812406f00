#include "run/results.hpp"

#include <cctype>
#include <map>

namespace oit {

nlohmann::json to_json(const DeviceInfo& d) {
  return {{"name", d.name},          {"type", d.type},           {"driver", d.driver},
          {"vulkan", d.api_version}, {"vendor_id", d.vendor_id}, {"device_id", d.device_id}};
}

nlohmann::json to_json(const DepthComplexity& c) {
  return {{"fragments", c.total},
          {"max", c.max},
          {"mean_covered", c.mean_covered()},
          {"covered_pixels", c.covered},
          {"histogram", c.histogram()}};
}

namespace {

nlohmann::json to_json(const MemoryReport& m) {
  nlohmann::json by_purpose = nlohmann::json::object();
  for (const auto& [purpose, bytes] : m.items)
    by_purpose[purpose] = by_purpose.value(purpose, 0ull) + bytes;
  return {{"total", m.total()}, {"by_purpose", by_purpose}};
}

}  // namespace

nlohmann::json to_json(const ImageError& e) {
  return {{"reference", reference_technique().name},
          {"rmse", e.rms},
          {"psnr", e.psnr},
          {"max", e.max},
          {"mean", e.mean},
          {"pixels_over", e.pixels_over},
          {"fraction_over", e.fraction_over},
          {"threshold", e.threshold}};
}

namespace {

// Values as users write them: a knob's name (e.g. "auto") where it has one, else the number.
nlohmann::json knobs_json(const std::string& technique, const Knobs& knobs) {
  const TechniqueInfo& info = find_technique(technique);
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, value] : knobs) {
    const std::string text = knob_text(info, name, value);
    out[name] = text == std::to_string(value) ? nlohmann::json(value) : nlohmann::json(text);
  }
  return out;
}

}  // namespace

std::map<std::string, double> result_counters(const Result& r) {
  std::map<std::string, double> c;
  c["gpu_ms"] = r.gpu_ms;
  c["technique_ms"] = r.technique_ms;
  c["cpu_ms"] = r.cpu_ms;
  c["fps"] = r.gpu_ms > 0 ? 1000.0 / r.gpu_ms : 0.0;
  for (const PassTime& p : r.passes) c["pass_" + counter_name(p.name) + "_ms"] = p.ms;
  c["pass_untimed_ms"] = r.untimed_ms;  // the frame clock less every named pass
  c["bytes"] = double(r.memory.total());
  for (const auto& [purpose, bytes] : r.memory.items)
    c["bytes_" + counter_name(purpose)] += double(bytes);
  c["bytes_shared"] = double(r.shared_memory.total());  // scene and frame targets (MSAA ones too)
  c["bytes_per_fragment"] =
      r.stats.stored ? double(r.memory.total()) / double(r.stats.stored) : 0.0;
  // What the stored fragments and the per-pixel state occupy, beside what was allocated.
  c["bytes_needed"] = double(r.needed_bytes());
  c["needed_bytes_per_fragment"] =
      r.stats.stored ? double(r.needed_bytes()) / double(r.stats.stored) : 0.0;
  c["fragments"] = double(r.scene_stats.fragments);
  c["stored"] = double(r.stats.stored);
  c["dropped"] = double(r.stats.dropped);
  c["unordered"] = double(r.stats.unordered);
  c["passes"] = double(r.stats.passes);
  c["triangles"] = double(r.scene_stats.triangles_opaque + r.scene_stats.triangles_transparent);
  c["triangles_transparent"] = double(r.scene_stats.triangles_transparent);
  c["max_depth_complexity"] = double(r.scene_stats.max_depth_complexity);
  c["mean_depth_complexity"] = r.scene_stats.mean_depth_complexity;
  c["covered_pixels"] = double(r.scene_stats.covered_pixels);
  if (const auto& o = r.scene_stats.order_sensitivity) {
    // The scene's, not the technique's: how far unsorted blending is from the reference.
    c["order_sensitivity_rmse"] = o->rms;
    c["order_sensitivity_frac_over"] = o->fraction_over;
  }
  if (r.error) {
    c["rmse"] = r.error->rms;
    c["psnr"] = r.error->psnr;
    c["max_error"] = r.error->max;
    c["frac_over_2_255"] = r.error->fraction_over;
  }
  return c;
}

nlohmann::json to_json(const Result& r) {
  nlohmann::json passes = nlohmann::json::array();
  for (const PassTime& p : r.passes) passes.push_back({{"name", p.name}, {"ms", p.ms}});
  nlohmann::json counters = nlohmann::json::object();
  for (const auto& [name, value] : r.stats.counters) counters[name] = value;
  // The numbers once, flat (result_counters); beside them what is not one number: the passes in
  // order under the technique's names, memory by purpose, the depth histogram.
  return {
      {"scene", r.scene},
      {"technique", r.technique},
      {"knobs", knobs_json(r.technique, r.knobs)},
      {"extent",
       {{"width", r.extent.width}, {"height", r.extent.height}, {"samples", r.extent.samples}}},
      {"device", to_json(r.device)},
      {"frames", r.frames},
      {"measurements", result_counters(r)},
      {"reference", r.error ? nlohmann::json(reference_technique().name) : nlohmann::json()},
      {"passes", passes},
      {"memory", to_json(r.memory)},
      {"shared_memory", to_json(r.shared_memory)},
      {"counters", counters},  // the technique's own (merged, nodes_removed, ...)
      {"depth_histogram", r.scene_stats.depth_histogram},
  };
}

nlohmann::json to_json(const TechniqueInfo& t) {
  nlohmann::json knobs = nlohmann::json::array();
  for (const Knob& k : t.knobs)
    knobs.push_back({{"names", std::map<std::string, int>(k.names.begin(), k.names.end())},
                     {"name", k.name},
                     {"default", k.value},
                     {"min", k.min},
                     {"max", k.max},
                     {"help", k.help},
                     {"sweep", k.sweep}});
  nlohmann::json bounds = nlohmann::json::array();
  for (const ErrorBound& b : t.error_bounds)
    bounds.push_back({{"scene", b.scene},
                      {"rmse", b.rmse},
                      {"over", b.over},
                      {"knobs", knobs_json(t.name, resolve_knobs(t, b.knobs))}});
  nlohmann::json needs = nlohmann::json::array();
  for (const Requirement& r : t.needs)
    needs.push_back({{"feature", r.feature.name},
                     {"setting", requirement_setting(t, r)},
                     {"reason", requirement_reason(t, r)}});
  return {{"name", t.name},
          {"summary", t.summary},
          {"paper", t.paper},
          {"kind", to_string(t.kind)},
          {"tags", t.tags},
          {"knobs", knobs},
          {"lossless", t.lossless ? nlohmann::json(*t.lossless) : nlohmann::json()},
          {"passes", t.passes},
          {"samples", t.samples},
          {"needs", needs},
          {"error_bounds", bounds},
          {"trained_on", t.trained_on}};
}

nlohmann::json technique_registry_json() {
  nlohmann::json out = nlohmann::json::array();
  for (const TechniqueInfo& t : technique_registry()) out.push_back(to_json(t));
  return out;
}

}  // namespace oit
