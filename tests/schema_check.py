#!/usr/bin/env python3
"""Validates graph files against docs/graph.schema.json (Debian's python3-jsonschema).

usage: schema_check.py SCHEMA --valid FILE... --invalid FILE...
Every --valid file must pass and every --invalid file must fail; exits 1 otherwise.
"""
import json
import sys

import jsonschema


def main(argv):
    schema = json.load(open(argv[1]))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    mode, failures, checked = None, 0, 0
    for arg in argv[2:]:
        if arg in ("--valid", "--invalid"):
            mode = arg
            continue
        with open(arg) as f:
            errors = list(validator.iter_errors(json.load(f)))
        checked += 1
        if mode == "--valid" and errors:
            failures += 1
            for e in errors:
                print(f"{arg}: schema error at /{'/'.join(map(str, e.path))}: {e.message}")
        elif mode == "--invalid" and not errors:
            failures += 1
            print(f"{arg}: expected a schema error, found none")
    print(f"{checked - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
