oit_add_shader_library(oit_shaders "${CMAKE_CURRENT_SOURCE_DIR}")
