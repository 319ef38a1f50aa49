find_package(PkgConfig REQUIRED)
# Debian's cpp-httplib ships no CMake package; its pkg-config flags (OpenSSL, zlib, brotli) are
# mandatory: without them the class layout differs from the shared library's.
pkg_check_modules(CPPHTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)

add_library(heave_http STATIC http_server.cpp)
target_include_directories(heave_http PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heave_http PUBLIC heave_api PkgConfig::CPPHTTPLIB Threads::Threads PRIVATE heave_warnings)

add_executable(heave main.cpp cli_commands.cpp)
target_link_libraries(heave PRIVATE heave_http heave_api CLI11::CLI11 heave_warnings)
target_compile_definitions(heave PRIVATE HEAVE_VERSION="${PROJECT_VERSION}")
