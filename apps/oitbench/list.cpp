#include <fmt/format.h>

#include "apps/oitbench/options.hpp"
#include "scenes/catalog.hpp"

namespace oit::cli {

void setup_list(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("list", "list techniques (with knobs) and scenes (with parameters)");
  cmd->callback([] {
    fmt::print("Techniques:\n");
    for (const TechniqueInfo& t : technique_registry()) {
      fmt::print("  {:<30} {}\n", t.name, t.summary);
      for (const Knob& k : t.knobs)
        fmt::print("      {}={} [{}..{}]  {}\n", k.name, k.value, k.min, k.max, k.help);
    }
    fmt::print("\nScenes:\n");
    for (const SceneInfo& s : scene_catalog()) {
      fmt::print("  {:<30} {}\n", s.name, s.summary);
      for (const SceneParam& p : s.params)
        fmt::print("      {}={:g} [{:g}..{:g}]  {}\n", p.name, p.value, p.min, p.max, p.help);
    }
  });
}

}  // namespace oit::cli
