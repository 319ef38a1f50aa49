# Small programs that use heave as a library; ctest runs each (a non-zero exit fails it). Each is also
# what tests/package/ builds against the installed package.
set(HEAVE_EXAMPLES plan_depth_change online_loop)
foreach(example IN LISTS HEAVE_EXAMPLES)
  add_executable(heave_example_${example} ${example}.cpp)
  target_link_libraries(heave_example_${example} PRIVATE heave::core heave_warnings)
  add_test(NAME example.${example} COMMAND heave_example_${example})
endforeach()
