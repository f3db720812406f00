#include "bench/results_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace oit {
namespace {

// Google Benchmark writes non-finite numbers as NaN and Infinity, which JSON lacks: missing.
nlohmann::json parse_benchmark_json(const std::string& text) {
  static const std::regex non_finite(R"((:\s*)-?(NaN|Infinity)\b)");
  return nlohmann::json::parse(std::regex_replace(text, non_finite, "$1null"));
}

std::string with_suffix(const std::filesystem::path& results, const std::string& suffix) {
  std::filesystem::path p = results;
  if (p.extension() == ".json") p.replace_extension();
  return p.string() + suffix;
}

bool is_complete_results(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    return j.contains("benchmarks") &&
           j.value("/context/oitbench_complete"_json_pointer, "") != "false";
  } catch (const nlohmann::json::exception&) {
    return false;  // cut off or not JSON: nothing worth keeping
  }
}

}  // namespace

std::filesystem::path Journal::path_for(const std::filesystem::path& results) {
  return with_suffix(results, ".partial.jsonl");
}

Journal Journal::read(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("cannot read the journal {}", path.string()));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  Journal j;
  for (size_t i = 0; i < lines.size(); ++i) {
    nlohmann::json line;
    try {
      line = nlohmann::json::parse(lines[i]);
    } catch (const nlohmann::json::exception&) {
      // Only the last line can be torn (the process was killed mid-write); it is rerun.
      if (i + 1 == lines.size()) {
        ++j.torn_lines;
        break;
      }
      throw std::runtime_error(
          fmt::format("the journal {} has a bad line {} (not JSON)", path.string(), i + 1));
    }
    if (line.contains("context")) {
      j.context = line["context"];
    } else if (line.contains("entry") && line.contains("benchmarks")) {
      j.entries.emplace_back(line["entry"].get<std::string>(), line["benchmarks"]);
    } else {
      throw std::runtime_error(
          fmt::format("the journal {} has an unknown line {}", path.string(), i + 1));
    }
  }
  if (!j.entries.empty() && j.context.is_null())
    throw std::runtime_error(fmt::format("the journal {} has no context line", path.string()));
  return j;
}

void check_resumable(const nlohmann::json& journal_context, const nlohmann::json& context,
                     const std::filesystem::path& journal) {
  for (const char* key : kResumeKeys) {
    const std::string was = journal_context.value(key, ""), now = context.value(key, "");
    if (was != now)
      throw std::invalid_argument(fmt::format(
          "cannot resume {}: it was measured with {} '{}', this run has '{}'; rerun without "
          "--resume to start over",
          journal.string(), key, was, now));
  }
}

void write_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + fmt::format(".tmp{}", getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
  }
  std::filesystem::rename(tmp, path);
}

ResultsReporter::ResultsReporter(benchmark::BenchmarkReporter* display,
                                 std::filesystem::path results, std::vector<std::string> order,
                                 Journal resumed)
    : display_(display),
      results_(std::move(results)),
      journal_path_(Journal::path_for(results_)),
      order_(std::move(order)),
      context_(resumed.context),
      runs_(std::move(resumed.entries)),
      context_journaled_(!resumed.context.is_null()) {
  // context_ is the journal's until this run reports its own (it may run nothing new).
  // Rewritten from what was read, so a torn last line is gone before anything is appended.
  std::string text;
  if (context_journaled_) text += nlohmann::json{{"context", resumed.context}}.dump() + "\n";
  for (const auto& [entry, runs] : runs_)
    text += nlohmann::json{{"entry", entry}, {"benchmarks", runs}}.dump() + "\n";
  write_atomically(journal_path_, text);
  journal_ = std::fopen(journal_path_.c_str(), "a");
  if (!journal_)
    throw std::runtime_error(fmt::format("cannot append to {}", journal_path_.string()));
}

ResultsReporter::~ResultsReporter() {
  if (journal_) std::fclose(journal_);
}

void ResultsReporter::journal(const nlohmann::json& line) {
  const std::string text = line.dump() + "\n";
  // One write and a flush per entry: a kill between entries leaves whole lines.
  if (std::fwrite(text.data(), 1, text.size(), journal_) != text.size() ||
      std::fflush(journal_) != 0)
    throw std::runtime_error(fmt::format("cannot append to {}", journal_path_.string()));
}

bool ResultsReporter::ReportContext(const Context& context) {
  std::ostringstream text;
  benchmark::JSONReporter json;
  json.SetOutputStream(&text);
  json.SetErrorStream(&text);
  json.ReportContext(context);
  context_ = parse_benchmark_json(text.str() + "]}")["context"];
  context_.update(extra_);
  if (!context_journaled_) journal({{"context", context_}});
  context_journaled_ = true;
  return display_->ReportContext(context);
}

void ResultsReporter::ReportRuns(const std::vector<Run>& runs) {
  if (runs.empty()) return;
  const std::string entry = runs.front().run_name.function_name;
  if (dropped_.count(entry)) return;
  display_->ReportRuns(runs);
  std::ostringstream text;
  benchmark::JSONReporter json;
  json.SetOutputStream(&text);
  json.SetErrorStream(&text);
  json.ReportRuns(runs);
  const nlohmann::json array = parse_benchmark_json("[" + text.str() + "]");
  if (entry != pending_entry_) flush_pending();
  pending_entry_ = entry;
  if (pending_runs_.is_null()) pending_runs_ = nlohmann::json::array();
  for (const auto& run : array) pending_runs_.push_back(run);
}

void ResultsReporter::flush_pending() {
  if (pending_entry_.empty()) return;
  if (!dropped_.count(pending_entry_)) {
    journal({{"entry", pending_entry_}, {"benchmarks", pending_runs_}});
    runs_.emplace_back(pending_entry_, std::move(pending_runs_));
  }
  pending_entry_.clear();
  pending_runs_ = nullptr;
}

void ResultsReporter::Finalize() {
  flush_pending();
  display_->Finalize();
}

std::filesystem::path ResultsReporter::write(size_t expected) {
  flush_pending();
  // Nothing measured now and nothing before: a filter matched nothing, or the run was stopped
  // before its first entry. Whatever files exist stay as they are.
  if (expected == 0 || context_.is_null()) return {};
  std::map<std::string, const nlohmann::json*> by_name;
  for (const auto& [entry, runs] : runs_) by_name[entry] = &runs;
  nlohmann::json benchmarks = nlohmann::json::array();
  for (const std::string& name : order_) {
    auto it = by_name.find(name);
    if (it == by_name.end()) continue;
    for (const auto& run : *it->second) benchmarks.push_back(run);
  }
  nlohmann::json context = context_;
  const bool complete = runs_.size() >= expected;
  if (!complete) {
    context["oitbench_complete"] = "false";
    context["oitbench_entries"] = fmt::format("{} of {}", runs_.size(), expected);
  }
  const nlohmann::json out{{"context", context}, {"benchmarks", benchmarks}};
  std::filesystem::path path = results_;
  if (!complete && is_complete_results(path)) path = with_suffix(results_, ".incomplete.json");
  write_atomically(path, out.dump(2) + "\n");
  if (complete) {
    std::fclose(journal_);
    journal_ = nullptr;
    std::filesystem::remove(journal_path_);
    std::filesystem::remove(with_suffix(results_, ".incomplete.json"));  // superseded
  }
  return path;
}

}  // namespace oit
