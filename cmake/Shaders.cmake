# Compiles every <name>.<stage>.glsl under a folder, and every variant a folder's variants.txt
# declares, to SPIR-V at build time and embeds the words in a static library, looked up at run
# time by "<folder>/<name>.<stage>". Included headers are tracked through glslang's depfile, so
# editing shaders/common/*.glsl rebuilds what uses it. A shader name that the C++ under
# `check_dirs` spells and no file or variant declares fails the build (check_shader_names.cmake).

# Adds one compile of `src` (a stage file, or a generated variant) as `key` ("folder/name.stage").
function(oit_compile_shader root key src spirv15)
  string(REGEX MATCH "\\.(vert|frag|comp)$" stage "${key}")
  string(SUBSTRING "${stage}" 1 -1 stage)
  string(MAKE_C_IDENTIFIER "spv_${key}" var)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/spv/${key}.h")
  set(env vulkan1.3)
  if(spirv15)
    set(env vulkan1.2)
  endif()
  get_filename_component(dir "${out}" DIRECTORY)
  add_custom_command(
    OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${dir}"
    COMMAND Vulkan::glslangValidator -V --target-env ${env} -S ${stage} -I${root}
            --depfile "${out}.d" --vn ${var} -o "${out}" "${src}"
    DEPENDS "${src}"
    DEPFILE "${out}.d"
    COMMENT "GLSL ${key}"
    VERBATIM)
  set_property(GLOBAL APPEND PROPERTY OIT_SHADER_HEADERS "${out}")
  set_property(GLOBAL APPEND_STRING PROPERTY OIT_SHADER_INCLUDES "#include \"spv/${key}.h\"\n")
  set_property(GLOBAL APPEND_STRING PROPERTY OIT_SHADER_ENTRIES
               "    {\"${key}\", {${var}, sizeof(${var}) / sizeof(uint32_t)}},\n")
  set_property(GLOBAL APPEND PROPERTY OIT_SHADER_KEYS "${key}")
endfunction()

# A folder's variants.txt: one line per stage file that would only define and include,
# "NAME.STAGE SOURCE [DEFINE[=VALUE]...] [+EXTENSION...] [spirv1.5]" ('#' starts a comment).
# Each becomes a generated stage file under the build tree, written only when it changes.
function(oit_add_variants root file)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
  get_filename_component(dir "${file}" DIRECTORY)
  file(RELATIVE_PATH folder "${root}" "${dir}")
  file(STRINGS "${file}" lines)
  set(number 0)
  foreach(line IN LISTS lines)
    math(EXPR number "${number} + 1")
    string(REGEX REPLACE "#.*$" "" line "${line}")
    string(STRIP "${line}" line)
    if(line STREQUAL "")
      continue()
    endif()
    string(REGEX REPLACE "[ \t]+" ";" tokens "${line}")
    list(POP_FRONT tokens name source)
    set(where "${file}:${number}")
    if(NOT name MATCHES "^[a-z0-9_]+\\.(vert|frag|comp)$" OR NOT source)
      message(FATAL_ERROR "${where}: expected NAME.STAGE SOURCE ..., got '${line}'")
    endif()
    if(NOT EXISTS "${dir}/${source}")
      message(FATAL_ERROR "${where}: no source ${folder}/${source}")
    endif()
    if(EXISTS "${dir}/${name}.glsl")
      message(FATAL_ERROR "${where}: ${folder}/${name}.glsl exists; declare it once")
    endif()
    set(head "#version 460\n#extension GL_GOOGLE_include_directive : require\n")
    set(defines "")
    set(spirv15 OFF)
    foreach(t IN LISTS tokens)
      if(t STREQUAL "spirv1.5")
        set(spirv15 ON)
      elseif(t MATCHES "^\\+(GL_[A-Za-z0-9_]+)$")
        string(APPEND head "#extension ${CMAKE_MATCH_1} : require\n")
      elseif(t MATCHES "^([A-Z][A-Z0-9_]*)=([A-Za-z0-9_.]+)$")
        string(APPEND defines "#define ${CMAKE_MATCH_1} ${CMAKE_MATCH_2}\n")
      elseif(t MATCHES "^[A-Z][A-Z0-9_]*$")
        string(APPEND defines "#define ${t}\n")
      else()
        message(FATAL_ERROR "${where}: '${t}' is no DEFINE[=VALUE], +EXTENSION or spirv1.5")
      endif()
    endforeach()
    set(text "${head}// Generated from ${folder}/variants.txt by cmake/Shaders.cmake.\n")
    if(spirv15)  # in the text too, so that changing only this recompiles it
      string(APPEND text "// oit-spirv: 1.5\n")
    endif()
    string(APPEND text "${defines}")
    string(APPEND text "#include \"${folder}/${source}\"\n")
    set(src "${CMAKE_CURRENT_BINARY_DIR}/variants/${folder}/${name}.glsl")
    set(old "")
    if(EXISTS "${src}")
      file(READ "${src}" old)
    endif()
    if(NOT old STREQUAL text)
      file(WRITE "${src}" "${text}")
    endif()
    oit_compile_shader("${root}" "${folder}/${name}" "${src}" ${spirv15})
  endforeach()
