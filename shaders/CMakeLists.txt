# The C++ folders whose shader names the build checks against what is declared here.
set(shader_users techniques harness shadowing run bench apps tests)
list(TRANSFORM shader_users PREPEND "${CMAKE_SOURCE_DIR}/")
oit_add_shader_library(oit_shaders "${CMAKE_CURRENT_SOURCE_DIR}" "${shader_users}")
