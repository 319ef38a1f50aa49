#!/usr/bin/env bash
# The Python module (python/, docs in README 'Use heave as a library'): builds it into
# $HEAVE_BUILD/python (-DHEAVE_BUILD_PYTHON=ON) and runs python/tests with pytest against it, with the
# CLI beside it (HEAVE_BINARY) for the tests that compare the documents with the CLI's. Any pytest exit
# status but 0 fails, 5 (no test collected) included.
source "$(dirname "$0")/lib.sh"
apt_ensure "${HEAVE_PYTHON_PACKAGES[@]}"
if ! grep -q '^HEAVE_BUILD_PYTHON:BOOL=ON' "$HEAVE_BUILD/CMakeCache.txt" 2>/dev/null; then
  heave_configure_and_build -DHEAVE_BUILD_PYTHON=ON
fi
cmake --build "$HEAVE_BUILD" --target heave_python heave -j "$(nproc)" >/dev/null
# The interpreter the module was built for (python/CMakeLists.txt: Debian's /usr/bin/python3).
python=$(sed -n 's/^Python3_EXECUTABLE:FILEPATH=//p' "$HEAVE_BUILD/CMakeCache.txt")
cd "$HEAVE_ROOT"
HEAVE_BINARY="$HEAVE_BUILD/server/heave" PYTHONPATH="$HEAVE_BUILD/python" PYTHONDONTWRITEBYTECODE=1 \
  "${python:-python3}" -m pytest -q -p no:cacheprovider python/tests
