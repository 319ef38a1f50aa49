# An out-of-tree consumer of the installed package (scripts/test_package.sh): it knows heave only
# through find_package, as another project would.
cmake_minimum_required(VERSION 3.25)
project(heave_consumer LANGUAGES CXX)

find_package(heave 0.1 CONFIG REQUIRED)

# The core alone: the examples, compiled from heave's sources against the installed headers.
add_executable(consumer_plan ${HEAVE_EXAMPLES_DIR}/plan_depth_change.cpp)
target_link_libraries(consumer_plan PRIVATE heave::core)
add_executable(consumer_online ${HEAVE_EXAMPLES_DIR}/online_loop.cpp)
target_link_libraries(consumer_online PRIVATE heave::core)

# The JSON documents, when the package has them.
if(heave_HAS_API)
  add_executable(consumer_api api_consumer.cpp)
  target_link_libraries(consumer_api PRIVATE heave::api)
endif()
