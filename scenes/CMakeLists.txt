# Newell's teapot patches, embedded so the teapot needs no file at run time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/assets/teapot.txt TEAPOT_DATA)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS assets/teapot.txt)
configure_file(teapot_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/teapot_data.cpp @ONLY)

# Object library: scene builders register themselves at static initialization, so every object
# must be linked (a static archive would drop them).
add_library(oit_scenes OBJECT math.cpp scene.cpp catalog.cpp palette.cpp geometry.cpp cache.cpp
            files.cpp
            ply.cpp gltf.cpp quads.cpp teapot.cpp ${CMAKE_CURRENT_BINARY_DIR}/teapot_data.cpp
            dragon.cpp mecha.cpp stress.cpp engine.cpp)
target_include_directories(oit_scenes PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(oit_scenes PUBLIC fmt::fmt PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
