// oitbench-view: a window on the harness (the loop: viewer.cpp). Renders a scene with one technique
// through the same Runner as the suite, shows the final image (or its difference from the
// reference, or the depth complexity), orbits the camera, flips techniques and scenes, turns knobs,
// and shows GPU ms per pass, memory, fragments and error in a panel over the image (panel.hpp) and
// in the window title, measured twice a second.
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "apps/oitbench-view/panel.hpp"
#include "apps/oitbench-view/viewer.hpp"
#include "techniques/technique.hpp"

namespace oit::view {
namespace {

constexpr const char* kKeys = R"(Keys and mouse:
  left drag        orbit the camera          scroll       zoom
  T / shift+T      next / previous technique S / shift+S  next / previous scene
  K                select the next knob      up / down    the selected knob up / down
  D                difference from the reference (heat map; again: the image)
  C                depth complexity (heat map; again: the image)
  H                hide / show the panel
  O                reshuffle the draws and triangles every frame (flicker), again: stop
  W                the talk's indirect shadowing on the scene (again: the techniques)
  V                with W: the lighting, direct, indirect, blocked, difference in turn
  R                reset the camera          Q / escape   quit
The panel's pickers, sliders and view buttons do what the keys do.)";

std::string glfw_error;

// Applies the --control settings to a stand-in that only follows the technique, so that an
// unknown name or value is an error before the window opens.
void check_controls(const Options& o) {
  struct Check : Controls {
    std::string technique;
    void select_technique(const std::string& name) override { technique = name; }
    void select_scene(const std::string&) override {}
    void set_knob(const std::string&, int) override {}
    void set_view(View) override {}
    void set_reshuffle(bool) override {}
    void set_shadowing(bool) override {}
  } check;
  check.technique = o.selection.technique;
  for (const std::string& c : o.controls) apply_control(c, check.technique, check);
}

int run(const Options& o) {
  glfwSetErrorCallback([](int, const char* message) { glfw_error = message; });
  if (!glfwInit())
    throw DeviceError(
        fmt::format("cannot open a window: {} (no display? run under xvfb-run)", glfw_error));
  struct Terminate {
    ~Terminate() { glfwTerminate(); }
  } terminate;
  if (!glfwVulkanSupported()) throw DeviceError("GLFW finds no Vulkan loader for windows");
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* window = glfwCreateWindow(int(o.extent.width), int(o.extent.height), "oitbench-view",
                                        nullptr, nullptr);
  if (!window) throw DeviceError(fmt::format("cannot create a window: {}", glfw_error));
  struct Destroy {
    GLFWwindow* w;
    ~Destroy() { glfwDestroyWindow(w); }
  } destroy{window};
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  GpuOptions g = o.device.gpu();
  for (uint32_t i = 0; i < count; ++i) g.instance_extensions.emplace_back(names[i]);
  g.make_surface = [window](VkInstance instance) {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    if (const VkResult r = glfwCreateWindowSurface(instance, window, nullptr, &surface);
        r != VK_SUCCESS)
      throw DeviceError(fmt::format("cannot make a Vulkan surface for the window: {} ({})",
                                    vk::to_string(vk::Result(r)), glfw_error));
    return surface;
  };
  int code = 0;
  {
    Gpu gpu(g);
    std::cerr << fmt::format("oitbench-view: {} ({})\n", gpu.info().name, gpu.info().driver);
    code = run_viewer(o, window, gpu);
  }
  return code;
}

}  // namespace
}  // namespace oit::view

int main(int argc, char** argv) {
  oit::view::Options o;
  CLI::App app{"oitbench-view: look at a scene through any oitbench technique"};
  oit::cli::add_selection_options(app, o.selection);
  oit::cli::add_extent_options(app, o.extent);  // the window's size
  app.add_option("--screenshot", o.screenshot,
                 "after --frames frames, write the last presented image");
  app.add_option("--frames", o.frames,
                 "frames to render, then exit (0: until closed); with --cycle, per technique")
      ->check(CLI::Range(0, 100000));
  app.add_flag("--cycle", o.cycle, "render every technique in turn (from the first), then exit");
  app.add_flag("--no-overlay", o.no_overlay,
               "start with the panel hidden (H shows it); screenshots are then the frame alone");
  app.add_option("--control", o.controls,
                 "before the first frame, set what a panel widget sets: technique=NAME, "
                 "scene=SPEC, knob:NAME=VALUE (of the technique then selected), "
                 "view=image|difference|complexity, reshuffle=0|1; repeatable, applied in order");
  oit::cli::add_device_options(app, o.device);
  app.footer(oit::view::kKeys);
  try {
    app.parse(argc, argv);
    if (!o.screenshot.empty() && o.frames == 0) o.frames = 1;
    oit::view::check_controls(o);  // bad settings are said before a window opens
    return oit::view::run(o);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "oitbench-view: error: " << e.what() << "\n";
    return 1;
  }
}
