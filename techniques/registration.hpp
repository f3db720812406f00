// The registration that names a technique (TechniqueInfo, OIT_REGISTER_TECHNIQUE) and the
// registry the CLI, suites, reports and tests read: kinds, error bounds, samples, needs.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "harness/knobs.hpp"
#include "techniques/interface.hpp"
#include "techniques/requirements.hpp"

namespace oit {

// Exact: composites every fragment in depth order where it loses nothing (counted where it
// does); approximate: bounded memory, an error it reports; baseline: not OIT, for comparison.
enum class TechniqueKind { kExact, kApproximate, kBaseline };
std::string to_string(TechniqueKind kind);

// An approximate technique's stated accuracy on one scene, at its default knobs or those given,
// at the tests' extent (tests/technique_approximate.cpp holds it to this; the report judges
// entries of that scene and knobs by it).
struct ErrorBound {
  std::string scene;  // a scene spec
  double rmse;        // at most
  double over;        // fraction of pixels off by more than 2/255, at most
  Knobs knobs = {};   // knobs set otherwise than the defaults
};

// Where a technique that runs at several sample counts takes one only: at these values of a
// knob, and why (as a Requirement says what a knob value needs of the device).
struct SampleLimit {
  std::string knob;
  std::vector<int> values;
  std::string why;
};

// The registration: everything the CLI, suites, reports and tests know of a technique.
struct TechniqueInfo {
  std::string name;
  std::string summary;
  std::string paper;  // where the method comes from
  TechniqueKind kind = TechniqueKind::kExact;
  // Selectable in suites as "tag:NAME": talk (a row of the talk's table), extra, peeling,
  // arrays, lists, blended, stochastic, interlock; "reference" marks the technique every image
  // is compared with.
  std::vector<std::string> tags;
  std::vector<Knob> knobs;
  // The knob setting under which it loses nothing, where one exists (exact techniques).
  std::optional<Knobs> lossless;
  // Its timed passes, in order; "peel *" stands for "peel 0", "peel 1", ...
  std::vector<std::string> passes;
  std::vector<uint32_t> samples = {1};  // sample counts it runs at (others: UnsupportedError)
  std::string one_sample_why = {};      // with samples {1}: why one sample only
  std::vector<SampleLimit> one_sample_at = {};  // knob values at which it takes one sample
  std::vector<Requirement> needs = {};          // device features it needs
  // Approximate techniques: the error each stated scene stays within (at least one). Exact and
  // baseline techniques have none: exact ones match the reference where they lose nothing.
  std::vector<ErrorBound> error_bounds = {};
  // A learned technique: the scene specs its weights were fit to. The report marks a scene of
  // one of their kinds (the name before ':') as trained on; its error is judged on the others.
  std::vector<std::string> trained_on = {};
  std::function<std::unique_ptr<Technique>()> create;
  bool has_tag(const std::string& tag) const;
  bool runs_at(uint32_t sample_count) const;  // one of `samples`
  // Empty where it runs at `sample_count` with `knobs` (resolved); else "not supported at N
  // samples: WHY", what the harness refuses the run with (UnsupportedError) before allocate.
  std::string sample_refusal(uint32_t sample_count, const Knobs& knobs) const;
};

const std::vector<TechniqueInfo>& technique_registry();        // sorted by name
const TechniqueInfo& find_technique(const std::string& name);  // throws std::invalid_argument
// The technique tagged "reference" (exactly one), and its kind's baseline (the first registered
// technique of kind baseline, which order sensitivity measures).
const TechniqueInfo& reference_technique();
const TechniqueInfo& baseline_technique();
// Technique names a suite's selector means: "*" (all), "tag:NAME", "kind:NAME" or a name.
std::vector<std::string> select_techniques(const std::string& selector);
bool register_technique(TechniqueInfo info);
// Fills defaults, rejects unknown knobs and values out of range (std::invalid_argument).
Knobs resolve_knobs(const TechniqueInfo& info, const Knobs& given);
// "name=value" pairs (the --knob options) of a technique, values numbers or the knob's names;
// throws std::invalid_argument on bad syntax, unknown knobs and values.
Knobs parse_knobs(const TechniqueInfo& info, const std::vector<std::string>& pairs);
// The value's text (its name where it has one) of a technique's knob.
std::string knob_text(const TechniqueInfo& info, const std::string& knob, int value);
// A requirement's knob setting as users write it ("storage=16", "page=2|4|8"); "" for all.
std::string requirement_setting(const TechniqueInfo& info, const Requirement& r);
// "no FEATURE, which WHY needs": why the device cannot run the setting.
std::string requirement_reason(const TechniqueInfo& info, const Requirement& r);
// The first requirement of `info` at `knobs` (resolved) and `samples` that `gpu` lacks, or null.
const Requirement* unmet_requirement(const TechniqueInfo& info, const Knobs& knobs,
                                     uint32_t samples, const Gpu& gpu);
// Every requirement of `info` that `gpu` lacks, at any setting.
std::vector<const Requirement*> unmet_requirements(const TechniqueInfo& info, const Gpu& gpu);
// The Gpu features the registered techniques' requirements name, each once: what the apps and
// tests ask a Gpu to enable (GpuOptions::features).
std::vector<Feature> technique_features();

}  // namespace oit

#define OIT_TECHNIQUE_CONCAT2(a, b) a##b
#define OIT_TECHNIQUE_CONCAT(a, b) OIT_TECHNIQUE_CONCAT2(a, b)
// OIT_REGISTER_TECHNIQUE(LinkedList, {.name = "linked-list", .summary = "...", ...}): a
// TechniqueInfo whose `create` (when not given) makes a Class.
// __COUNTER__, not __LINE__: a unity build puts several techniques' files in one unit.
#define OIT_REGISTER_TECHNIQUE(Class, ...)                                         \
  static const bool OIT_TECHNIQUE_CONCAT(oit_technique_registered_, __COUNTER__) = \
      ::oit::register_technique(::oit::with_factory<Class>(::oit::TechniqueInfo __VA_ARGS__))

namespace oit {
template <class Class>
TechniqueInfo with_factory(TechniqueInfo info) {
  if constexpr (std::is_default_constructible_v<Class>)
    if (!info.create) info.create = [] { return std::unique_ptr<Technique>(new Class()); };
  if (!info.create) throw std::logic_error(info.name + ": a variant with arguments needs .create");
  return info;
}
}  // namespace oit
