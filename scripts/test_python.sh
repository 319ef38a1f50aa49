#!/usr/bin/env bash
# The Python module: builds it into $HEAVE_BUILD/python (-DHEAVE_BUILD_PYTHON=ON) and runs python/tests
# with pytest against it. Any pytest exit status but 0 fails, 5 (no test collected) included.
source "$(dirname "$0")/lib.sh"
apt_ensure "${HEAVE_PYTHON_PACKAGES[@]}"
if ! grep -q '^HEAVE_BUILD_PYTHON:BOOL=ON' "$HEAVE_BUILD/CMakeCache.txt" 2>/dev/null; then
  heave_configure_and_build -DHEAVE_BUILD_PYTHON=ON
fi
cmake --build "$HEAVE_BUILD" --target heave_python -j "$(nproc)" >/dev/null
cd "$HEAVE_ROOT"
PYTHONPATH="$HEAVE_BUILD/python" PYTHONDONTWRITEBYTECODE=1 python3 -m pytest -q -p no:cacheprovider python/tests
