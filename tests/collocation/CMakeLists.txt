# Built from bench/collocation (only with -DHEAVE_WITH_IPOPT=ON and the tests enabled).
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(heave_collocation_tests collocation_test.cpp least_energy_test.cpp)
target_link_libraries(heave_collocation_tests PRIVATE heave_collocation heave_warnings GTest::gtest_main)
gtest_discover_tests(heave_collocation_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
