#!/usr/bin/env python3
"""Checks that scenes/test/make-test-scenes.py reproduces every committed scenes/test/*.gltf byte for
byte, and writes no scene that is not committed (so the goldens render what the generator makes).

    python3 tests/golden/check_test_scenes.py REPO_ROOT WORKDIR [FOLDER GENERATOR]

FOLDER and GENERATOR (default scenes/test and make-test-scenes.py) check another generated folder,
e.g. scenes/test/deform make-deform-scenes.py.

Exit 0 when all are identical, 1 when not (naming each file and the first differing byte), 2 when the
generator fails.
"""

import os
import shutil
import subprocess
import sys


def main(argv):
    if len(argv) not in (2, 4):
        print("usage: check_test_scenes.py REPO_ROOT WORKDIR [FOLDER GENERATOR]", file=sys.stderr)
        return 2
    root, work = argv[:2]
    folder, generator_name = argv[2:] if len(argv) == 4 else ("scenes/test", "make-test-scenes.py")
    committed_dir = os.path.join(root, folder)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    generator = os.path.join(committed_dir, generator_name)
    run = subprocess.run([sys.executable, generator, "--out", work], capture_output=True, text=True, timeout=300)
    if run.returncode != 0:
        print(f"{generator} failed ({run.returncode}):\n{run.stdout}{run.stderr}")
        return 2
    fresh = sorted(f for f in os.listdir(work) if f.endswith(".gltf"))
    committed = sorted(f for f in os.listdir(committed_dir) if f.endswith(".gltf"))
    problems = []
    for name in sorted(set(fresh) | set(committed)):
        if name not in committed:
            problems.append(f"{name}: made by the generator but not in scenes/test")
            continue
        if name not in fresh:
            problems.append(f"{name}: in scenes/test but the generator no longer makes it")
            continue
        with open(os.path.join(committed_dir, name), "rb") as f:
            a = f.read()
        with open(os.path.join(work, name), "rb") as f:
            b = f.read()
        if a != b:
            first = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
            problems.append(f"{name}: committed ({len(a)} bytes) differs from a fresh run ({len(b)} bytes) at byte {first}")
    if problems:
        for p in problems:
            print(p)
        print("regenerate with: python3 scenes/test/make-test-scenes.py (then update the goldens that render them)")
        return 1
    print(f"{len(fresh)} test scenes reproduced byte for byte")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
