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
  # Every object schema of the document closes itself with additionalProperties: false. Left at its
  # default, this rule also injects "no unevaluated properties" into every subschema, including the
  # if/then/else and oneOf branches that name only the fields they are about, and then refuses valid
  # examples ("must match else schema"). With the option the rule validates the examples against the
  # schemas as written (validate-responses.mjs validates them with ajv too).
  no-invalid-media-type-examples:
    severity: warn
    allowAdditionalProperties: true
