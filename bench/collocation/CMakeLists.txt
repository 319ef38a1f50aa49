# Direct-collocation comparison with IPOPT (optional: -DHEAVE_WITH_IPOPT=ON; Debian package
# coinor-libipopt-dev). Builds the NLP library, the runner heave_bench_collocation and, with the
# tests, heave_collocation_tests (tests/collocation/).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(heave_collocation STATIC collocation.cpp least_energy_study.cpp replay.cpp)
target_include_directories(heave_collocation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# IPOPT's headers stay private to the library; PkgConfig's imported include dirs are SYSTEM.
target_link_libraries(heave_collocation PUBLIC heave_core PRIVATE PkgConfig::IPOPT heave_warnings)

add_executable(heave_bench_collocation bench_collocation.cpp)
target_link_libraries(heave_bench_collocation PRIVATE heave_collocation heave_warnings CLI11::CLI11)
add_executable(heave_bench_least_energy bench_least_energy.cpp)
target_link_libraries(heave_bench_least_energy PRIVATE heave_collocation heave_warnings CLI11::CLI11)

if(HEAVE_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/collocation ${PROJECT_BINARY_DIR}/tests/collocation)
endif()
