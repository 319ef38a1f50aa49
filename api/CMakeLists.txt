# The OpenAPI document is the contract: served as is, linted in CI, embedded here at build time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json HEAVE_OPENAPI_JSON)
configure_file(src/openapi_document.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json)

add_library(heave_api
  src/controller_codec.cpp
  src/envelope_codec.cpp
  src/guarantee_advice.cpp
  src/power_codec.cpp
  src/handlers.cpp
  src/json_writer.cpp
  src/mavlink_items.cpp
  src/mission_codec.cpp
  src/mission_export.cpp
  src/mission_import.cpp
  src/mission_text.cpp
  src/mission_writers.cpp
  src/monte_carlo_codec.cpp
  src/monte_carlo_shards.cpp
  src/moos_reader.cpp
  src/plan_codec.cpp
  src/problem.cpp
  src/qgc_readers.cpp
  src/reader.cpp
  src/simulation_checks.cpp
  src/simulation_fields.cpp
  src/simulation_handlers.cpp
  src/simulation_reader.cpp
  src/simulation_reference.cpp
  src/simulation_writer.cpp
  src/stream_codec.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp
)
add_library(heave::api ALIAS heave_api)
set_target_properties(heave_api PROPERTIES EXPORT_NAME api OUTPUT_NAME heave_api
  POSITION_INDEPENDENT_CODE ${HEAVE_PIC})
target_include_directories(heave_api PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(fmt REQUIRED)
target_link_libraries(heave_api PUBLIC heave_core nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt $<BUILD_INTERFACE:heave_warnings>)
# GCC 12 at -O3 with -fPIC (the Python module's build) reports a false -Wrestrict inside std::string's
# operator+ in reader.cpp (GCC bug 105651).
set_source_files_properties(src/reader.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>")
# The document is one raw string literal of ~290 KB, which GCC and Clang both take; Clang's
# -Wpedantic notes that the standard only guarantees 65536 characters.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:Clang>:-Wno-overlength-strings>")
