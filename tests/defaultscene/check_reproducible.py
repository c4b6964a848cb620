#!/usr/bin/env python3
"""Checks that scripts/make-default-scene.py reproduces the committed scenes/default.glb byte for byte
(so the file is neither stale nor dependent on when or where it was generated).

    python3 tests/defaultscene/check_reproducible.py REPO_ROOT WORKDIR

Exit 0 when identical, 1 when not (with the sizes and the first differing offset), 2 when the
generator fails or a file cannot be read.
"""

import os
import subprocess
import sys


def main(argv):
    if len(argv) != 2:
        print("usage: check_reproducible.py REPO_ROOT WORKDIR", file=sys.stderr)
        return 2
    root, workdir = argv
    committed = os.path.join(root, "scenes", "default.glb")
    fresh = os.path.join(workdir, "default.regenerated.glb")
    os.makedirs(workdir, exist_ok=True)
    run = subprocess.run([sys.executable, os.path.join(root, "scripts", "make-default-scene.py"), "--out", fresh],
                         capture_output=True, text=True, timeout=300)
    if run.returncode != 0:
        print(f"scripts/make-default-scene.py failed ({run.returncode}):\n{run.stdout}{run.stderr}")
        return 2
    try:
        with open(committed, "rb") as f:
            a = f.read()
        with open(fresh, "rb") as f:
            b = f.read()
    except OSError as e:
        print(f"{e.filename}: cannot read: {e.strerror}")
        return 2
    if a == b:
        print(f"{committed}: reproduced byte for byte ({len(a)} bytes)")
        return 0
    first = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
    print(f"{committed} ({len(a)} bytes) differs from a fresh run ({fresh}, {len(b)} bytes) first at byte "
          f"{first}; regenerate it with: python3 scripts/make-default-scene.py")
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
