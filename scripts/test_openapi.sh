#!/usr/bin/env bash
# The OpenAPI checks: lints api/openapi.json with Redocly CLI and validates real responses of
# `heave serve` (started on an ephemeral port of 127.0.0.1 by the script) against it with ajv.
# Run by scripts/test.sh after the build; the npm packages are pinned in tools/openapi.
source "$(dirname "$0")/lib.sh"
heave_ensure_node
[ -x "$HEAVE_BUILD/server/heave" ] || heave_configure_and_build
cd "$HEAVE_ROOT/tools/openapi"
npm ci --no-audit --no-fund --loglevel=error
# No usage telemetry nor update checks: the only network the tests use is the package registries.
export REDOCLY_TELEMETRY=off REDOCLY_SUPPRESS_UPDATE_NOTICE=true
npx --no-install redocly lint --config redocly.yaml ../../api/openapi.json
node validate-responses.mjs "$HEAVE_BUILD/server/heave"
