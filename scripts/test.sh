#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and runs every test: the C++ suites (ctest), then the rest.
# CI runs exactly this (.ci/run).
source "$(dirname "$0")/lib.sh"
apt_ensure "${HEAVE_BUILD_PACKAGES[@]}" "${HEAVE_PYTHON_PACKAGES[@]}"
heave_configure_and_build -DHEAVE_BUILD_PYTHON=ON
(cd "$HEAVE_BUILD" && ctest --output-on-failure -j "$(nproc)" --timeout 600)
"$HEAVE_ROOT/scripts/test_python.sh"
"$HEAVE_ROOT/scripts/test_web.sh"
"$HEAVE_ROOT/scripts/test_robustness.sh"
"$HEAVE_ROOT/scripts/test_deploy.sh"
"$HEAVE_ROOT/scripts/test_openapi.sh"
"$HEAVE_ROOT/scripts/test_client.sh"
"$HEAVE_ROOT/scripts/test_service.sh"
"$HEAVE_ROOT/scripts/test_package.sh"
"$HEAVE_ROOT/scripts/test_montecarlo_shards.sh"
"$HEAVE_ROOT/scripts/test_style.sh"
echo "heave: all tests passed"
