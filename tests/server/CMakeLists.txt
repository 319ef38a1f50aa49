# The HTTP service, in process and as the heave executable. Only support/http_client.cpp includes
# httplib.h.
add_library(heave_test_http_client STATIC support/http_client.cpp)
target_include_directories(heave_test_http_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heave_test_http_client PRIVATE PkgConfig::CPPHTTPLIB heave_warnings)

add_executable(heave_server_tests
  concurrency_test.cpp
  cors_test.cpp
  endpoints_test.cpp
  errors_test.cpp
  headers_test.cpp
  log_test.cpp
  front_test.cpp
  observability_test.cpp
  openapi_contract_test.cpp
  request_head_test.cpp
  listener_test.cpp
  shutdown_test.cpp
  signal_test.cpp
  static_files_test.cpp
  stream_test.cpp
  stream_transport_test.cpp
)
target_link_libraries(heave_server_tests PRIVATE heave_http heave_test_http_client heave_test_support heave_warnings
  nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(heave_server_tests PRIVATE HEAVE_BINARY="$<TARGET_FILE:heave>" HEAVE_VERSION="${PROJECT_VERSION}")
add_dependencies(heave_server_tests heave)
gtest_discover_tests(heave_server_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
