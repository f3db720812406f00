#include "bench/benchmarks.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "harness/image.hpp"
#include "harness/run.hpp"

namespace oit {
namespace {

std::string counter_name(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

void set_counters(benchmark::State& state, const Result& r) {
  auto& c = state.counters;
  c["gpu_ms"] = r.gpu_ms;
  c["technique_ms"] = r.technique_ms;
  c["cpu_ms"] = r.cpu_ms;
  c["fps"] = r.gpu_ms > 0 ? 1000.0 / r.gpu_ms : 0.0;
  for (const PassTime& p : r.passes) c["pass_" + counter_name(p.name) + "_ms"] = p.ms;
  c["bytes"] = double(r.memory.total());
  for (const auto& [purpose, bytes] : r.memory.items) c["bytes_" + counter_name(purpose)] += double(bytes);
  c["bytes_shared"] = double(r.shared_memory.total());  // scene and frame targets (MSAA ones too)
  c["bytes_per_fragment"] = r.stats.stored ? double(r.memory.total()) / double(r.stats.stored) : 0.0;
  c["fragments"] = double(r.scene_stats.fragments);
  c["stored"] = double(r.stats.stored);
  c["dropped"] = double(r.stats.dropped);
  c["passes"] = double(r.stats.passes);
  c["triangles"] = double(r.scene_stats.triangles_opaque + r.scene_stats.triangles_transparent);
  c["triangles_transparent"] = double(r.scene_stats.triangles_transparent);
  c["max_depth_complexity"] = double(r.scene_stats.max_depth_complexity);
  c["mean_depth_complexity"] = r.scene_stats.mean_depth_complexity;
  if (r.error) {
    c["rmse"] = r.error->rms;
    c["psnr"] = r.error->psnr;
    c["max_error"] = r.error->max;
    c["frac_over_2_255"] = r.error->fraction_over;
  }
}

// File names from entry names: "teapot:tess=4/freepipe/k:8/160x120" -> "teapot_tess_4-freepipe-k_8-160x120".
std::string file_stem(const std::string& name) {
  std::string s;
  for (char c : name)
    s += std::isalnum(static_cast<unsigned char>(c)) || c == '.' ? c : c == '/' ? '-' : '_';
  return s;
}

// The images behind a report, written as entries finish; the manifest is rewritten (temporary
// file, then rename) after each, so a run that dies halfway leaves a consistent folder.
class Artifacts {
 public:
  explicit Artifacts(std::filesystem::path dir) : dir_(std::move(dir)) {
    std::filesystem::create_directories(dir_);
    manifest_ = {{"entries", nlohmann::json::object()}, {"scenes", nlohmann::json::object()}};
  }

  void add(Runner& runner, const BenchEntry& e, const Result& r) {
    const std::string scene_key = fmt::format("{}/{}", r.scene, r.extent.str());
    if (!manifest_["scenes"].contains(scene_key)) {
      const std::string stem = file_stem(scene_key);
      write_image(runner.reference(e.scene, e.extent), (dir_ / (stem + ".reference.png")).string());
      const DepthComplexity dc = runner.complexity(e.scene, e.extent);
      write_counts(dc.counts, dc.extent.width, dc.extent.height,
                   (dir_ / (stem + ".complexity.png")).string());
      manifest_["scenes"][scene_key] = {{"reference", stem + ".reference.png"},
                                        {"complexity", stem + ".complexity.png"},
                                        {"max_depth_complexity", dc.max},
                                        {"histogram", dc.histogram()}};
    }
    const std::string file = file_stem(e.name()) + ".png";
    write_image(r.image, (dir_ / file).string());
    manifest_["entries"][e.name()] = {{"image", file}, {"scene", scene_key}};
    const auto path = dir_ / "manifest.json", tmp = dir_ / "manifest.json.tmp";
    {
      std::ofstream out(tmp);
      out << manifest_.dump(1) << "\n";
      if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
    }
    std::filesystem::rename(tmp, path);
  }

 private:
  std::filesystem::path dir_;
  nlohmann::json manifest_;
};

}  // namespace

int run_benchmarks(const Gpu& gpu, const Suite& suite, int argc, char** argv,
                   const std::string& artifacts_dir) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  const DeviceInfo& d = gpu.info();
  benchmark::AddCustomContext("oitbench_suite", suite.name);
  benchmark::AddCustomContext("oitbench_device", d.name);
  benchmark::AddCustomContext("oitbench_device_type", d.type);
  benchmark::AddCustomContext("oitbench_driver", d.driver);
  benchmark::AddCustomContext("oitbench_vulkan", d.api_version);
  benchmark::AddCustomContext("oitbench_build_type", OITBENCH_BUILD_TYPE);
  benchmark::AddCustomContext("oitbench_revision", OITBENCH_GIT_REVISION);

  Runner runner(gpu);
  std::unique_ptr<Artifacts> artifacts;
  if (!artifacts_dir.empty()) {
    artifacts = std::make_unique<Artifacts>(artifacts_dir);
    benchmark::AddCustomContext("oitbench_artifacts", artifacts_dir);
  }
  const auto start = std::chrono::steady_clock::now();
  const size_t total = suite.entries.size();
  size_t done = 0;
  for (const BenchEntry& e : suite.entries) {
    benchmark::RegisterBenchmark(e.name().c_str(), [&, e](benchmark::State& state) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ++done;
      const double eta = done > 1 ? elapsed / double(done - 1) * double(total - done + 1) : 0.0;
      std::cerr << fmt::format("bench: [{}/{}] {} ({:.0f} s elapsed, about {:.0f} s left)\n",
                               done, total, e.name(), elapsed, eta);
      try {
        auto session = runner.open({.scene = e.scene, .technique = e.technique, .knobs = e.knobs,
                                    .extent = e.extent});
        for (int i = 0; i < suite.warmup; ++i) session->render(false);
        std::vector<Runner::Frame> frames;
        for (auto _ : state) {
          frames.push_back(session->render(false));
          state.SetIterationTime(frames.back().gpu_ms() * 1e-3);
        }
        session->render(true);  // read back once, untimed, for the error
        const Result r = session->finish(frames);
        set_counters(state, r);
        if (artifacts) artifacts->add(runner, e, r);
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
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace oit
