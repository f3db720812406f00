// The registration is the single description of a technique: what it declares (passes, sample
// counts, lossless knobs, sweeps) is checked against what it does, for every technique, so a
// new one is covered without being named here.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "bench/suite.hpp"
#include "tests/gpu_test.hpp"

namespace oit::test::registry {
namespace {

// "peel *" matches "peel 0", "peel 1", ...
bool pass_matches(const std::string& declared, const std::string& name) {
  if (declared.size() > 2 && declared.ends_with(" *"))
    return name.rfind(declared.substr(0, declared.size() - 1), 0) == 0;
  return declared == name;
}

TEST_F(GpuTest, EveryTechniqueRecordsThePassesItRegistersAndNothingOutside) {
  size_t ran = 0;
  for (const TechniqueInfo& t : technique_registry()) {
    Result r;
    try {
      r = runner().run({.scene = "quads",
                        .technique = t.name,
                        .extent = {64, 48},
                        .warmup = 0,
                        .frames = 1,
                        .compare = false});
    } catch (const DeviceError& e) {  // a feature this device lacks (interlock on lavapipe)
      EXPECT_TRUE(std::string(e.what()).starts_with("not supported")) << t.name << ": " << e.what();
      EXPECT_NE(unmet_requirement(t, resolve_knobs(t, {}), 1, gpu()), nullptr)
          << t.name << " refuses what its registration does not say it needs: " << e.what();
      continue;
    }
    ++ran;
    ASSERT_FALSE(r.passes.empty()) << t.name;
    EXPECT_EQ(r.passes.front().name, "opaque") << t.name;  // the harness's
    // Every command of the frame lies in a pass: the passes split the frame clock.
    double sum = 0;
    for (const PassTime& p : r.passes) sum += p.ms;
    EXPECT_EQ(r.untimed_ms, 0.0) << t.name;
    EXPECT_NEAR(sum, r.gpu_ms, 1e-6 * r.gpu_ms) << t.name;
    for (size_t i = 1; i < r.passes.size(); ++i)
      EXPECT_TRUE(
          std::any_of(t.passes.begin(), t.passes.end(),
                      [&](const std::string& d) { return pass_matches(d, r.passes[i].name); }))
          << t.name << " records '" << r.passes[i].name << "', which it does not register";
    for (const std::string& d : t.passes)
      EXPECT_TRUE(std::any_of(r.passes.begin(), r.passes.end(),
                              [&](const PassTime& p) { return pass_matches(d, p.name); }) ||
                  d == "readback wait")  // only when a frame decides midway
          << t.name << " registers '" << d << "' but did not record it";
  }
  EXPECT_GT(ran, technique_registry().size() / 2) << "most techniques run everywhere";
}

// What a registration says a technique needs is what the runner holds it to: each setting that
// needs a feature runs where the device has it and is refused, naming it, where the device has
// not (what `oitbench list` marks).
TEST_F(GpuTest, EverySettingThatNeedsAFeatureRunsExactlyWhereTheDeviceHasIt) {
  size_t settings = 0, refused = 0;
  for (const TechniqueInfo& t : technique_registry())
    for (const Requirement& need : t.needs)
      for (size_t i = 0; i < std::max<size_t>(1, need.values.size()); ++i) {
        const Knobs knobs = need.knob.empty() ? Knobs{} : Knobs{{need.knob, need.values[i]}};
        const std::string what =
            t.name +
            (need.knob.empty() ? "" : " " + need.knob + "=" + std::to_string(knobs.at(need.knob)));
        const bool has = need.feature.present(gpu());
        ++settings;
        try {
          runner().run({.scene = "quads",
                        .technique = t.name,
                        .knobs = knobs,
                        .extent = {64, 48, need.multisampled ? 4u : 1u},
                        .warmup = 0,
                        .frames = 1,
                        .compare = false});
          EXPECT_TRUE(has) << what << " ran without " << need.feature.name;
        } catch (const DeviceError& e) {
          ++refused;
          EXPECT_FALSE(has) << what << ": " << e.what();
          EXPECT_EQ(std::string(e.what()), "not supported: " + requirement_reason(t, need)) << what;
        }
      }
  std::cout << settings << " settings that need a feature, " << refused << " refused here\n";
  EXPECT_GE(settings, 5u);  // interlock (mlab, adaptive, storage=16), 64-bit atomics, samples
}

// The device features a registration names are all its technique uses: on a device that
// enables those alone (none that another technique names), it runs at its defaults, at 4
// samples where it takes them, at each knob's end and named values one knob at a time,
// and at each value a need names, validation-clean; where the device lacks a feature, it is
// refused by that need.
TEST(Registry, EachTechniqueRunsOnTheFeaturesItNamesAlone) {
  size_t runs = 0;
  for (const TechniqueInfo& t : technique_registry()) {
    std::vector<Feature> own;
    for (const Requirement& r : t.needs)
      if (r.feature.enables) own.push_back(*r.feature.enables);
    const Gpu alone(gpu_options(own));
    Runner runner(alone);
    std::vector<std::pair<Knobs, uint32_t>> settings{{{}, 1}};
    if (t.runs_at(4)) settings.push_back({{}, 4});
    for (const Knob& k : t.knobs) {
      // Its ends (not of absolute counts: node_capacity) and names; the sweeps between are
      // sizes, the same code (and a resolve family's run compiles for seconds on lavapipe).
      std::vector<int> values;
      if (k.min <= k.max && k.max - k.min <= 256) values = {k.min, k.max};
      for (const auto& [name, v] : k.names) values.push_back(v);
      for (int v : values) settings.push_back({{{k.name, v}}, 1});
    }
    for (const Requirement& r : t.needs)
      for (int v : r.values) settings.push_back({{{r.knob, v}}, r.multisampled ? 4u : 1u});
    for (const auto& [knobs, samples] : settings) {
      const std::string what = fmt::format("{} {} at {} samples", t.name, knobs, samples);
      try {
        runner.run({.scene = "quads",
                    .technique = t.name,
                    .knobs = knobs,
                    .extent = {64, 48, samples},
                    .warmup = 0,
                    .frames = 1,
                    .compare = false});
        ++runs;
      } catch (const UnsupportedError&) {  // a sample count or knob value it does not take
      } catch (const DeviceError& e) {
        EXPECT_NE(unmet_requirement(t, resolve_knobs(t, knobs), samples, alone), nullptr)
            << what << " refuses what its registration does not say it needs: " << e.what();
      }
    }
    EXPECT_EQ(alone.validation_messages(), 0u)
        << t.name << " uses a device feature its registration does not name (printed above)";
  }
  EXPECT_GT(runs, technique_registry().size());
}

TEST(Registry, DescribesEveryTechniqueCompletely) {
  size_t references = 0;
  for (const TechniqueInfo& t : technique_registry()) {
    EXPECT_FALSE(t.summary.empty()) << t.name;
    EXPECT_FALSE(t.passes.empty()) << t.name;
    EXPECT_TRUE(t.runs_at(1)) << t.name;
    if (t.kind != TechniqueKind::kBaseline) {
      EXPECT_FALSE(t.paper.empty()) << t.name;
    }
    for (const Knob& k : t.knobs)
      for (int v : k.sweep) EXPECT_TRUE(k.accepts(v)) << t.name << " " << k.name;
    references += t.has_tag("reference");
  }
  EXPECT_EQ(references, 1u);
  EXPECT_TRUE(reference_technique().lossless.has_value());
  EXPECT_EQ(baseline_technique().kind, TechniqueKind::kBaseline);
}

TEST(Registry, SuitesSelectByStarTagAndKind) {
  std::vector<std::string> all;
  for (const TechniqueInfo& t : technique_registry()) all.push_back(t.name);
  EXPECT_EQ(select_techniques("*"), all);
  for (const std::string& name : select_techniques("tag:peeling"))
    EXPECT_TRUE(find_technique(name).has_tag("peeling")) << name;
  const auto baselines = select_techniques("kind:baseline");
  EXPECT_EQ(baselines.front(), baseline_technique().name);
  for (const std::string& name : baselines)
    EXPECT_EQ(find_technique(name).kind, TechniqueKind::kBaseline) << name;
  EXPECT_THROW(select_techniques("tag:no-such-tag"), std::invalid_argument);
  EXPECT_THROW(select_techniques("no-such-technique"), std::invalid_argument);
  // The smoke suite runs every technique; the knobs suite sweeps every registered value.
  const Suite smoke = load_suite("smoke");
  for (const std::string& name : all)
    EXPECT_TRUE(std::any_of(smoke.entries.begin(), smoke.entries.end(), [&](const BenchEntry& e) {
      return e.technique == name;
    })) << name;
  const Suite knobs = load_suite("knobs");
  for (const TechniqueInfo& t : technique_registry())
    for (const Knob& k : t.knobs)
      for (int v : k.sweep)
        EXPECT_TRUE(std::any_of(knobs.entries.begin(), knobs.entries.end(),
                                [&](const BenchEntry& e) {
                                  return e.technique == t.name && e.knobs.count(k.name) &&
                                         e.knobs.at(k.name) == v;
                                }))
            << t.name << " " << k.name << "=" << v;
}

// Knob sets in a suite file read alike for a technique group and a workload group: one reading
// (bench/suite.cpp's knob_sets), the same errors, each naming the group.
TEST(Registry, SuiteKnobSetsReadAlikeForTechniquesAndWorkloads) {
  const auto load = [](const std::string& group) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / fmt::format("oit-suite-{}.json", getpid());
    std::ofstream(path) << R"({"name": "t", "frames": 1, "groups": [)" << group << "]}";
    try {
      const Suite s = load_suite(path.string());
      std::filesystem::remove(path);
      return std::string("loaded ") + std::to_string(s.entries.size());
    } catch (const std::invalid_argument& e) {
      std::filesystem::remove(path);
      return std::string(e.what());
    }
  };
  const std::string tech = R"({"scenes": ["quads"], "techniques": ["freepipe"],)"
                           R"( "extents": ["160x120"], "knobs": )";
  const std::string work = R"({"workload": "shadow", "scenes": ["quads"],)"
                           R"( "extents": ["160x120"], "knobs": )";
  EXPECT_EQ(load(tech + R"([{"k": 4}, {"k": 8}]})"), "loaded 2");
  EXPECT_EQ(load(work + R"([{"samples": 4}, {"samples": 8}]})"), "loaded 2");
  const auto says = [&](const std::string& group, const std::string& words) {
    const std::string what = load(group);
    EXPECT_NE(what.find(words), std::string::npos) << group << ": " << what;
  };
  for (const std::string& g : {tech, work}) {
    says(g + R"([{"k": 2.5}]})", "is not an integer or a name");
    says(g + R"("all"})", "a list of knob sets or \"sweep\"");
    says(g + R"([4]})", "a knob set is not an object");
    says(g + R"([{"bogus": 1}]})", "has no knob 'bogus'");
    says(g + R"("sweep"})", "loaded");
  }
}

}  // namespace
}  // namespace oit::test::registry
