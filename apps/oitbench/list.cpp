#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/oitbench/options.hpp"
#include "harness/results.hpp"
#include "scenes/catalog.hpp"

namespace oit::cli {

void print_json() {
  nlohmann::json j = {{"techniques", technique_registry_json()},
                      {"scenes", nlohmann::json::array()}};
  for (const SceneInfo& s : scene_catalog()) {
    nlohmann::json params = nlohmann::json::array();
    for (const SceneParam& p : s.params) {
      nlohmann::json param{{"name", p.name}, {"help", p.help}};
      if (p.names.empty()) {
        param.update({{"default", p.value},
                      {"min", p.min},
                      {"max", p.max},
                      {"type", p.integer ? "integer" : "number"}});
      } else {
        param.update({{"default", p.text(p.value)}, {"values", p.names}, {"type", "name"}});
      }
      params.push_back(param);
    }
    j["scenes"].push_back({{"name", s.name}, {"summary", s.summary}, {"params", params}});
  }
  std::cout << j.dump(2) << "\n";
}

void setup_list(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("list", "list techniques (with knobs) and scenes (with parameters)");
  static bool json = false;
  cmd->add_flag("--json", json, "print the catalog as JSON");
  cmd->callback([] {
    if (json) return print_json();
    fmt::print("Techniques:\n");
    for (const TechniqueInfo& t : technique_registry()) {
      fmt::print("  {:<30} {} ({}; {})\n", t.name, t.summary, to_string(t.kind),
                 fmt::join(t.tags, ", "));
      if (!t.paper.empty()) fmt::print("      paper: {}\n", t.paper);
      for (const Knob& k : t.knobs) {
        std::vector<std::string> named;
        for (const auto& [n, v] : k.names) named.push_back(n);
        const std::string range = k.min <= k.max ? fmt::format("{}..{}", k.min, k.max) : "";
        fmt::print("      {}={} [{}{}{}]  {}\n", k.name, k.text(k.value), range,
                   !range.empty() && !named.empty() ? "|" : "", fmt::join(named, "|"), k.help);
      }
    }
    fmt::print("\nScenes:\n");
    for (const SceneInfo& s : scene_catalog()) {
      fmt::print("  {:<30} {}\n", s.name, s.summary);
      for (const SceneParam& p : s.params) {
        if (p.names.empty())
          fmt::print("      {}={:g} [{:g}..{:g}{}]  {}\n", p.name, p.value, p.min, p.max,
                     p.integer ? ", integer" : "", p.help);
        else
          fmt::print("      {}={} [{}]  {}\n", p.name, p.text(p.value), fmt::join(p.names, "|"),
                     p.help);
      }
    }
  });
}

}  // namespace oit::cli
