add_library(heave_core
  src/arc.cpp
  src/approach.cpp
  src/arrive_by.cpp
  src/baselines.cpp
  src/disturbance.cpp
  src/envelope.cpp
  src/envelope_statistics.cpp
  src/feasibility.cpp
  src/guarantee_advice.cpp
  src/guarantee_report.cpp
  src/metrics.cpp
  src/model.cpp
  src/monte_carlo.cpp
  src/monte_carlo_batch.cpp
  src/online_planner.cpp
  src/pid.cpp
  src/plan.cpp
  src/power.cpp
  src/least_energy.cpp
  src/coast_plan.cpp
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
# heave::core inside this build, the same name as the installed package's (cmake/install.cmake).
add_library(heave::core ALIAS heave_core)
# HEAVE_PIC: position-independent code for linking into a shared object (the Python module).
set_target_properties(heave_core PROPERTIES EXPORT_NAME core OUTPUT_NAME heave_core
  POSITION_INDEPENDENT_CODE ${HEAVE_PIC})
find_package(Threads REQUIRED)
target_link_libraries(heave_core PUBLIC Threads::Threads)
target_include_directories(heave_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(heave_core PRIVATE $<BUILD_INTERFACE:heave_warnings>)
# The lanes of the closed loop (src/lanes.hpp) are GCC vectors: no contraction into fused multiply-adds,
# so that a lane's numbers are a single run's; and no note that 64-byte vectors pass differently on
# AVX-512 (they never cross a library boundary).
target_compile_options(heave_core PRIVATE -ffp-contract=off $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
target_compile_features(heave_core PUBLIC cxx_std_20)
