add_library(heave_core
  src/arc.cpp
  src/approach.cpp
  src/arrive_by.cpp
  src/feasibility.cpp
  src/model.cpp
  src/plan.cpp
  src/presets.cpp
  src/planner.cpp
  src/result.cpp
  src/schedule.cpp
)
target_include_directories(heave_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(heave_core PRIVATE heave_warnings)
target_compile_features(heave_core PUBLIC cxx_std_20)
