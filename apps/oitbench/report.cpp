// oitbench report: hands the results to the Python report (reports/report.py, matplotlib and
// jinja2 from Debian's python3), which writes report.md, report.html and the charts.
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>

#include "apps/oitbench/options.hpp"

namespace oit::cli {
namespace {

struct ReportOptions {
  std::vector<std::string> results;
  std::string out;
};

// OITBENCH_REPORT_SCRIPT overrides the source tree's script (say, for a relocated checkout).
std::string report_script() {
  if (const char* s = std::getenv("OITBENCH_REPORT_SCRIPT")) return s;
  return OITBENCH_SOURCE_DIR "/reports/report.py";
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
  cmd->callback([o] {
    const std::string script = report_script();
    if (!std::filesystem::exists(script))
      throw std::runtime_error(
          fmt::format("report script {} not found (set OITBENCH_REPORT_SCRIPT)", script));
    // scripts/setup.sh's virtual environment (Debian's interpreter with Debian's matplotlib and
    // jinja2, and FLIP from PyPI), else Debian's interpreter (the report says FLIP is missing).
    const std::string venv = OITBENCH_SOURCE_DIR "/build/venv/bin/python3";
    const std::string python = std::filesystem::exists(venv)                 ? venv
                               : std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3"
                                                                             : "python3";
    std::vector<std::string> args{python, script};
    args.insert(args.end(), o->results.begin(), o->results.end());
    args.insert(args.end(), {"--out", o->out});
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    throw std::runtime_error(fmt::format("cannot run {}: {}", python, std::strerror(errno)));
  });
}

}  // namespace oit::cli
