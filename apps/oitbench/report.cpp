// oitbench report and history: hand off to Python under reports/ (report.py: report.md,
// report.html and the charts from results; history.py: the results history and its change
// points), run by scripts/setup.sh's build/venv when it exists.
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "apps/oitbench/options.hpp"

namespace oit::cli {
namespace {

struct ReportOptions {
  std::vector<std::string> results;
  std::string out, history;
};

// OITBENCH_REPORT_SCRIPT overrides the source tree's script (say, for a relocated checkout).
std::string report_script() {
  if (const char* s = std::getenv("OITBENCH_REPORT_SCRIPT")) return s;
  return OITBENCH_SOURCE_DIR "/reports/report.py";
}

// Replaces this process with `script` and its arguments under Python: scripts/setup.sh's
// virtual environment (Debian's interpreter with Debian's packages, and what Debian lacks from
// PyPI: FLIP, the change-point library), else Debian's interpreter.
[[noreturn]] void exec_python(const std::string& script, const std::vector<std::string>& rest) {
  if (!std::filesystem::exists(script))
    throw std::runtime_error(
        fmt::format("script {} not found (set OITBENCH_REPORT_SCRIPT)", script));
  const std::string venv = OITBENCH_SOURCE_DIR "/build/venv/bin/python3";
  const std::string python = std::filesystem::exists(venv)                 ? venv
                             : std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3"
                                                                           : "python3";
  std::vector<std::string> args{python, script};
  args.insert(args.end(), rest.begin(), rest.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execvp(argv[0], argv.data());
  throw std::runtime_error(fmt::format("cannot run {}: {}", python, std::strerror(errno)));
}

}  // namespace

void setup_report(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report", "write report.md, report.html and charts (PNG, SVG) from bench results");
  cmd->add_option("results", o->results,
                  "results JSON from 'oitbench bench --benchmark_out'; "
                  "several go side by side, labelled by device")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "folder to write the report into")->required();
  cmd->add_option("--history", o->history,
                  "a history report's folder (oitbench history report --out DIR), linked from "
                  "the report's top");
  cmd->callback([o] {
    std::vector<std::string> args = o->results;
    args.insert(args.end(), {"--out", o->out});
    if (!o->history.empty()) args.insert(args.end(), {"--history", o->history});
    exec_python(report_script(), args);
  });
}

void setup_history(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "history",
      "the results history: add FILE..., import-git PATH..., changes, report --out DIR, "
      "check BASE NEW, merge SHARD... --out FILE (SQLite out/history.sqlite, or --db URL)");
  cmd->prefix_command();  // every argument, --help too, is history.py's
  cmd->set_help_flag();
  cmd->callback([cmd] {
    const std::filesystem::path script =
        std::filesystem::path(report_script()).parent_path() / "history.py";
    exec_python(script.string(), cmd->remaining());
  });
}

}  // namespace oit::cli
