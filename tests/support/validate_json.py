#!/usr/bin/env python3
"""Validates a JSON file against a JSON Schema (draft 2020-12). Exit 0 when valid; else prints
the first error with its JSON path and exits 1. Used by the tests (Debian's python3-jsonschema)."""
import json
import sys

import jsonschema


def main() -> int:
    schema_path, document_path = sys.argv[1], sys.argv[2]
    with open(schema_path) as f:
        schema = json.load(f)
    with open(document_path) as f:
        document = json.load(f)
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
    if errors:
        e = errors[0]
        print(f"{document_path}: at /{'/'.join(str(p) for p in e.absolute_path)}: {e.message}")
        return 1
    print(f"{document_path}: valid")
    return 0


if __name__ == "__main__":
    sys.exit(main())
