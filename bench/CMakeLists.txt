find_package(benchmark REQUIRED)

# The planner before issue 17 (commit 22a8129), frozen under namespace heave_v1: the side-by-side
# reference of heave_bench_planner's "_before" benchmarks (docs/performance.md). Not installed.
add_library(heave_planner_v1 STATIC
  reference/v1/arc.cpp reference/v1/approach.cpp reference/v1/plan.cpp reference/v1/planner.cpp)
target_include_directories(heave_planner_v1 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/reference/v1)
target_link_libraries(heave_planner_v1 PUBLIC heave_core PRIVATE heave_warnings)

add_executable(heave_bench_planner bench_planner.cpp)
target_link_libraries(heave_bench_planner PRIVATE heave_core heave_planner_v1 heave_warnings benchmark::benchmark_main)

# update() of the online planner: median and worst over a million random updates (docs/performance.md).
add_executable(heave_bench_online_planner bench_online_planner.cpp)
target_link_libraries(heave_bench_online_planner PRIVATE heave_core heave_warnings benchmark::benchmark_main)

add_executable(heave_bench_simulation bench_simulation.cpp)
target_link_libraries(heave_bench_simulation PRIVATE heave_core heave_warnings benchmark::benchmark_main)

# The deterministic tables of docs/simulation.md.
add_executable(heave_simulation_figures simulation_figures.cpp)
target_link_libraries(heave_simulation_figures PRIVATE heave_core heave_warnings)
target_include_directories(heave_simulation_figures PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

if(NOT HEAVE_BUILD_SERVICE)
  return()
endif()

# Cost of a request against its size, through the api handlers (docs/performance.md).
add_executable(heave_bench_cost_scaling bench_cost_scaling.cpp)
target_link_libraries(heave_bench_cost_scaling PRIVATE heave_api heave_warnings benchmark::benchmark_main)

# The JSON of a trajectory: the /plan handler on the load body, the number formatting inside it.
find_package(fmt REQUIRED)
add_executable(heave_bench_serialisation bench_serialisation.cpp)
target_link_libraries(heave_bench_serialisation PRIVATE heave_api fmt::fmt heave_warnings benchmark::benchmark_main)
target_compile_definitions(heave_bench_serialisation PRIVATE HEAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The section-5 Monte-Carlo through run_monte_carlo() and through the loop it replaced, side by side
# (docs/performance.md, issue 16).
add_executable(heave_bench_monte_carlo bench_monte_carlo.cpp)
target_link_libraries(heave_bench_monte_carlo PRIVATE heave_core heave_warnings benchmark::benchmark)
target_include_directories(heave_bench_monte_carlo PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
