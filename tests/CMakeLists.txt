find_package(GTest REQUIRED)
include(GoogleTest)
# The core tests read their data files with nlohmann-json, also when the service is not built.
find_package(nlohmann_json 3.10 REQUIRED)

add_library(heave_test_support INTERFACE)
target_include_directories(heave_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(heave_test_support INTERFACE
  HEAVE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

add_executable(heave_core_tests
  core/arc_test.cpp
  core/planner_reference_test.cpp
  core/planner_replay_test.cpp
  core/planner_optimality_test.cpp
  core/planner_precision_test.cpp
  core/plan_evaluation_test.cpp
  core/planner_cases_test.cpp
  core/planner_random_test.cpp
  core/pathological_test.cpp
  core/arrive_by_test.cpp
  core/schedule_test.cpp
  core/validation_test.cpp
  core/reference_test.cpp
  core/simulation_test.cpp
  core/controllers_test.cpp
  core/monte_carlo_test.cpp
  core/monte_carlo_bands_test.cpp
  core/envelope_test.cpp
  core/energy_test.cpp
)
target_link_libraries(heave_core_tests PRIVATE heave_core heave_test_support heave_warnings
  nlohmann_json::nlohmann_json GTest::gtest_main)
# The loop's internals (core/src: the lanes and the disturbance's recurrence) are tested directly too.
target_include_directories(heave_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_compile_options(heave_core_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
gtest_discover_tests(heave_core_tests DISCOVERY_TIMEOUT 60)

# The online planner's tests replace operator new (to count allocations): their own executable.
add_executable(heave_online_planner_tests core/online_planner_test.cpp support/allocation_counter.cpp)
target_link_libraries(heave_online_planner_tests PRIVATE heave_core heave_test_support heave_warnings GTest::gtest_main)
gtest_discover_tests(heave_online_planner_tests DISCOVERY_TIMEOUT 60)

if(NOT HEAVE_BUILD_SERVICE)
  return()
endif()

add_executable(heave_api_tests
  api/json_writer_test.cpp
  api/plan_handler_test.cpp
  api/schedule_handler_test.cpp
  api/simulate_handler_test.cpp
  api/simulation_validation_test.cpp
  api/compare_handler_test.cpp
  api/montecarlo_handler_test.cpp
  api/stream_codec_test.cpp
  api/envelope_handler_test.cpp
  api/mission_import_test.cpp
  api/mission_export_test.cpp
  api/guarantee_advice_test.cpp
  api/energy_handler_test.cpp
  api/least_energy_bounds_test.cpp
)
target_link_libraries(heave_api_tests PRIVATE heave_api heave_test_support heave_warnings GTest::gtest_main)
# The validation test reads the core's sources for every field name its checks can return.
target_compile_definitions(heave_api_tests PRIVATE HEAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(heave_api_tests DISCOVERY_TIMEOUT 60)

add_executable(heave_cli_tests cli/cli_test.cpp)
target_link_libraries(heave_cli_tests PRIVATE heave_test_support heave_warnings nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(heave_cli_tests PRIVATE HEAVE_BINARY="$<TARGET_FILE:heave>")
add_dependencies(heave_cli_tests heave)
gtest_discover_tests(heave_cli_tests DISCOVERY_TIMEOUT 60)
add_subdirectory(server)
