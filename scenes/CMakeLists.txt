# Object library: scene builders register themselves at static initialization, so every object
# must be linked (a static archive would drop them).
add_library(oit_scenes OBJECT math.cpp scene.cpp catalog.cpp quads.cpp)
target_include_directories(oit_scenes PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(oit_scenes PUBLIC fmt::fmt)
