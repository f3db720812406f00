# Compiles every <name>.<stage>.glsl under a folder to SPIR-V at build time and embeds the words
# in a static library, looked up at run time by "<folder>/<name>.<stage>". Included headers are
# tracked through glslang's depfile, so editing shaders/common/*.glsl rebuilds what uses it.
function(oit_add_shader_library target root)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${root}/*.vert.glsl" "${root}/*.frag.glsl"
       "${root}/*.comp.glsl")
  set(headers)
  set(includes)
  set(entries)
  foreach(src IN LISTS sources)
    file(RELATIVE_PATH rel "${root}" "${src}")
    string(REGEX REPLACE "\\.glsl$" "" key "${rel}")
    string(REGEX MATCH "\\.(vert|frag|comp)$" stage "${key}")
    string(SUBSTRING "${stage}" 1 -1 stage)
    string(MAKE_C_IDENTIFIER "spv_${key}" var)
    set(out "${CMAKE_CURRENT_BINARY_DIR}/spv/${key}.h")
    # A shader may ask for SPIR-V 1.5 with a comment "// oit-spirv: 1.5" (see the file for why).
    file(STRINGS "${src}" spirv15 REGEX "// oit-spirv: 1\\.5")
    set(env vulkan1.3)
    if(spirv15)
      set(env vulkan1.2)
    endif()
    add_custom_command(
      OUTPUT "${out}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/spv/${rel}/.."
      COMMAND Vulkan::glslangValidator -V --target-env ${env} -S ${stage} -I${root}
              --depfile "${out}.d" --vn ${var} -o "${out}" "${src}"
      DEPENDS "${src}"
      DEPFILE "${out}.d"
      COMMENT "GLSL ${key}"
      VERBATIM)
    list(APPEND headers "${out}")
    string(APPEND includes "#include \"spv/${key}.h\"\n")
    string(APPEND entries "    {\"${key}\", {${var}, sizeof(${var}) / sizeof(uint32_t)}},\n")
  endforeach()
  set(OIT_SHADER_INCLUDES "${includes}")
  set(OIT_SHADER_ENTRIES "${entries}")
  configure_file("${CMAKE_SOURCE_DIR}/cmake/shader_table.cpp.in"
                 "${CMAKE_CURRENT_BINARY_DIR}/shader_table.cpp" @ONLY)
  add_library(${target} STATIC "${CMAKE_CURRENT_BINARY_DIR}/shader_table.cpp" ${headers})
  target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
  target_include_directories(${target} PUBLIC "${CMAKE_SOURCE_DIR}")
endfunction()
