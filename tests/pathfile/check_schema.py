#!/usr/bin/env python3
"""Checks docs/path.schema.json against the example corpus: every good example and every JSON example in
docs/path-format.md validates; every bad example is rejected, except the READER_ONLY ones, whose faults a
JSON Schema cannot express (they must pass the schema, so this list stays exact).

usage: check_schema.py SCHEMA GOOD_DIR BAD_DIR DOC_MD      exit 0 ok, 1 failures, 77 jsonschema missing
"""
import importlib.metadata
import json
import math
import pathlib
import re
import sys

try:
    import jsonschema
except ImportError:
    print("python3-jsonschema is not installed (scripts/install-deps.sh installs it); skipping")
    sys.exit(77)

# Faults only the reader detects: order between values, counts tied to other keys, exact last values.
READER_ONLY = {
    "fov-keys-not-increasing", "roll-not-increasing",
    "k1-not-less-than-k2", "k1-above-default-k2", "t1-greater-than-t2",
    "velocity-not-to-one", "velocity-not-increasing",
    "times-wrong-count", "times-wrong-count-closed", "times-not-increasing", "times-last-not-duration",
    "points-duplicate-consecutive", "points-duplicate-closed-last-first", "points-all-equal",
    "keyed-rotation-not-unit", "keyed-rotations-count",
}


class NotJson(Exception):
    pass


def strict_pairs(pairs):
    keys = [k for k, _ in pairs]
    if len(keys) != len(set(keys)):
        raise NotJson("duplicate key")
    return dict(pairs)


def strict_float(text):
    value = float(text)
    if not math.isfinite(value):
        raise NotJson("number overflow: " + text)
    return value


def load(text):
    """Like the reader: duplicate keys and overflowing numbers are errors, not silently accepted."""
    try:
        return json.loads(text, object_pairs_hook=strict_pairs, parse_float=strict_float,
                          parse_constant=lambda c: (_ for _ in ()).throw(NotJson(c)))
    except (ValueError, NotJson) as e:
        raise NotJson(str(e))


def main():
    schema_path, good_dir, bad_dir, doc_md = map(pathlib.Path, sys.argv[1:5])
    schema = json.loads(schema_path.read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    failures = []

    goods = [(p.name, p.read_text()) for p in sorted(good_dir.glob("*.json"))]
    blocks = re.findall(r"```json\n(.*?)```", doc_md.read_text(), re.S)
    goods += [(f"{doc_md.name} example {i + 1}", b) for i, b in enumerate(blocks)]
    if len(goods) < 10:
        failures.append(f"expected at least 10 good examples, found {len(goods)}")
    for name, text in goods:
        errors = [e.message for e in validator.iter_errors(load(text))]
        if errors:
            failures.append(f"good {name} fails the schema: {errors[0]}")

    bads = sorted(bad_dir.glob("*.json"))
    missing = READER_ONLY - {p.stem for p in bads}
    if missing:
        failures.append(f"READER_ONLY names files that do not exist: {sorted(missing)}")
    rejected = 0
    for path in bads:
        try:
            valid = validator.is_valid(load(path.read_text()))
        except NotJson:
            valid = False
        if path.stem in READER_ONLY and not valid:
            failures.append(f"bad {path.name} is in READER_ONLY but the schema rejects it; remove it from the list")
        elif path.stem not in READER_ONLY and valid:
            failures.append(f"bad {path.name} passes the schema")
        rejected += not valid

    for f in failures:
        print("FAIL:", f)
    print(f"{len(goods)} good examples, {len(bads)} bad examples ({rejected} rejected by the schema, "
          f"{len(READER_ONLY)} reader-only), jsonschema {importlib.metadata.version('jsonschema')}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
