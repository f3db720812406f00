#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <stdexcept>
#include <string_view>

#include "techniques/technique.hpp"

namespace oit {

std::string Knob::text(int v) const {
  for (const auto& [n, value] : names)
    if (value == v) return n;
  return std::to_string(v);
}

bool Knob::accepts(int v) const {
  return (v >= min && v <= max) ||
         std::any_of(names.begin(), names.end(), [&](const auto& n) { return n.second == v; });
}

int Knob::parse(const std::string& text, const std::string& technique) const {
  for (const auto& [n, value] : names)
    if (n == text) return value;
  int value = 0;
  const char* end = text.data() + text.size();
  // from_chars leaves `value` at 0 when the number is past int's range: check its error.
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc() && ptr == end && accepts(value)) return value;
  std::vector<std::string> named;
  for (const auto& [n, v] : names) named.push_back(n);
  if (min > max)  // no integer range: only the names
    throw std::invalid_argument(fmt::format("knob {}={} of '{}': expected {}", name, text,
                                            technique, fmt::join(named, " or ")));
  throw std::invalid_argument(
      fmt::format("knob {}={} of '{}': expected an integer in [{}, {}]{}", name, text, technique,
                  min, max, named.empty() ? "" : fmt::format(" or {}", fmt::join(named, " or "))));
}

Knobs parse_knobs(const std::string& owner, const std::vector<Knob>& known,
                  const std::vector<std::string>& pairs) {
  Knobs knobs;
  for (const std::string& p : pairs) {
    const size_t eq = p.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == p.size())
      throw std::invalid_argument(fmt::format("--knob '{}' is not name=value", p));
    const std::string name = p.substr(0, eq);
    auto k =
        std::find_if(known.begin(), known.end(), [&](const Knob& kn) { return kn.name == name; });
    if (k == known.end()) {
      resolve_knobs(owner, known, {{name, 0}});  // throws, naming the knobs it has
    }
    // Twice is a mistake to say, not a choice to make silently (the last would win).
    if (knobs.count(name))
      throw std::invalid_argument(
          fmt::format("--knob {} is given twice ({}={} and {}): give it once", name, name,
                      k->text(knobs.at(name)), p));
    knobs[name] = k->parse(p.substr(eq + 1), owner);
  }
  return knobs;
}

Knobs parse_knobs(const TechniqueInfo& info, const std::vector<std::string>& pairs) {
  return parse_knobs(info.name, info.knobs, pairs);
}

std::string knob_text(const TechniqueInfo& info, const std::string& knob, int value) {
  for (const Knob& k : info.knobs)
    if (k.name == knob) return k.text(value);
  return std::to_string(value);
}

namespace {

std::vector<TechniqueInfo>& registry() {
  static std::vector<TechniqueInfo> techniques;
  return techniques;
}

}  // namespace

const std::vector<TechniqueInfo>& technique_registry() { return registry(); }

std::string to_string(TechniqueKind kind) {
  switch (kind) {
    case TechniqueKind::kExact:
      return "exact";
    case TechniqueKind::kApproximate:
      return "approximate";
    case TechniqueKind::kBaseline:
      return "baseline";
  }
  return "unknown";
}

bool TechniqueInfo::runs_at(uint32_t sample_count) const {
  return std::find(samples.begin(), samples.end(), sample_count) != samples.end();
}

bool TechniqueInfo::has_tag(const std::string& tag) const {
  return std::find(tags.begin(), tags.end(), tag) != tags.end();
}

const TechniqueInfo& reference_technique() {
  for (const TechniqueInfo& t : registry())
    if (t.has_tag("reference")) return t;
  throw std::logic_error("no technique is registered with the tag 'reference'");
}

const TechniqueInfo& baseline_technique() {
  for (const TechniqueInfo& t : registry())
    if (t.kind == TechniqueKind::kBaseline) return t;
  throw std::logic_error("no technique of kind baseline is registered");
}

std::vector<std::string> select_techniques(const std::string& selector) {
  std::vector<std::string> out;
  const auto starts = [&](std::string_view p) { return selector.rfind(p, 0) == 0; };
  for (const TechniqueInfo& t : registry()) {
    const bool chosen = selector == "*"   ? true
                        : starts("tag:")  ? t.has_tag(selector.substr(4))
                        : starts("kind:") ? to_string(t.kind) == selector.substr(5)
                                          : t.name == selector;
    if (chosen) out.push_back(t.name);
  }
  if (out.empty()) {
    if (starts("tag:") || starts("kind:") || selector == "*")
      throw std::invalid_argument(fmt::format("no technique matches '{}'", selector));
    find_technique(selector);  // throws, naming the known ones
  }
  return out;
}

bool register_technique(TechniqueInfo info) {
  auto& r = registry();
  if (info.lossless) resolve_knobs(info, *info.lossless);  // a registration error fails loudly
  for (const ErrorBound& b : info.error_bounds) resolve_knobs(info, b.knobs);
  for (const Requirement& n : info.needs) {
    if (n.knob.empty() != n.values.empty())
      throw std::logic_error(fmt::format(
          "technique '{}': a requirement names a knob and values, or neither", info.name));
    for (int v : n.values) resolve_knobs(info, {{n.knob, v}});
  }
  if ((info.kind == TechniqueKind::kApproximate) == info.error_bounds.empty())
    throw std::logic_error(fmt::format(
        "technique '{}': approximate techniques state error bounds, and only they", info.name));
  for (const TechniqueInfo& t : r)
    if (t.name == info.name)
      throw std::logic_error(fmt::format("technique '{}' is registered twice", info.name));
  auto at =
      std::lower_bound(r.begin(), r.end(), info.name,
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

Knobs resolve_knobs(const std::string& owner, const std::vector<Knob>& known, const Knobs& given) {
  Knobs out;
  for (const Knob& k : known) out[k.name] = k.value;
  for (const auto& [name, value] : given) {
    auto k =
        std::find_if(known.begin(), known.end(), [&](const Knob& kn) { return kn.name == name; });
    if (k == known.end()) {
      std::string names;
      for (const Knob& kn : known) names += (names.empty() ? "" : ", ") + kn.name;
      throw std::invalid_argument(fmt::format("'{}' has no knob '{}' (knobs: {})", owner, name,
                                              names.empty() ? "none" : names));
    }
    if (!k->accepts(value)) k->parse(std::to_string(value), owner);  // throws, naming both
    out[name] = value;
  }
  return out;
}

Knobs resolve_knobs(const TechniqueInfo& info, const Knobs& given) {
  return resolve_knobs(info.name, info.knobs, given);
}

}  // namespace oit
