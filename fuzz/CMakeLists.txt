# libFuzzer targets, one per request document. Needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ -DHEAVE_FUZZ=ON
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HEAVE_FUZZ needs clang (libFuzzer)")
endif()

# import: the mission file readers (MOOS .bhv, QGC .plan, QGC WPL 110), the format detected from the bytes.
set(HEAVE_FUZZ_HANDLERS plan schedule simulate compare montecarlo import)
# The simulation endpoints' plant-step budgets are divided by api::kFuzzBudgetDivisor here (limits.hpp):
# under the sanitizers a request at the full budget would outlast libFuzzer's -timeout.
target_compile_definitions(heave_api PUBLIC HEAVE_FUZZ_BUDGET)
foreach(name IN LISTS HEAVE_FUZZ_HANDLERS)
  add_executable(heave_fuzz_${name} fuzz_api.cpp)
  target_compile_definitions(heave_fuzz_${name} PRIVATE HEAVE_FUZZ_HANDLER=heave::api::handle_${name})
  target_compile_options(heave_fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(heave_fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(heave_fuzz_${name} PRIVATE heave_api)
endforeach()
