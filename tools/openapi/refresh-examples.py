#!/usr/bin/env python3
"""Regenerates the response examples of api/openapi.json from the heave binary, so that they stay real outputs.

For every POST operation whose operationId is a heave subcommand (simulate, compare, montecarlo):
  - each 200 example named like a request example becomes the binary's answer to that request,
  - each error example with an x-heave-request becomes the binary's problem document for that request.
The document is rewritten with the formatting it has (json.dump, indent 2), so only the examples change.
validate-responses.mjs checks the same pairs against the live server, so a stale example fails the tests.

Usage: python3 tools/openapi/refresh-examples.py [path/to/heave]   (default: build/server/heave)
"""
import json
import os
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DOC = os.path.join(ROOT, "api", "openapi.json")
HEAVE = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "server", "heave"))
COMMANDS = {"simulate", "compare", "montecarlo"}


def answer(command, request, expect_ok):
    p = subprocess.run([HEAVE, command, "-"], input=json.dumps(request), capture_output=True, text=True, check=False)
    if (p.returncode == 0) != expect_ok:
        sys.exit(f"heave {command} exited with {p.returncode} for {json.dumps(request)}:\n{p.stderr}")
    return json.loads(p.stdout if expect_ok else p.stderr)


def main():
    with open(DOC, encoding="utf-8") as f:
        doc = json.load(f)
    changed = 0
    for path, item in doc["paths"].items():
        op = item.get("post")
        if not op or op["operationId"] not in COMMANDS:
            continue
        command = op["operationId"]
        requests = op["requestBody"]["content"]["application/json"].get("examples", {})
        for status, response in op["responses"].items():
            for media in response.get("content", {}).values():
                for name, example in media.get("examples", {}).items():
                    if status == "200" and name in requests:
                        value = answer(command, requests[name]["value"], True)
                    elif "x-heave-request" in example:
                        value = answer(command, example["x-heave-request"], False)
                        if str(value.get("status")) != status:
                            sys.exit(f"{path} {status} {name}: the binary answered status {value.get('status')}")
                    else:
                        continue
                    changed += example.get("value") != value
                    example["value"] = value
    with open(DOC, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=2, ensure_ascii=False)
        f.write("\n")
    print(f"refresh-examples: {changed} example(s) changed")


if __name__ == "__main__":
    main()
