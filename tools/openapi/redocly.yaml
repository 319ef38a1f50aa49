# Redocly CLI lint configuration for api/openapi.json (run by scripts/test_openapi.sh).
extends:
  - recommended
rules:
  # The service has no licence text of its own to point to.
  info-license: off
  info-license-url: off
  # GET endpoints take no input and so have no 4xx of their own; the POST operations document 400,
  # 413, 415 and 422, which tests/server/openapi_contract_test.cpp enforces.
  operation-4xx-response: off
