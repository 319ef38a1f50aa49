find_package(PkgConfig REQUIRED)
# Debian's cpp-httplib ships no CMake package; its pkg-config flags (OpenSSL, zlib, brotli) are
# mandatory: without them the class layout differs from the shared library's. GLOBAL: the server
# tests' HTTP client links it too.
pkg_check_modules(CPPHTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
find_package(Threads REQUIRED)
find_package(spdlog REQUIRED)

# The HTTP service. Only http_server.cpp includes httplib.h.
add_library(heave_http STATIC
  buffered_sink.cpp
  connection_front.cpp
  cors.cpp
  listener.cpp
  http_headers.cpp
  http_server.cpp
  log.cpp
  metrics.cpp
  request_head.cpp
  routes.cpp
  setpoint_emitter.cpp
  stream_route.cpp
  transport_problems.cpp
)
target_include_directories(heave_http PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heave_http PUBLIC heave_api spdlog::spdlog Threads::Threads
  PRIVATE PkgConfig::CPPHTTPLIB heave_warnings)

add_executable(heave main.cpp cli_commands.cpp)
target_link_libraries(heave PRIVATE heave_http heave_api CLI11::CLI11 heave_warnings)
target_compile_definitions(heave PRIVATE HEAVE_VERSION="${PROJECT_VERSION}")
