add_library(heave_core
  src/arc.cpp
  src/approach.cpp
  src/arrive_by.cpp
  src/baselines.cpp
  src/disturbance.cpp
  src/feasibility.cpp
  src/guarantee_advice.cpp
  src/guarantee_report.cpp
  src/metrics.cpp
  src/model.cpp
  src/monte_carlo.cpp
  src/monte_carlo_batch.cpp
  src/pid.cpp
  src/plan.cpp
  src/presets.cpp
  src/planner.cpp
  src/reference.cpp
  src/result.cpp
  src/schedule.cpp
  src/sensor.cpp
  src/simulation.cpp
  src/simulation_config.cpp
  src/sliding_mode.cpp
  src/tracking_comparison.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(heave_core PUBLIC Threads::Threads)
target_include_directories(heave_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(heave_core PRIVATE heave_warnings)
target_compile_features(heave_core PUBLIC cxx_std_20)
