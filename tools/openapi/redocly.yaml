# Redocly CLI lint configuration for api/openapi.json (run by scripts/test_openapi.sh).
extends:
  - recommended
rules:
  # The service has no licence text of its own to point to.
  info-license: off
  info-license-url: off
  # Every object schema of the document closes itself with additionalProperties: false. Left at its
  # default, this rule also injects "no unevaluated properties" into every subschema, including the
  # oneOf and anyOf variants that name only the fields they are about, and then refuses valid
  # examples. With the option the rule validates the examples against the schemas as written
  # (validate-responses.mjs validates them with ajv too).
  no-invalid-media-type-examples:
    severity: warn
    allowAdditionalProperties: true
