#!/usr/bin/env python3
"""`flythrough check --format json` against the JSON schema in docs/check.md (its first ```json block after
"## JSON schema"), on the default fly-through and on a path through a quad (a document with findings).

    python3 tests/app/check_schema_test.py FLYTHROUGH SOURCE_DIR
"""
import json
import pathlib
import subprocess
import sys
import tempfile

import jsonschema


def schema(doc: pathlib.Path) -> dict:
    text = doc.read_text(encoding="utf-8")
    after = text[text.index("## JSON schema"):]
    start = after.index("```json\n") + len("```json\n")
    return json.loads(after[start:after.index("```", start)])


def main() -> int:
    exe, source = sys.argv[1], pathlib.Path(sys.argv[2])
    checker = jsonschema.Draft202012Validator(schema(source / "docs" / "check.md"))
    with tempfile.TemporaryDirectory() as tmp:
        path = pathlib.Path(tmp) / "crossing.json"
        path.write_text('{"duration": 2, "fps": 10, "curve": {"points": [[0, 0, 3], [0, 0, -2.5]]}}')
        runs = [[], [str(source / "tests/data/gltf/quad.gltf"), str(path)]]
        for args in runs:
            result = subprocess.run([exe, "check", *args, "--format", "json"], capture_output=True, text=True)
            if result.returncode not in (0, 1):
                print(f"check {args}: exit {result.returncode}: {result.stderr}")
                return 1
            errors = list(checker.iter_errors(json.loads(result.stdout)))
            for error in errors:
                print(f"check {args}: {list(error.absolute_path)}: {error.message}")
            if errors:
                return 1
    print("check_schema_test: both documents match docs/check.md's schema")
    return 0


if __name__ == "__main__":
    sys.exit(main())
