# The Python module (pybind11 and Python from Debian: python3-dev, python3-pybind11). It is built into
# build/python/heave/ beside a copy of the package's Python files, so that
#   PYTHONPATH=build/python python3 -c 'import heave'
# works from the build tree; scripts/test_python.sh runs python/tests with pytest against it.
# Debian's interpreter, whose packages (python3-dev, python3-numpy, python3-pytest) the scripts
# install, rather than another python3 first on PATH; -DPython3_EXECUTABLE=... chooses another.
if(EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(heave_python MODULE heave_module.cpp)
target_link_libraries(heave_python PRIVATE heave::api heave::core)
set(HEAVE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/heave)
set_target_properties(heave_python PROPERTIES OUTPUT_NAME _heave LIBRARY_OUTPUT_DIRECTORY ${HEAVE_PYTHON_DIR})
# The package's Python files (configure_file re-copies a changed one at the next build).
configure_file(heave/__init__.py ${HEAVE_PYTHON_DIR}/__init__.py COPYONLY)
