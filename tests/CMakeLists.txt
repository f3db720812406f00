find_package(GTest REQUIRED)
include(GoogleTest)

# Every test file here but the scene tests (below): a new technique's tests are picked up, not
# listed.
file(GLOB gpu_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM gpu_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/scenes_catalog.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/scenes_files.cpp)
add_executable(oitbench_tests ${gpu_test_sources})
target_link_libraries(oitbench_tests PRIVATE oit_bench oit_run oit_techniques oit_scenes oit_reference
                      GTest::gtest)
target_compile_definitions(oitbench_tests PRIVATE
  OITBENCH_EXE="$<TARGET_FILE:oitbench>"
  OITBENCH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(oitbench_tests oitbench)
oit_use_precompiled(oitbench_tests)
# One translation unit (each file keeps its own namespace, oit::test::FILE): the harness and
# GoogleTest headers cost more than the tests.
set_target_properties(oitbench_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
# Each test case runs in its own process under ctest; validation layers are on in all of them.
gtest_discover_tests(oitbench_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Scene building and file loading need no GPU: a separate executable, fast, and clean under
# AddressSanitizer (the asan preset runs it in CI).
add_executable(oitbench_scene_tests scenes_catalog.cpp scenes_files.cpp)
target_link_libraries(oitbench_scene_tests PRIVATE oit_scenes GTest::gtest_main)
target_compile_definitions(oitbench_scene_tests PRIVATE
  OITBENCH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(oitbench_scene_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scenes)

# Shader variants are declared once (shaders/*/variants.txt); a name the C++ spells that no file
# or variant declares fails the build: the check itself, on a good and a misspelled name.
add_test(NAME ShaderNamesCheck COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shader_names_test.sh
         ${CMAKE_BINARY_DIR}/shaders/shader_names.txt ${CMAKE_SOURCE_DIR}/cmake/check_shader_names.cmake)

# The model fetch: verified, cached, offline from the cache, a clear failure without either.
add_test(NAME FetchModels COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fetch_models_test.sh
         ${CMAKE_SOURCE_DIR}/scripts/fetch-models.sh)

# oitbench bench and compare, end to end on the smoke suite.
add_test(NAME BenchAndCompare COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_test.sh $<TARGET_FILE:oitbench>)
set_tests_properties(BenchAndCompare PROPERTIES TIMEOUT 600)
# A stopped run loses nothing: SIGINT, SIGKILL, --resume.
add_test(NAME BenchResume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume_test.sh $<TARGET_FILE:oitbench>)
set_tests_properties(BenchResume PROPERTIES TIMEOUT 600)

# The report: Python unit tests on fixtures, then a real run's report in headless Chromium.
add_test(NAME Report COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_test.sh $<TARGET_FILE:oitbench>
         ${CMAKE_SOURCE_DIR})
set_tests_properties(Report PROPERTIES TIMEOUT 300 ENVIRONMENT OITBENCH_TEST_OUT=${CMAKE_BINARY_DIR})

# The history: unit tests on fixtures (change points, the CI check, shards) in build/venv, which
# holds the change-point library; then a real PostgreSQL server against SQLite.
add_test(NAME History COMMAND ${CMAKE_SOURCE_DIR}/build/venv/bin/python3 -m unittest discover
         -s ${CMAKE_SOURCE_DIR}/reports/tests/history)
add_test(NAME HistoryPostgres COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/history_postgres_test.sh
         $<TARGET_FILE:oitbench> ${CMAKE_SOURCE_DIR})
set_tests_properties(HistoryPostgres PROPERTIES TIMEOUT 300)

# The learned resolve: a short training lowers the loss, and train.py's model of the composite
# is the GPU's, pixel for pixel, on a scene it never trained on.
add_test(NAME LearnedTraining COMMAND ${CMAKE_SOURCE_DIR}/build/venv/bin/python3 -m unittest
         discover -s ${CMAKE_SOURCE_DIR}/techniques/learned)
set_tests_properties(LearnedTraining PROPERTIES TIMEOUT 300
                     ENVIRONMENT OITBENCH=$<TARGET_FILE:oitbench>)

# The viewer under Xvfb: screenshot against render, every technique cycled without a leak.
add_test(NAME Viewer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.sh $<TARGET_FILE:oitbench-view>
         $<TARGET_FILE:oitbench>)
set_tests_properties(Viewer PROPERTIES TIMEOUT 300)
