#include "bench/benchmarks.hpp"

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <regex>
#include <set>

#include "bench/artifacts.hpp"
#include "bench/instructions.hpp"
#include "bench/results_file.hpp"
#include "bench/revision.hpp"
#include "bench/shadow_entry.hpp"
#include "harness/image.hpp"
#include "run/results.hpp"
#include "run/run.hpp"
#include "shadowing/session.hpp"

namespace oit {
namespace {

void set_counters(benchmark::State& state, const Result& r);

// A slow camera path: frame i turns the scene's camera by i/(frames-1) of the orbit. The
// references of every camera come first (cached by the runner: once per path, whatever the
// technique), then one session follows the path in place, each frame read back.
void run_orbit(Runner& runner, const BenchEntry& e, const Suite& suite, benchmark::State& state) {
  const Camera base = runner.scene(e.scene).camera;
  const int n = std::max(suite.frames, 2);
  std::vector<Camera> cameras;
  std::vector<ImageRGBA8> references;
  for (int i = 0; i < n; ++i) {
    cameras.push_back(
        base.orbited(float(e.orbit_degrees * std::numbers::pi / 180.0) * float(i) / float(n - 1)));
    references.push_back(runner.reference(e.scene, e.extent, cameras.back()));
  }
  auto session = runner.open({.scene = e.scene,
                              .technique = e.technique,
                              .knobs = e.knobs,
                              .extent = e.extent,
                              .camera = cameras.front()});
  warm_up(suite.warmup, suite.warmup_ms, [&] { session->render(false); });
  std::vector<Runner::Frame> frames;
  std::vector<ImageRGBA8> images;
  for (auto _ : state) {
    const size_t i = std::min(frames.size(), cameras.size() - 1);
    session->set_camera(cameras[i], &references[i]);  // untimed, between frames
    frames.push_back(session->render(true));
    images.push_back(session->image());
    state.SetIterationTime(frames.back().gpu_ms() * 1e-3);
  }
  const Result r = session->finish(frames);  // the error: the last frame against its reference
  set_counters(state, r);
  references.resize(images.size());
  const PathFlicker f = measure_path_flicker(images, references);
  state.counters["path_frames"] = double(images.size());
  state.counters["path_flicker_mean"] = f.mean;
  state.counters["path_flicker_p99"] = f.p99;
  state.counters["path_flicker_over"] = f.fraction_over;
}

// CPU time of the whole process (every thread: lavapipe's rasterizer threads too), in ms. Steadier
// than the frame clock on a CPU device shared with other work: time slices lost to another
// process are not counted.
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// The reshuffled entries' sequence of draw orders: frame i is shuffled with seed kShuffleSeed+i.
constexpr uint64_t kShuffleSeed = 0x5EED0001;

void set_counters(benchmark::State& state, const Result& r) {
  for (const auto& [name, value] : result_counters(r)) state.counters[name] = value;
}

}  // namespace

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

// The first SIGINT or SIGTERM asks the run to stop after the entry in flight; the default
// action is restored, so a second one stops it at once.
extern "C" void on_stop_signal(int sig) {
  g_stop_signal = sig;
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const char msg[] = "\nbench: stopping after the entry in flight (again to stop at once)\n";
  [[maybe_unused]] ssize_t n = write(STDERR_FILENO, msg, sizeof(msg) - 1);
}

// Takes --benchmark_out and --benchmark_out_format out of argv: oitbench writes that file itself.
std::string take_results_flag(std::vector<char*>& args) {
  std::string out;
  std::vector<char*> kept;
  for (char* a : args) {
    const std::string arg = a;
    if (arg.rfind("--benchmark_out=", 0) == 0) {
      out = arg.substr(std::strlen("--benchmark_out="));
    } else if (arg.rfind("--benchmark_out_format=", 0) == 0) {
      if (arg != "--benchmark_out_format=json")
        throw std::invalid_argument(
            fmt::format("bench: '{}': the results file is written as JSON only", arg));
    } else {
      kept.push_back(a);
    }
  }
  args = kept;
  return out;
}

}  // namespace

