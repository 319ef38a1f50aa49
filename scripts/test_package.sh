#!/usr/bin/env bash
# heave as a CMake package, as another project sees it:
#   1. `cmake --install` of the main build into a temporary prefix, then an out-of-tree project
#      (tests/package/) that finds it with find_package(heave CONFIG) and links heave::core and
#      heave::api; its programs must run and succeed;
#   2. the core alone (-DHEAVE_BUILD_SERVICE=OFF, no tests or benchmarks): it configures and builds
#      without the service's dependencies being looked up, installs, and the consumer builds against it.
# Needs the main build (scripts/test.sh builds it first; standalone, it builds it).
source "$(dirname "$0")/lib.sh"
[ -f "$HEAVE_BUILD/build.ninja" ] || heave_configure_and_build
cmake --build "$HEAVE_BUILD" --target heave_core heave_api -j "$(nproc)" >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
consumer() {  # consumer PREFIX NAME: builds tests/package against PREFIX and runs its programs
  cmake -S "$HEAVE_ROOT/tests/package" -B "$work/$2" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$1" -DHEAVE_EXAMPLES_DIR="$HEAVE_ROOT/examples" >/dev/null
  cmake --build "$work/$2" -j "$(nproc)" >/dev/null
  "$work/$2/consumer_plan" >/dev/null
  "$work/$2/consumer_online" >/dev/null
  if [ -x "$work/$2/consumer_api" ]; then "$work/$2/consumer_api" >/dev/null; fi
}

cmake --install "$HEAVE_BUILD" --prefix "$work/full" >/dev/null
test -f "$work/full/lib/cmake/heave/heaveConfig.cmake"
test -f "$work/full/lib/cmake/heave/heaveConfigVersion.cmake"
test -f "$work/full/include/heave/planner.hpp"
test -f "$work/full/include/heave/api/handlers.hpp"
consumer "$work/full" full-consumer
test -x "$work/full-consumer/consumer_api"
echo "heave: package: find_package(heave) + heave::core + heave::api from an installed prefix: ok"

# The core alone. A dependency of the service found here would be a lookup HEAVE_BUILD_SERVICE=OFF
# should not make: its cache must hold none of their entries (the main build's holds them all).
cmake -S "$HEAVE_ROOT" -B "$work/core-build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHEAVE_BUILD_SERVICE=OFF \
  -DHEAVE_BUILD_TESTS=OFF -DHEAVE_BUILD_BENCH=OFF -DHEAVE_BUILD_EXAMPLES=OFF \
  ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} > "$work/core-configure.log"
service_lookups='^(nlohmann_json|CLI11|spdlog|fmt)_DIR:|^pkgcfg_lib_CPPHTTPLIB|^CPPHTTPLIB'
grep -Eq "$service_lookups" "$HEAVE_BUILD/CMakeCache.txt"
if grep -E "$service_lookups" "$work/core-build/CMakeCache.txt" >&2; then
  echo "heave: package: the core-only build looked up the service dependencies above" >&2
  exit 1
fi
cmake --build "$work/core-build" -j "$(nproc)" >/dev/null
cmake --install "$work/core-build" --prefix "$work/core" >/dev/null
test ! -e "$work/core/include/heave/api"
consumer "$work/core" core-consumer
test ! -e "$work/core-consumer/consumer_api"
echo "heave: package: core-only build (HEAVE_BUILD_SERVICE=OFF) installed and consumed: ok"
