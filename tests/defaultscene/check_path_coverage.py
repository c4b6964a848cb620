#!/usr/bin/env python3
"""Checks that the default path keeps something worth looking at in view until its last frame.

    python3 tests/defaultscene/check_path_coverage.py build/flythrough scenes/default.glb \
        scenes/default.path.json OUTDIR [--every 30] [--min-share 0.035] [--min-center-share 0.05]

It writes a copy of the scene without its Ground node, renders every --every'th frame of the path
(and the last one) at 320x180 with --background transparent, and counts a frame's covered share:
pixels with alpha > 0, i.e. pixels that show one of the scene's objects and not floor or sky. Every
frame checked must reach --min-share. 0.035 (3.5%, ~2000 pixels at 320x180: at least one object
seen whole or large): an earlier default path showed nothing but floor and sky on 5 of its 31
checked frames (0.0% at frame 600 and frames 810-900) and 2.6% at 630; the current one's least,
checked every 10th frame, is 3.9% at frame 770, which shows the ruins and the boulder 8-12 m ahead.
The middle of the view (the central half in each direction, where the eye looks) must show objects
on --min-center-share of its pixels: 0.05 (5%, ~720 pixels: an object in the middle, not just one at
the edge). The path with a 4 m look-ahead failed that on 9 of 91 frames checked every 10th (0.0% at
frames 570-590: a pillar at the left edge, empty floor ahead); the 8 m look-ahead's least is 6.4%
(frame 545, measured every 5th frame at 160x90 on the object-id pass).
Exit 0 when every frame passes, 1 when one does not, 2 on unreadable input.
"""

import argparse
import glob
import json
import os
import struct
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from png_alpha import covered_share, read_alpha  # noqa: E402


def without_node(glb, name):
    """The GLB's bytes with the named top-level node taken out of its scenes."""
    _, version, _ = struct.unpack_from("<III", glb, 0)
    size, _ = struct.unpack_from("<II", glb, 12)
    doc = json.loads(glb[20:20 + size])
    rest = glb[20 + size:]
    drop = [i for i, node in enumerate(doc["nodes"]) if node.get("name") == name]
    for scene in doc.get("scenes", []):
        scene["nodes"] = [n for n in scene.get("nodes", []) if n not in drop]
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + rest
    return struct.pack("<III", 0x46546C67, version, 12 + len(body)) + body


def main(argv):
    parser = argparse.ArgumentParser()
    parser.add_argument("flythrough")
    parser.add_argument("scene")
    parser.add_argument("path")
    parser.add_argument("out")
    parser.add_argument("--every", type=int, default=30)
    parser.add_argument("--min-share", type=float, default=0.035)
    parser.add_argument("--min-center-share", type=float, default=0.05)
    args = parser.parse_args(argv)
    try:
        with open(args.scene, "rb") as f:
            glb = f.read()
        with open(args.path) as f:
            path = json.load(f)
    except (OSError, ValueError) as e:
        print(f"check_path_coverage: cannot read input: {e}")
        return 2
    os.makedirs(args.out, exist_ok=True)
    objects = os.path.join(args.out, "objects.glb")
    with open(objects, "wb") as f:
        f.write(without_node(glb, "Ground"))
    last = round(path["duration"] * path["fps"])
    frames = f"0-{last}:{args.every},{last}" if last % args.every else f"0-{last}:{args.every}"
    frames_dir = os.path.join(args.out, "frames")
    for old in glob.glob(os.path.join(frames_dir, "frame_*.png")):
        os.remove(old)
    run = subprocess.run([args.flythrough, "render", objects, args.path, "-o", frames_dir, "--size", "320x180",
                          "--background", "transparent", "--frames", frames, "--quiet",
                          "--environment", "none"],  # coverage is alpha: the cheapest lighting will do
                         capture_output=True, text=True, timeout=900)
    if run.returncode != 0:
        print(f"check_path_coverage: render failed (exit {run.returncode}): {run.stderr.strip()}")
        return 2
    failures = 0
    files = sorted(glob.glob(os.path.join(frames_dir, "frame_*.png")))
    for file in files:
        width, height, rows = read_alpha(file)
        share = covered_share(rows)
        center = covered_share([row[width // 4:3 * width // 4] for row in rows[height // 4:3 * height // 4]])
        ok = share >= args.min_share and center >= args.min_center_share
        failures += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {os.path.basename(file)}: objects cover {100 * share:.1f}%, "
              f"{100 * center:.1f}% of the middle")
    print(f"{len(files)} frames, {failures} below {100 * args.min_share:.1f}% object coverage "
          f"or {100 * args.min_center_share:.0f}% in the middle")
    return 1 if failures or not files else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
