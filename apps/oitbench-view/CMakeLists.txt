# The interactive viewer: the harness's images in a GLFW window.
find_package(glfw3 3.3 REQUIRED)
add_executable(oitbench-view main.cpp heatmap.cpp swapchain.cpp)
target_link_libraries(oitbench-view PRIVATE oit_cli_options oit_run oit_techniques oit_scenes
                      CLI11::CLI11 glfw)
set_target_properties(oitbench-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
