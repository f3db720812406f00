#include "bench/artifacts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>

#include "bench/results_file.hpp"

namespace oit {

std::string file_stem(const std::string& name) {
  std::string s;
  for (char c : name)
    s += std::isalnum(static_cast<unsigned char>(c)) || c == '.' ? c : c == '/' ? '-' : '_';
  return s;
}

Artifacts::Artifacts(std::filesystem::path dir, bool resume) : dir_(std::move(dir)) {
  std::filesystem::create_directories(dir_);
  manifest_ = {{"entries", nlohmann::json::object()}, {"scenes", nlohmann::json::object()}};
  std::ifstream in(dir_ / "manifest.json");
  if (resume && in) {
    try {
      manifest_ = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(
          fmt::format("cannot resume the artifacts in {}: {}", dir_.string(), e.what()));
    }
  }
}

void Artifacts::add(Runner& runner, const BenchEntry& e, const Result& r,
                    const std::vector<ImageRGBA8>& frames) {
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
  if (!frames.empty()) {
    // A reshuffled entry: the first frame and the three that differ from it in the most
    // pixels, the report's strip of what flickers.
    std::vector<std::pair<uint64_t, size_t>> differ;
    for (size_t i = 1; i < frames.size(); ++i)
      differ.push_back({measure_flicker({frames[0], frames[i]}).pixels, i});
    std::stable_sort(differ.begin(), differ.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<size_t> shown{0};
    for (size_t i = 0; i < differ.size() && shown.size() < 4; ++i)
      shown.push_back(differ[i].second);
    std::sort(shown.begin(), shown.end());
    nlohmann::json names = nlohmann::json::array();
    for (size_t i : shown) {
      const std::string f = fmt::format("{}.frame{}.png", file_stem(e.name()), i);
      write_image(frames[i], (dir_ / f).string());
      names.push_back({{"frame", i}, {"image", f}});
    }
    manifest_["entries"][e.name()]["frames"] = names;
  }
  write_atomically(dir_ / "manifest.json", manifest_.dump(1) + "\n");
}

void Artifacts::add_views(const BenchEntry& e, const ImageRGBA8& image,
                          const std::vector<std::pair<std::string, ImageRGBA8>>& views) {
  const std::string stem = file_stem(e.name());
  write_image(image, (dir_ / (stem + ".png")).string());
  nlohmann::json entry{{"image", stem + ".png"}, {"scene", e.scene + "/" + e.extent.str()}};
  for (const auto& [name, view] : views) {
    const std::string f = fmt::format("{}.{}.png", stem, name);
    write_image(view, (dir_ / f).string());
    entry["views"][name] = f;
  }
  manifest_["entries"][e.name()] = entry;
  write_atomically(dir_ / "manifest.json", manifest_.dump(1) + "\n");
}

}  // namespace oit
