# The indirect-shadowing workload (not an OIT technique): its knobs are the harness's
# (harness/knobs.hpp), so it needs nothing of the techniques.
add_library(oit_shadowing STATIC room.cpp session.cpp session_results.cpp light_grid.cpp readback.cpp)
target_link_libraries(oit_shadowing PUBLIC oit_harness)
oit_use_precompiled(oit_shadowing)
