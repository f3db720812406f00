// The oitbench executable: good input works, bad input exits non-zero with one clear message.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

struct Output {
  int status;
  std::string text;  // stdout and stderr
};

// `env`: variables set for the command ("NAME=value ...").
Output run(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + " " + std::string(OITBENCH_EXE) + " " + args + " 2>&1";
  Output out{0, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.text.append(buf.data(), n);
  const int rc = pclose(pipe);
  out.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
  return out;
}

TEST(CliTest, ListShowsTechniquesScenesAndKnobs) {
  const Output o = run("list");
  EXPECT_EQ(o.status, 0) << o.text;
  for (const char* s : {"linked-list", "unsorted-blend", "nodes_per_pixel", "quads"})
    EXPECT_NE(o.text.find(s), std::string::npos) << s;
}

// `list` says beside each technique what this device cannot run and why, and `render` refuses
// exactly that (tests/registry.cpp: the rest runs); on lavapipe, the interlock techniques.
TEST(CliTest, ListSaysWhatThisDeviceCannotRunAndRenderRefusesIt) {
  const Output o = run("list --json");
  ASSERT_EQ(o.status, 0) << o.text;
  const auto j = nlohmann::json::parse(o.text);
  ASSERT_TRUE(j["device"].is_object()) << o.text;
  const std::string device = j["device"]["name"];
  const std::string text = run("list").text;
  std::map<std::string, std::vector<std::string>> unsupported;  // technique -> settings
  for (const auto& t : j["techniques"])
    for (const auto& u : t["needs"]) {
      ASSERT_TRUE(u["present"].is_boolean()) << t["name"];
      if (u["present"]) continue;
      const std::string name = t["name"], setting = u["setting"], reason = u["reason"];
      unsupported[name].push_back(setting);
      const std::string knob =
          setting.empty() ? "" : " --knob " + setting.substr(0, setting.find('|'));
      const Output r =
          run("render --scene quads --width 64 --height 48 --technique " + name + knob);
      EXPECT_NE(r.status, 0) << name << knob;
      EXPECT_NE(r.text.find("not supported: " + reason), std::string::npos) << r.text;
      EXPECT_NE(text.find((setting.empty() ? "" : setting + ": ") + "not supported on " + device +
                          ": " + reason),
                std::string::npos)
          << name << " " << setting;
    }
  if (device.starts_with("llvmpipe")) {  // lavapipe: no fragment shader interlock
    EXPECT_EQ(unsupported["mlab"], std::vector<std::string>{""});
    EXPECT_EQ(unsupported["adaptive"], std::vector<std::string>{""});
    EXPECT_EQ(unsupported["moment-based"], std::vector<std::string>{"storage=16"});
    EXPECT_EQ(unsupported["stochastic"], std::vector<std::string>{"samples=8"});
    EXPECT_NE(text.find("which its layers' critical section needs"), std::string::npos) << text;
  }
}

// Without any Vulkan driver `list` still lists the catalog, and says why nothing is marked.
TEST(CliTest, ListWithoutAVulkanDriverStillListsTheCatalog) {
  const Output o =
      run("list", "VK_DRIVER_FILES=/nonexistent.json VK_ICD_FILENAMES=/nonexistent.json");
  EXPECT_EQ(o.status, 0) << o.text;
  EXPECT_TRUE(o.text.starts_with("Device: none (")) << o.text;
  for (const char* s : {"linked-list", "mlab", "quads"})
    EXPECT_NE(o.text.find(s), std::string::npos) << s;
  EXPECT_EQ(o.text.find("not supported on"), std::string::npos) << o.text;
}

TEST(CliTest, RenderWritesAnImageAndOneJsonLine) {
  const auto png = std::filesystem::temp_directory_path() / "oitbench_cli_q.png";
  const Output o =
      run("render --scene quads --technique linked-list --width 160 --height 120 "
          "--validate --json --out " +
          png.string());
  ASSERT_EQ(o.status, 0) << o.text;
  const auto j = nlohmann::json::parse(o.text);
  EXPECT_EQ(j["scene"], "quads");
  EXPECT_EQ(j["technique"], "linked-list");
  EXPECT_EQ(j["knobs"]["nodes_per_pixel"], "auto");  // a named value reads as its name
  EXPECT_EQ(j["extent"]["width"], 160);
  EXPECT_FALSE(j["device"]["name"].get<std::string>().empty());
  EXPECT_EQ(j["passes"].size(), 4u);
  EXPECT_GT(j["memory"]["by_purpose"]["nodes"], 0);
  // The numbers under bench's counter names (one flattening, result_counters).
  const auto& m = j["measurements"];
  EXPECT_EQ(m["dropped"], 0);
  EXPECT_EQ(m["bytes_nodes"], j["memory"]["by_purpose"]["nodes"]);
  EXPECT_EQ(m["pass_" + j["passes"][0]["name"].get<std::string>() + "_ms"], j["passes"][0]["ms"]);
  // The fields, not the value: the reference is this technique at other knobs, so its error
  // says little (DefaultKnobsMatchTheCpuRasterizer checks the image against the CPU).
  EXPECT_EQ(j["reference"], "linked-list");
  for (const char* k : {"rmse", "psnr", "max_error", "frac_over_2_255", "gpu_ms", "pass_untimed_ms",
                        "order_sensitivity_rmse"})
    EXPECT_TRUE(m[k].is_number()) << k;
  EXPECT_TRUE(std::filesystem::exists(png));
  std::filesystem::remove(png);
}

TEST(CliTest, ShadowPrintsEveryCounterAsJson) {
  const auto views = std::filesystem::temp_directory_path() / "oitbench_cli_shadow";
  const Output o =
      run("shadow --scene dragon:res=4 --width 64 --height 48 --knob samples=4 "
          "--frames 1 --validate --json --views " +
          views.string());
  ASSERT_EQ(o.status, 0) << o.text;
  const auto j = nlohmann::json::parse(o.text);
  EXPECT_EQ(j["scene"], "dragon:res=4");
  EXPECT_EQ(j["knobs"]["samples"], 4);
  const auto& c = j["counters"];
  for (const char* k :
       {"rays_cast", "rays_per_s", "triangles_inserted", "triangles_per_s", "list_mean", "list_max",
        "list_hist_0", "nodes_dropped", "node_capacity", "pass_gbuffer_ms", "pass_rsm_ms",
        "pass_grid_build_ms", "pass_indirect_ms", "pass_rays_ms", "pass_composite_ms",
        "bytes_grid_nodes", "bytes_grid_heads"})
    EXPECT_TRUE(c.contains(k)) << k;
  EXPECT_GT(c["rays_cast"], 0);
  EXPECT_EQ(c["triangles_inserted"], c["blocker_triangles"]);
  EXPECT_EQ(c["nodes_dropped"], 0);
  for (const char* v : {"direct", "indirect", "blocked", "difference"})
    EXPECT_TRUE(std::filesystem::exists(views / (std::string(v) + ".png"))) << v;
  std::filesystem::remove_all(views);
}

TEST(CliTest, BadInputExitsNonZeroWithAMessage) {
  struct Case {
    const char* args;
    const char* message;
  };
  const Case cases[] = {
      {"render --scene nowhere", "unknown scene 'nowhere'"},
      {"render --technique magic", "unknown technique 'magic'"},
      {"render --knob nodes_per_pixel=9999", "expected an integer in [0, 256] or auto"},
      {"render --knob nodes_per_pixel", "not name=value"},
      {"render --knob bogus=1", "has no knob 'bogus'"},
      {"render --knob nodes_per_pixel=99999999999", "expected an integer in [0, 256]"},
      {"render --knob nodes_per_pixel=2.5", "expected an integer in [0, 256]"},
      {"render --knob nodes_per_pixel=most", "expected an integer in [0, 256] or auto"},
      {"render --technique moment-based --knob moments=5", "expected 4 or 6"},
      {"render --scene layers:n=2.5", "not a whole number"},
      {"render --scene teapot:palette=plaid", "is not one of uniform, varied"},
      {"render --width 0", "--width"},
      {"render --width 100000", "--width"},
      {"render --samples 3", "--samples"},
      {"render --device no-such-gpu", "no Vulkan device matches 'no-such-gpu'"},
      {"list --device no-such-gpu", "no Vulkan device matches 'no-such-gpu'"},
      {"render --scene quads:x=1", "has no parameter 'x'"},
      {"render --width 160 --height 120 --out /nonexistent-dir/q.png", "cannot write"},
      {"shadow --scene nowhere", "unknown scene 'nowhere'"},
      {"shadow --knob samples=33", "expected an integer in [1, 32]"},
      {"shadow --knob bogus=1", "has no knob 'bogus'"},
      {"fragments --scene nowhere --out x.bin", "unknown scene 'nowhere'"},
      {"fragments --scene quads", "--out"},
      {"fragments --scene quads --out /nonexistent-dir/f.bin", "cannot write"},
      {"shadow --scene quads --samples 4", "one sample per pixel"},
      {"shadow --animate 400", "--animate"},
      {"frobnicate",
       "unknown command 'frobnicate' (commands: list, render, shadow, info, fragments, report"},
      {"", "subcommand"},
      {"render --knob nodes_per_pixel=4 --knob nodes_per_pixel=8",
       "--knob nodes_per_pixel is given twice (nodes_per_pixel=4 and nodes_per_pixel=8)"},
      {"render --width abc", "--width"},
      {"render --no-such-option", "--no-such-option"},
      {"bench --shard 0/3", "--shard '0/3' is not K/N"},
      {"history", "required: command"},
      {"history frobnicate", "invalid choice: 'frobnicate'"},
  };
  // Every bad argument, CLI11's range and type checks included, is said as all bad input is:
  // one "oitbench: error:" line and exit 1.
  for (const Case& c : cases) {
    const Output o = run(c.args);
    EXPECT_EQ(o.status, 1) << c.args;
    EXPECT_NE(o.text.find("oitbench: error: "), std::string::npos) << c.args << ": " << o.text;
    EXPECT_NE(o.text.find(c.message), std::string::npos) << c.args << " printed: " << o.text;
    EXPECT_EQ(std::count(o.text.begin(), o.text.end(), '\n'), 1) << c.args << ": " << o.text;
    EXPECT_EQ(o.text.find("terminate called"), std::string::npos) << c.args;
  }
}

// Each bad file says what is wrong with it: bad-expected.json holds, for every file of bad/, the
// words its message must contain after the file's path.
TEST(CliTest, EveryBadSceneFileExitsNonZeroSayingWhatIsWrong) {
  const std::filesystem::path data(OITBENCH_TEST_DATA);
  std::ifstream in(data / "bad-expected.json");
  ASSERT_TRUE(in) << "bad-expected.json";
  const nlohmann::json expected = nlohmann::json::parse(in);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(data / "bad")) {
    ++files;
    const std::string name = entry.path().filename().string();
    ASSERT_TRUE(expected.contains(name)) << name << " has no expected message";
    const Output o = run("info --scene " + entry.path().string());
    EXPECT_EQ(o.status, 1) << entry.path();
    EXPECT_NE(o.text.find("oitbench: error: " + entry.path().string() + ": " +
                          expected[name].get<std::string>()),
              std::string::npos)
        << name << " printed: " << o.text;
  }
  EXPECT_EQ(size_t(files), expected.size()) << "bad-expected.json names a file bad/ lacks";
}

}  // namespace