int run_benchmarks(const Gpu& gpu, const Suite& suite, int argc, char** argv,
                   const BenchOutput& output) {
  std::vector<char*> args(argv, argv + argc);
  const std::string flag_results = take_results_flag(args);
  const std::string results = output.results.empty() ? flag_results : output.results;
  if (output.resume && results.empty())
    throw std::invalid_argument("bench: --resume needs --benchmark_out=FILE (its journal)");
  int bench_argc = int(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&bench_argc, args.data());
  if (benchmark::ReportUnrecognizedArguments(bench_argc, args.data())) return 2;
  const DeviceInfo& d = gpu.info();
  nlohmann::json ours{
      {"oitbench_suite", suite.name},
      {"oitbench_device", d.name},
      {"oitbench_device_type", d.type},
      {"oitbench_driver", d.driver},
      {"oitbench_vulkan", d.api_version},
      {"oitbench_build_type", OITBENCH_BUILD_TYPE},
      {"oitbench_warmup", suite.warmup == 0 ? std::string("none")  // warm_up() does none then
                                            : fmt::format("{} frames, then to {:g} ms",
                                                          suite.warmup, suite.warmup_ms)},
      {"oitbench_revision", git_revision()},
      // A correctness run: the layers slow it, so the report and the history take no times from it.
      {"oitbench_validation", gpu.validation_enabled() ? "on" : "off"}};
  if (!suite.shard.empty()) ours["oitbench_shard"] = suite.shard;  // a journal's identity too
  // Why an entry has no `instructions` counter, where it has none.
  ours["oitbench_instructions"] = InstructionCounter::process().unavailable().empty()
                                      ? "user-space instructions of every thread, per frame"
                                      : InstructionCounter::process().unavailable();
  for (const auto& [key, value] : ours.items())
    benchmark::AddCustomContext(key, value.get<std::string>());

  std::vector<std::string> order;
  for (const BenchEntry& e : suite.entries) order.push_back(e.name());
  Journal resumed;
  if (output.resume) {
    const auto journal = Journal::path_for(results);
    if (!std::filesystem::exists(journal))
      throw std::invalid_argument(fmt::format(
          "bench: nothing to resume: {} does not exist (run without --resume)", journal.string()));
    resumed = Journal::read(journal);
    if (!resumed.context.is_null()) check_resumable(resumed.context, ours, journal);
    for (const auto& [entry, runs] : resumed.entries)
      if (std::find(order.begin(), order.end(), entry) == order.end())
        throw std::invalid_argument(
            fmt::format("cannot resume {}: its entry '{}' is not in suite '{}'", journal.string(),
                        entry, suite.name));
    std::cerr << fmt::format("bench: resuming {}: {} entries already measured{}\n",
                             journal.string(), resumed.entries.size(),
                             resumed.torn_lines ? ", a torn last line ignored (rerun)" : "");
  } else if (!results.empty() && std::filesystem::exists(Journal::path_for(results))) {
    std::cerr << fmt::format(
        "bench: starting over; the journal {} of an earlier run is "
        "replaced (--resume continues it)\n",
        Journal::path_for(results).string());
  }
  std::set<std::string> skip;
  for (const auto& [entry, runs] : resumed.entries) skip.insert(entry);
  const size_t already = skip.size();

  std::unique_ptr<benchmark::BenchmarkReporter> display(benchmark::CreateDefaultDisplayReporter());
  std::unique_ptr<ResultsReporter> reporter;
  if (!results.empty()) {
    reporter = std::make_unique<ResultsReporter>(display.get(), results, order, std::move(resumed));
    reporter->add_context("oitbench_techniques", technique_registry_json());  // self-describing
    reporter->add_context("oitbench_workloads", {{kShadowWorkload, {{"passes", shadow_passes()}}}});
  }

  Runner runner(gpu);
  std::unique_ptr<Artifacts> artifacts;
  if (!output.artifacts.empty()) {
    artifacts = std::make_unique<Artifacts>(output.artifacts, output.resume);
    benchmark::AddCustomContext("oitbench_artifacts", output.artifacts);
  }
  const auto start = std::chrono::steady_clock::now();
  // For progress: the entries the filter passes (Google Benchmark matches the name it reports,
  // with its suffixes; a leading '-' negates).
  std::string filter = benchmark::GetBenchmarkFilter();
  const bool negate = !filter.empty() && filter[0] == '-';
  if (negate) filter.erase(0, 1);
  const bool all = filter.empty() || filter == "all" || filter == ".";
  const std::regex filter_re(all ? "." : filter, std::regex::extended);
  size_t total = 0;
  for (const BenchEntry& e : suite.entries)
    if (!skip.count(e.name()) &&
        (all ||
         std::regex_search(e.name() + fmt::format("/iterations:{}/manual_time", suite.frames),
                           filter_re) != negate))
      ++total;
  std::set<std::string> called;   // entries Google Benchmark ran (the filter passed them)
  std::set<std::string> stopped;  // and of those, the ones a stop request skipped
  g_stop_signal = 0;
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  for (const BenchEntry& e : suite.entries) {
    if (skip.count(e.name())) continue;
    benchmark::RegisterBenchmark(
        e.name().c_str(),
        [&, e](benchmark::State& state) {
          // A stop skips whole entries, every repetition of those not yet begun: Google
          // Benchmark aborts on an entry whose repetitions ran different iteration counts.
          const bool begun = !called.insert(e.name()).second;
          if (g_stop_signal && !begun) stopped.insert(e.name());
          if (stopped.count(e.name())) {
            if (reporter) reporter->drop(e.name());
            state.SkipWithError("stopped before it ran");
            return;
          }
          const double elapsed =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          const size_t done = called.size();
          const double eta = done > 1 ? elapsed / double(done - 1) * double(total - done + 1) : 0.0;
          std::cerr << fmt::format("bench: [{}/{}] {} ({:.0f} s elapsed, about {:.0f} s left)\n",
                                   done, total, e.name(), elapsed, eta);
          try {
            if (e.workload == kShadowWorkload) {
              run_shadow_entry(gpu, e, suite, state, artifacts.get());
              return;
            }
            if (e.orbit_degrees > 0) {
              run_orbit(runner, e, suite, state);  // the gallery shows still views only
              return;
            }
            auto session = runner.open(
                {.scene = e.scene, .technique = e.technique, .knobs = e.knobs, .extent = e.extent});
            warm_up(suite.warmup, suite.warmup_ms, [&] { session->render(false); });
            std::vector<Runner::Frame> frames;
            std::vector<ImageRGBA8> images;            // reshuffled entries: every frame's image
            double cpu_ms = 0;                         // the process's CPU time in the timed frames
            std::optional<uint64_t> instructions = 0;  // and its instructions, where counted
            const InstructionCounter& counter = InstructionCounter::process();
            for (auto _ : state) {
              if (e.reshuffle) session->reshuffle(kShuffleSeed + frames.size());  // untimed
              const double cpu0 = process_cpu_ms();
              const std::optional<uint64_t> i0 = counter.read();
              frames.push_back(session->render(e.reshuffle));
              const std::optional<uint64_t> i1 = counter.read();
              cpu_ms += process_cpu_ms() - cpu0;
              instructions = i0 && i1 && instructions ? *instructions + (*i1 - *i0)
                                                      : std::optional<uint64_t>();
              if (e.reshuffle) images.push_back(session->image());
              state.SetIterationTime(frames.back().gpu_ms() * 1e-3);
            }
            if (!e.reshuffle) session->render(true);  // read back once, untimed, for the error
            const Result r = session->finish(frames);
            set_counters(state, r);
            state.counters["cpu_process_ms"] = cpu_ms / double(frames.size());
            if (instructions)
              state.counters["instructions"] = double(*instructions) / double(frames.size());
            if (e.reshuffle) {
              const Flicker f = measure_flicker(images);
              state.counters["flicker_frames"] = double(images.size());
              state.counters["flicker_fraction"] = f.fraction;
              state.counters["flicker_max"] = f.max;
            }
            // Closed first: the artifacts ask the runner for the reference, which may prepare
            // the scene again (a reshuffled one always does) under a live session.
            session.reset();
            if (artifacts) artifacts->add(runner, e, r, images);
          } catch (const std::exception& ex) {
            // The device cannot run it (feature, limit) or the entry is bad: data, and the suite
            // goes on.
            state.SkipWithError(ex.what());
          }
        })
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(suite.frames);
  }
  if (reporter)
    benchmark::RunSpecifiedBenchmarks(reporter.get());
  else
    benchmark::RunSpecifiedBenchmarks(display.get());
  benchmark::Shutdown();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (reporter) {
    const size_t expected = already + called.size();
    const auto path = reporter->write(expected);
    if (path.empty())
      std::cerr << fmt::format("bench: nothing measured; {} left as it was\n", results);
    else if (reporter->finished() < expected)
      std::cerr << fmt::format(
          "bench: stopped: {} of {} entries written to {} (marked incomplete); the journal {} "
          "keeps them: rerun with --resume to finish\n",
          reporter->finished(), expected, path.string(), Journal::path_for(results).string());
  }
  return g_stop_signal ? 128 + g_stop_signal : 0;
}

}  // namespace oit
