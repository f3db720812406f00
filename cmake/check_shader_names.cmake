# cmake -DNAMES=names.txt -DSOURCES=sources.txt -DSTAMP=file -P check_shader_names.cmake
# Fails, naming file and shader, when a C++ source (one path a line in SOURCES) spells a
# shader "folder/name.stage" in a string literal that NAMES (the stage files and the variants
# the variants.txt files declare, one a line) lacks; writes STAMP when every name is known.
# Shader names are whole literals, never joined at run time, so that this sees them all.
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST)
file(STRINGS "${NAMES}" known)
file(STRINGS "${SOURCES}" sources)
set(unknown "")
foreach(src IN LISTS sources)
  file(STRINGS "${src}" lines REGEX "\"[a-z_]+/[a-z0-9_]+\\.(vert|frag|comp)\"")
  foreach(line IN LISTS lines)
    string(REGEX MATCHALL "\"[a-z_]+/[a-z0-9_]+\\.(vert|frag|comp)\"" names "${line}")
    foreach(n IN LISTS names)
      string(REPLACE "\"" "" n "${n}")
      if(NOT n IN_LIST known)
        string(APPEND unknown "  ${src}: \"${n}\"\n")
      endif()
    endforeach()
  endforeach()
endforeach()
if(unknown)
  message(FATAL_ERROR "shader names no stage file or variants.txt declares:\n${unknown}")
endif()
file(TOUCH "${STAMP}")
