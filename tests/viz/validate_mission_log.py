#!/usr/bin/env python3
"""Validates mission logs against docs/mission-log.schema.json (JSON Schema 2020-12).

    validate_mission_log.py SCHEMA LOG [LOG...]

Exit 0 when every log is valid, 1 when one is not (each error printed with its JSON path), 3 when the
python3-jsonschema package is missing (scripts/install-deps.sh installs it).
"""
import json
import sys

try:
    import jsonschema
except ImportError:
    print("validate_mission_log.py: python3-jsonschema is not installed (scripts/install-deps.sh)", file=sys.stderr)
    sys.exit(3)


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1]) as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    bad = 0
    for path in sys.argv[2:]:
        with open(path) as f:
            log = json.load(f)
        errors = sorted(validator.iter_errors(log), key=lambda e: list(e.absolute_path))
        for e in errors[:20]:
            where = "/".join(str(p) for p in e.absolute_path) or "(top)"
            print(f"{path}: {where}: {e.message[:300]}", file=sys.stderr)
        if errors:
            bad += 1
            print(f"{path}: {len(errors)} schema error(s)", file=sys.stderr)
        else:
            print(f"{path}: valid")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