endfunction()

function(oit_add_shader_library target root check_dirs)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${root}/*.vert.glsl" "${root}/*.frag.glsl"
       "${root}/*.comp.glsl")
  foreach(src IN LISTS sources)
    file(RELATIVE_PATH rel "${root}" "${src}")
    string(REGEX REPLACE "\\.glsl$" "" key "${rel}")
    # A shader may ask for SPIR-V 1.5 with a comment "// oit-spirv: 1.5" (see the file for why).
    file(STRINGS "${src}" spirv15 REGEX "// oit-spirv: 1\\.5")
    oit_compile_shader("${root}" "${key}" "${src}" "${spirv15}")
  endforeach()
  file(GLOB variant_files CONFIGURE_DEPENDS "${root}/*/variants.txt")
  foreach(f IN LISTS variant_files)
    oit_add_variants("${root}" "${f}")
  endforeach()
  get_property(OIT_SHADER_INCLUDES GLOBAL PROPERTY OIT_SHADER_INCLUDES)
  get_property(OIT_SHADER_ENTRIES GLOBAL PROPERTY OIT_SHADER_ENTRIES)
  get_property(headers GLOBAL PROPERTY OIT_SHADER_HEADERS)
  get_property(keys GLOBAL PROPERTY OIT_SHADER_KEYS)
  configure_file("${CMAKE_SOURCE_DIR}/cmake/shader_table.cpp.in"
                 "${CMAKE_CURRENT_BINARY_DIR}/shader_table.cpp" @ONLY)
  add_library(${target} STATIC "${CMAKE_CURRENT_BINARY_DIR}/shader_table.cpp" ${headers})
  target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
  target_include_directories(${target} PUBLIC "${CMAKE_SOURCE_DIR}")

  # Every shader name the C++ spells must be one of `keys`: checked whenever a source changes.
  list(JOIN keys "\n" names)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/shader_names.txt" "${names}\n")
  set(cpp)
  foreach(d IN LISTS check_dirs)
    file(GLOB_RECURSE found CONFIGURE_DEPENDS "${d}/*.cpp" "${d}/*.hpp")
    list(APPEND cpp ${found})
  endforeach()
  list(JOIN cpp "\n" cpp_lines)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/shader_users.txt" "${cpp_lines}\n")
  set(stamp "${CMAKE_CURRENT_BINARY_DIR}/shader_names.checked")
  add_custom_command(
    OUTPUT "${stamp}"
    COMMAND ${CMAKE_COMMAND} -DNAMES=${CMAKE_CURRENT_BINARY_DIR}/shader_names.txt
            -DSOURCES=${CMAKE_CURRENT_BINARY_DIR}/shader_users.txt -DSTAMP=${stamp} -P
            "${CMAKE_SOURCE_DIR}/cmake/check_shader_names.cmake"
    DEPENDS ${cpp} "${CMAKE_SOURCE_DIR}/cmake/check_shader_names.cmake"
            "${CMAKE_CURRENT_BINARY_DIR}/shader_names.txt"
    COMMENT "Checking the shader names the C++ spells"
    VERBATIM)
  add_custom_target(${target}_names DEPENDS "${stamp}")
  add_dependencies(${target} ${target}_names)
endfunction()
