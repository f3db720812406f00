#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>

#include "apps/oitbench/options.hpp"
#include "bench/benchmarks.hpp"
#include "bench/compare.hpp"
#include "bench/instructions.hpp"

namespace oit::cli {
namespace {

struct BenchOptions {
  DeviceOptions device;
  std::string suite = "smoke";
  std::string artifacts, shard;
  bool list = false, resume = false, instructions = false;
  std::optional<double> warmup_ms;
};

struct CompareOptions {
  std::string base, now;
  CompareTolerances tol;
};

}  // namespace

void setup_bench(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "run a suite on Google Benchmark; --benchmark_* flags pass through");
  cmd->add_option(
         "--suite", o->suite,
         fmt::format("suite name ({}) or path to a suite .json", fmt::join(suite_names(), ", ")))
      ->capture_default_str();
  cmd->add_flag("--list-entries", o->list, "print the suite's entries and exit");
  cmd->add_flag("--instructions", o->instructions,
                "count the user-space instructions of every thread per frame (the CPU's "
                "performance counter): lavapipe's work, steady where its time is not, for the "
                "CI check; it slows lavapipe's frames a little, so timing runs leave it off");
  cmd->add_option("--shard", o->shard,
                  "K/N: run shard K of N, the suite's entries i with i mod N = K-1, so N "
                  "machines share a suite (oitbench history merge joins their results)");
  cmd->add_option("--artifacts", o->artifacts,
                  "folder for each entry's image, the references and depth complexity (for the "
                  "report's gallery and layers charts)");
  cmd->add_flag("--resume", o->resume,
                "continue an interrupted run from the journal beside --benchmark_out "
                "(RESULTS.partial.jsonl): entries it holds are kept, the rest run");
  cmd->add_option("--warmup-ms", o->warmup_ms,
                  "after the suite's warm-up frames, go on rendering discarded frames until this "
                  "many ms have passed, so that a GPU idle while the entry was prepared is back "
                  "at its clocks (default 200 on a GPU, 0 on a CPU device such as lavapipe; none "
                  "in a suite of no warm-up frames, such as temporal)")
      ->check(CLI::Range(0.0, 10000.0));
  add_device_options(*cmd, o->device);
  cmd->allow_extras();  // Google Benchmark's flags
  cmd->footer(
      "Google Benchmark flags: --benchmark_filter=REGEX --benchmark_repetitions=N "
      "--benchmark_format=json --benchmark_out=FILE --benchmark_out_format=json ...\n"
      "The results file is journaled entry by entry (FILE without .json + "
      ".partial.jsonl) and written when the run ends; Ctrl-C stops after the entry in "
      "flight and writes what finished, marked incomplete; --resume continues.");
  cmd->callback([o, cmd, &exit_code] {
    Suite suite =
        o->shard.empty() ? load_suite(o->suite) : shard_suite(load_suite(o->suite), o->shard);
    if (o->list) {
      for (const BenchEntry& e : suite.entries) fmt::print("{}\n", e.name());
      return;
    }
    std::vector<std::string> extras = cmd->remaining();
    for (const std::string& a : extras)
      if (a.rfind("--benchmark_", 0) != 0)
        throw std::invalid_argument(fmt::format("bench: unknown option '{}'", a));
    std::vector<char*> argv{const_cast<char*>("oitbench bench")};
    for (std::string& a : extras) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (o->instructions) InstructionCounter::open();  // before the device: its threads inherit it
    Gpu gpu(o->device.gpu());
    suite.warmup_ms = o->warmup_ms.value_or(gpu.info().type == "cpu" ? 0.0 : 200.0);
    exit_code = run_benchmarks(gpu, suite, int(argv.size() - 1), argv.data(),
                               {.resume = o->resume, .artifacts = o->artifacts});
    gpu.check_validation();
  });

  auto c = std::make_shared<CompareOptions>();
  CLI::App* cmp = app.add_subcommand(
      "compare", "regression check of two bench JSON files; exits 1 when an entry regressed");
  cmp->add_option("base", c->base, "baseline results (Google Benchmark JSON)")->required();
  cmp->add_option("new", c->now, "new results")->required();
  cmp->add_option("--time-ratio", c->tol.time_ratio, "allowed new/base GPU time ratio")
      ->capture_default_str();
  cmp->add_option("--time-floor-ms", c->tol.time_floor_ms,
                  "a rise in GPU time of at most this many ms never counts (noise on tiny frames)")
      ->capture_default_str();
  cmp->add_option("--error-tolerance", c->tol.error, "allowed rise in rmse, max and fraction over")
      ->capture_default_str();
  cmp->add_option("--memory-tolerance", c->tol.memory, "allowed relative rise in bytes")
      ->capture_default_str();
  cmp->add_flag("--relative", c->tol.relative,
                "judge each entry's time ratio against the median ratio of all entries (the "
                "machine's speed this run), not against 1");
  cmp->callback(
      [c, &exit_code] { exit_code = compare_results(c->base, c->now, c->tol, std::cout); });
}

}  // namespace oit::cli
