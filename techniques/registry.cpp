#include "techniques/technique.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include <fmt/format.h>

namespace oit {

Knobs parse_knobs(const std::vector<std::string>& pairs) {
  Knobs knobs;
  for (const std::string& p : pairs) {
    const size_t eq = p.find('=');
    int value = 0;
    const char* begin = eq == std::string::npos ? nullptr : p.data() + eq + 1;
    const char* end = p.data() + p.size();
    if (eq == std::string::npos || eq == 0 || begin == end)
      throw std::invalid_argument(fmt::format("--knob '{}' is not name=integer", p));
    // from_chars leaves `value` at 0 when the number is past int's range: check its error.
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range)
      throw std::invalid_argument(fmt::format("--knob '{}': the value is out of range", p));
    if (ec != std::errc() || ptr != end)
      throw std::invalid_argument(fmt::format("--knob '{}' is not name=integer", p));
    knobs[p.substr(0, eq)] = value;
  }
  return knobs;
}

Knob per_pixel_resolve_knob() {
  return {"per_pixel_resolve", 0, 0, 1,
          "at samples > 1: 0 resolves per sample, 1 once per pixel averaging the samples"};
}

std::string resolve_shader(const Gpu& gpu, const TechniqueSetup& setup, const std::string& folder) {
  if (setup.extent.samples == 1) return folder + "/resolve.frag";
  if (setup.knobs.at("per_pixel_resolve") != 0) return folder + "/resolve_pixel.frag";
  if (!gpu.physical().getFeatures().sampleRateShading)
    throw DeviceError(fmt::format("per-sample resolve needs sampleRateShading, which {} lacks "
                                  "(per_pixel_resolve=1 does without)", gpu.info().name));
  return folder + "/resolve_sample.frag";
}

void require_single_sample(const TechniqueSetup& setup, const std::string& why) {
  if (setup.extent.samples > 1)
    throw UnsupportedError(fmt::format("not supported at {} samples: {}", setup.extent.samples, why));
}
namespace {

std::vector<TechniqueInfo>& registry() {
  static std::vector<TechniqueInfo> techniques;
  return techniques;
}

}  // namespace

const std::vector<TechniqueInfo>& technique_registry() { return registry(); }

bool register_technique(TechniqueInfo info) {
  auto& r = registry();
  auto at = std::lower_bound(r.begin(), r.end(), info.name,
                             [](const TechniqueInfo& t, const std::string& n) { return t.name < n; });
  r.insert(at, std::move(info));
  return true;
}

const TechniqueInfo& find_technique(const std::string& name) {
  for (const TechniqueInfo& t : registry())
    if (t.name == name) return t;
  std::string known;
  for (const TechniqueInfo& t : registry()) known += (known.empty() ? "" : ", ") + t.name;
  throw std::invalid_argument(fmt::format("unknown technique '{}' (known: {})", name, known));
}

Knobs resolve_knobs(const TechniqueInfo& info, const Knobs& given) {
  Knobs out;
  for (const Knob& k : info.knobs) out[k.name] = k.value;
  for (const auto& [name, value] : given) {
    auto k = std::find_if(info.knobs.begin(), info.knobs.end(),
                          [&](const Knob& kn) { return kn.name == name; });
    if (k == info.knobs.end()) {
      std::string known;
      for (const Knob& kn : info.knobs) known += (known.empty() ? "" : ", ") + kn.name;
      throw std::invalid_argument(fmt::format("technique '{}' has no knob '{}' (knobs: {})",
                                              info.name, name, known.empty() ? "none" : known));
    }
    if (value < k->min || value > k->max)
      throw std::invalid_argument(fmt::format("knob {}={} is outside [{}, {}] for '{}'", name,
                                              value, k->min, k->max, info.name));
    out[name] = value;
  }
  return out;
}

std::string knob_string(const Knobs& knobs) {
  std::string s;
  for (const auto& [name, value] : knobs) s += fmt::format("{}{}:{}", s.empty() ? "" : "/", name, value);
  return s;
}

}  // namespace oit
