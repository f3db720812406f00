#include "apps/oitbench-view/panel.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <stdexcept>

#include "harness/memory.hpp"
#include "scenes/catalog.hpp"
#include "techniques/technique.hpp"

namespace oit::view {
namespace {

// The backend's calls are checked like ours (it passes every VkResult here).
void check(VkResult r) {
  if (r != VK_SUCCESS)
    throw DeviceError("the panel's Vulkan call failed: " + vk::to_string(vk::Result(r)));
}

// "name:a=1,b=x" -> {a: "1", b: "x"}.
std::map<std::string, std::string> spec_params(const std::string& spec) {
  std::map<std::string, std::string> out;
  const size_t colon = spec.find(':');
  if (colon == std::string::npos) return out;
  size_t at = colon + 1;
  while (at < spec.size()) {
    const size_t comma = std::min(spec.find(',', at), spec.size());
    const std::string kv = spec.substr(at, comma - at);
    const size_t eq = kv.find('=');
    if (eq != std::string::npos) out[kv.substr(0, eq)] = kv.substr(eq + 1);
    at = comma + 1;
  }
  return out;
}

std::string spec_of(const std::string& name, const std::map<std::string, std::string>& params) {
  std::string out = name;
  char sep = ':';
  for (const auto& [k, v] : params) {
    out += sep + k + "=" + v;
    sep = ',';
  }
  return out;
}

const char* view_name(View v) {
  return v == View::kDifference ? "difference" : v == View::kComplexity ? "complexity" : "image";
}

// A widget's change, applied after the frame's widgets are built (a selection re-opens the
// session, which must not happen halfway through drawing the state it replaces).
using Change = std::function<void(Controls&)>;

void technique_picker(const PanelState& s, std::vector<Change>& changes) {
  if (!ImGui::BeginCombo("technique", s.technique.c_str())) return;
  for (const TechniqueInfo& t : technique_registry()) {
    if (ImGui::Selectable(t.name.c_str(), t.name == s.technique))
      changes.push_back([name = t.name](Controls& c) { c.select_technique(name); });
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s (%s)", t.summary.c_str(), to_string(t.kind).c_str());
  }
  ImGui::EndCombo();
}

void knob_widgets(const PanelState& s, std::vector<Change>& changes) {
  const TechniqueInfo& info = find_technique(s.technique);
  for (const Knob& k : info.knobs) {
    const auto at = s.knobs.find(k.name);
    if (at == s.knobs.end()) continue;
    const int value = at->second;
    ImGui::PushID(k.name.c_str());
    if (k.min > k.max) {  // names only: a list
      if (ImGui::BeginCombo(k.name.c_str(), k.text(value).c_str())) {
        for (const auto& [name, v] : k.names)
          if (ImGui::Selectable(name.c_str(), v == value))
            changes.push_back([n = k.name, v = v](Controls& c) { c.set_knob(n, v); });
        ImGui::EndCombo();
      }
    } else {
      // ImGui's sliders span at most half the int range.
      const int lo = std::max(k.min, INT32_MIN / 2), hi = std::min(k.max, INT32_MAX / 2);
      int v = value >= lo && value <= hi ? value : lo;
      const ImGuiSliderFlags flags = hi - lo > 256 ? ImGuiSliderFlags_Logarithmic : 0;
      ImGui::SliderInt(k.name.c_str(), &v, lo, hi, "%d", flags);
      // Every change re-allocates the technique: only when the slider is let go.
      if (ImGui::IsItemDeactivatedAfterEdit() && v != value)
        changes.push_back([n = k.name, v](Controls& c) { c.set_knob(n, v); });
      for (const auto& [name, named] : k.names) {
        ImGui::SameLine();
        if (ImGui::RadioButton(name.c_str(), value == named))
          changes.push_back([n = k.name, named = named](Controls& c) { c.set_knob(n, named); });
      }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", k.help.c_str());
    ImGui::PopID();
  }
}

void scene_widgets(const PanelState& s, std::vector<Change>& changes) {
  const std::string base = s.scene.substr(0, s.scene.find(':'));
  if (ImGui::BeginCombo("scene", base.c_str())) {
    for (const SceneInfo& info : scene_catalog()) {
      if (ImGui::Selectable(info.name.c_str(), info.name == base))
        changes.push_back([name = info.name](Controls& c) { c.select_scene(name); });
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", info.summary.c_str());
    }
    ImGui::EndCombo();
  }
  const auto it = std::find_if(scene_catalog().begin(), scene_catalog().end(),
                               [&](const SceneInfo& i) { return i.name == base; });
  if (it == scene_catalog().end()) return;
  const auto params = spec_params(s.scene);
  for (const SceneParam& p : it->params) {
    const auto at = params.find(p.name);
    const std::string text = at != params.end() ? at->second : p.text(p.value);
    ImGui::PushID(p.name.c_str());
    std::optional<std::string> chosen;
    if (!p.names.empty()) {
      if (ImGui::BeginCombo(p.name.c_str(), text.c_str())) {
        for (const std::string& n : p.names)
          if (ImGui::Selectable(n.c_str(), n == text)) chosen = n;
        ImGui::EndCombo();
      }
    } else if (p.integer) {
      int v = int(std::stod(text));
      ImGui::SliderInt(p.name.c_str(), &v, int(p.min), int(p.max));
      if (ImGui::IsItemDeactivatedAfterEdit()) chosen = std::to_string(v);
    } else {
      float v = float(std::stod(text));
      ImGui::SliderFloat(p.name.c_str(), &v, float(p.min), float(p.max), "%.3g");
      if (ImGui::IsItemDeactivatedAfterEdit()) chosen = p.text(v);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.help.c_str());
    if (chosen && *chosen != text) {
      auto next = params;
      next[p.name] = *chosen;
      changes.push_back([spec = spec_of(base, next)](Controls& c) { c.select_scene(spec); });
    }
    ImGui::PopID();
  }
}

void measurements(const PanelState& s) {
  if (!s.error.empty()) {
    ImGui::TextWrapped("%s", s.error.c_str());
    return;
  }
  if (!s.result) {
    ImGui::TextUnformatted("measuring...");
    return;
  }
  const Result& r = *s.result;
  ImGui::Text("GPU frame %.3f ms   CPU %.3f ms", r.gpu_ms, r.cpu_ms);
  const float width = ImGui::GetContentRegionAvail().x;
  for (const PassTime& p : r.passes) {
    const std::string label = fmt::format("{} {:.3f} ms", p.name, p.ms);
    ImGui::ProgressBar(r.gpu_ms > 0 ? float(p.ms / r.gpu_ms) : 0.0f, {width, 0}, label.c_str());
  }
  if (!s.gpu_ms.empty()) {
    const std::vector<float> gpu(s.gpu_ms.begin(), s.gpu_ms.end());
    const std::vector<float> cpu(s.cpu_ms.begin(), s.cpu_ms.end());
    const float top = std::max(*std::max_element(gpu.begin(), gpu.end()),
                               cpu.empty() ? 0.0f : *std::max_element(cpu.begin(), cpu.end()));
    ImGui::PlotLines("GPU ms", gpu.data(), int(gpu.size()), 0, nullptr, 0.0f, top * 1.1f,
                     {width * 0.75f, 40});
    if (!cpu.empty())
      ImGui::PlotLines("CPU ms", cpu.data(), int(cpu.size()), 0, nullptr, 0.0f, top * 1.1f,
                       {width * 0.75f, 40});
  }
  if (ImGui::CollapsingHeader("memory", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Text("technique %s (needed %s), shared %s", format_bytes(r.memory.total()).c_str(),
                format_bytes(r.needed_bytes()).c_str(),
                format_bytes(r.shared_memory.total()).c_str());
    for (const auto& [purpose, bytes] : r.memory.items)
      ImGui::BulletText("%s: %s", purpose.c_str(), format_bytes(bytes).c_str());
  }
  if (ImGui::CollapsingHeader("fragments", ImGuiTreeNodeFlags_DefaultOpen)) {
    const TechniqueStats& t = r.stats;
    ImGui::Text(
        "seen %llu  stored %llu  lost %llu  unordered %llu",
        static_cast<unsigned long long>(t.fragments), static_cast<unsigned long long>(t.stored),
        static_cast<unsigned long long>(t.dropped), static_cast<unsigned long long>(t.unordered));
    for (const auto& [name, v] : t.counters)
      ImGui::BulletText("%s: %llu", name.c_str(), static_cast<unsigned long long>(v));
  }
  if (r.error)
    ImGui::Text("against the reference: RMSE %.5f, %.2f%% of pixels over 2/255, max %.0f/255",
                r.error->rms, 100 * r.error->fraction_over, 255 * r.error->max);
  else
    ImGui::TextUnformatted("not compared with the reference");
}

}  // namespace

void apply_control(const std::string& setting, const std::string& technique, Controls& controls) {
  const size_t eq = setting.find('=');
  if (eq == std::string::npos)
    throw std::invalid_argument(fmt::format("--control {}: not KEY=VALUE", setting));
  const std::string key = setting.substr(0, eq), value = setting.substr(eq + 1);
  if (key == "technique") {
    find_technique(value);  // throws, naming the known ones
    controls.select_technique(value);
  } else if (key == "scene") {
    make_scene(value);  // throws on a bad spec
    controls.select_scene(value);
  } else if (key.starts_with("knob:")) {
    const Knobs k = parse_knobs(find_technique(technique), {key.substr(5) + "=" + value});
    controls.set_knob(k.begin()->first, k.begin()->second);
  } else if (key == "reshuffle") {
    if (value != "0" && value != "1")
      throw std::invalid_argument(fmt::format("--control reshuffle={}: 0 or 1", value));
    controls.set_reshuffle(value == "1");
  } else if (key == "workload") {
    if (value != "shadow" && value != "techniques")
      throw std::invalid_argument(
          fmt::format("--control workload={}: shadow or techniques", value));
    controls.set_shadowing(value == "shadow");
  } else if (key == "view") {
    for (View v : {View::kImage, View::kDifference, View::kComplexity})
      if (value == view_name(v)) return controls.set_view(v);
    throw std::invalid_argument(
        fmt::format("--control view={}: image, difference or complexity", value));
  } else {
    throw std::invalid_argument(
        fmt::format("--control {}: technique=, scene=, knob:NAME=, view=, reshuffle= or "
                    "workload=",
                    setting));
  }
}

Overlay::Overlay(const Gpu& gpu, GLFWwindow* window, vk::Format format, uint32_t images)
    : gpu_(gpu), format_(format) {
  // Loads what the viewer copied in, draws over it; the copy's writes come first.
  const vk::AttachmentDescription color{.format = format,
                                        .samples = vk::SampleCountFlagBits::e1,
                                        .loadOp = vk::AttachmentLoadOp::eLoad,
                                        .storeOp = vk::AttachmentStoreOp::eStore,
                                        .stencilLoadOp = vk::AttachmentLoadOp::eDontCare,
                                        .stencilStoreOp = vk::AttachmentStoreOp::eDontCare,
                                        .initialLayout = vk::ImageLayout::eTransferDstOptimal,
                                        .finalLayout = vk::ImageLayout::eColorAttachmentOptimal};
  const vk::AttachmentReference ref{.attachment = 0,
                                    .layout = vk::ImageLayout::eColorAttachmentOptimal};
  const vk::SubpassDescription subpass{.pipelineBindPoint = vk::PipelineBindPoint::eGraphics,
                                       .colorAttachmentCount = 1,
                                       .pColorAttachments = &ref};
  using Stage = vk::PipelineStageFlagBits;
  using Access = vk::AccessFlagBits;
  const vk::SubpassDependency after_copy{
      .srcSubpass = VK_SUBPASS_EXTERNAL,
      .dstSubpass = 0,
      .srcStageMask = Stage::eTransfer,
      .dstStageMask = Stage::eColorAttachmentOutput,
      .srcAccessMask = Access::eTransferWrite,
      .dstAccessMask = Access::eColorAttachmentRead | Access::eColorAttachmentWrite};
  render_pass_ = vk::raii::RenderPass(gpu.device(), {.attachmentCount = 1,
                                                     .pAttachments = &color,
                                                     .subpassCount = 1,
                                                     .pSubpasses = &subpass,
                                                     .dependencyCount = 1,
                                                     .pDependencies = &after_copy});
  const vk::DescriptorPoolSize size{.type = vk::DescriptorType::eCombinedImageSampler,
                                    .descriptorCount = 1};  // the font texture
  pool_ = vk::raii::DescriptorPool(gpu.device(),
                                   {.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                    .maxSets = 1,
                                    .poolSizeCount = 1,
                                    .pPoolSizes = &size});

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  ImGui::StyleColorsDark();
  ImGui::GetStyle().Alpha = 0.92f;
  glfw_ = ImGui_ImplGlfw_InitForVulkan(window, true);  // chains the viewer's callbacks
  ImGui_ImplVulkan_InitInfo info{.Instance = *gpu.instance(),
                                 .PhysicalDevice = *gpu.physical(),
                                 .Device = *gpu.device(),
                                 .QueueFamily = gpu.queue_family(),
                                 .Queue = *gpu.queue(),
                                 .PipelineCache = VK_NULL_HANDLE,
                                 .DescriptorPool = *pool_,
                                 .Subpass = 0,
                                 .MinImageCount = std::max(images, 2u),
                                 .ImageCount = std::max(images, 2u),
                                 .MSAASamples = VK_SAMPLE_COUNT_1_BIT,
                                 .Allocator = nullptr,
                                 .CheckVkResultFn = check};
  vulkan_ = ImGui_ImplVulkan_Init(&info, *render_pass_);
  if (!glfw_ || !vulkan_) throw DeviceError("the panel's ImGui backends did not start");
  gpu.submit_and_wait([](vk::CommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Overlay::~Overlay() {
  gpu_.device().waitIdle();
  targets_.clear();
  if (vulkan_) ImGui_ImplVulkan_Shutdown();
  if (glfw_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void Overlay::build(const PanelState& state, Controls& controls) {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  std::vector<Change> changes;
  ImGui::SetNextWindowPos({8, 8}, ImGuiCond_FirstUseEver);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSize({std::min(400.0f, std::max(200.0f, 0.45f * display.x)), display.y - 16},
                           ImGuiCond_FirstUseEver);
  if (ImGui::Begin("oitbench")) {
    technique_picker(state, changes);
    knob_widgets(state, changes);
    ImGui::Separator();
    scene_widgets(state, changes);
    ImGui::Separator();
    int view = int(state.view);
    for (View v : {View::kImage, View::kDifference, View::kComplexity}) {
      if (v != View::kImage) ImGui::SameLine();
      if (ImGui::RadioButton(view_name(v), &view, int(v)))
        changes.push_back([v](Controls& c) { c.set_view(v); });
    }
    bool reshuffle = state.reshuffle;
    if (ImGui::Checkbox("reshuffle every frame (O)", &reshuffle))
      changes.push_back([reshuffle](Controls& c) { c.set_reshuffle(reshuffle); });
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "the draws and their triangles in another order before each frame: "
          "what changes is flicker");
    ImGui::Separator();
    measurements(state);
    ImGui::TextDisabled("H hides this panel");
  }
  ImGui::End();
  ImGui::Render();
  for (const Change& c : changes) c(controls);
}

void Overlay::record(vk::CommandBuffer cmd, vk::Image image, vk::Extent2D extent) {
  auto it = targets_.find(image);
  if (it == targets_.end()) {
    Target t;
    t.view = vk::raii::ImageView(
        gpu_.device(), {.image = image,
                        .viewType = vk::ImageViewType::e2D,
                        .format = format_,
                        .subresourceRange = {vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1}});
    const vk::ImageView view = *t.view;
    t.framebuffer = vk::raii::Framebuffer(gpu_.device(), {.renderPass = *render_pass_,
                                                          .attachmentCount = 1,
                                                          .pAttachments = &view,
                                                          .width = extent.width,
                                                          .height = extent.height,
                                                          .layers = 1});
    it = targets_.emplace(image, std::move(t)).first;
  }
  cmd.beginRenderPass({.renderPass = *render_pass_,
                       .framebuffer = *it->second.framebuffer,
                       .renderArea = {{0, 0}, extent}},
                      vk::SubpassContents::eInline);
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
  cmd.endRenderPass();
}

void Overlay::forget_images() {
  gpu_.device().waitIdle();
  targets_.clear();
}

bool Overlay::wants_mouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool Overlay::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace oit::view
