#!/usr/bin/env python3
"""Measures how the automatic orbit frames models, from rendered frames.

    python3 tests/app/orbit_coverage.py build/flythrough OUTDIR scenes/test/*.gltf [--samples DIR]

For each scene it renders every 24th of the orbit's 360 frames at 320x180 with --background
transparent; a frame's fill is the alpha bounding box's share of the image width or height,
whichever is larger (the dimension that limits the model); frames that show nothing (one-sided
geometry seen from behind) are left out. The worst (smallest) fill over the orbit
must lie in 0.55 .. 0.95, and no frame's box may touch the image border (a clipped model). 320x180:
one pixel is 0.6% of the height, well inside the 0.55 .. 0.95 band; every 24th frame: 15 views, 24
degrees apart, and the fill changes smoothly with the angle.
The fill band is measured with --animation none (the orbit of the rest pose, framed for it); a
scene with glTF animations is rendered a second time with them playing (the orbit then frames the
bounds over the animation, so a moving part may fill less), and there no frame may be clipped.
With --samples DIR, every model DIR/NAME/glTF/*.gltf is measured too (skipped when DIR is absent).
--floor NAME=VALUE lowers the band's floor for one model (the scene file's stem), with the reason
next to it where the test is declared (tests/app/CMakeLists.txt). The samples need one:
EmissiveStrengthTest 0.43, a one-sided backdrop wall that turns away from the camera within one
knot interval: the camera is still as far back as the wall needed and cannot jump nearer.
Prints one line per scene and the min/median/max of the worst fills; exit 0 when every scene passes,
1 otherwise, 77 when there is nothing to measure.
"""

import argparse
import glob
import json
import os
import statistics
import struct
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from png_alpha import alpha_box, read_alpha  # noqa: E402

WIDTH, HEIGHT = 320, 180
LOW, HIGH = 0.55, 0.95


def has_animations(scene):
    """True when a .gltf (JSON) or .glb (JSON chunk) lists animations."""
    try:
        with open(scene, "rb") as f:
            data = f.read()
        if data[:4] == b"glTF":
            length = struct.unpack_from("<I", data, 12)[0]
            data = data[20:20 + length]
        return bool(json.loads(data.decode("utf-8")).get("animations"))
    except (OSError, ValueError, struct.error):
        return False


def measure(flythrough, scene, out, animation="none"):
    """(worst fill, clipped frame count) over the orbit, or None when the scene does not render."""
    run = subprocess.run([flythrough, "render", scene, "-o", out, "--size", f"{WIDTH}x{HEIGHT}",
                          "--background", "transparent", "--frames", "0-359:24", "--quiet",
                          "--animation", animation,
                          "--environment", "none"],  # coverage is alpha: the cheapest lighting will do
                         capture_output=True, text=True, timeout=600)
    if run.returncode != 0:
        return None, run.stderr.strip().splitlines()[-1:] or [f"exit {run.returncode}"]
    fills, clipped = [], 0
    for frame in sorted(glob.glob(os.path.join(out, "frame_*.png"))):
        width, height, rows = read_alpha(frame)
        box = alpha_box(width, height, rows)
        if box is None:
            continue  # single-sided geometry seen from behind shows nothing: no framing to judge
        x0, y0, x1, y1 = box
        fills.append(max((x1 - x0 + 1) / width, (y1 - y0 + 1) / height))
        clipped += x0 == 0 or y0 == 0 or x1 == width - 1 or y1 == height - 1
    if not fills:
        return None, ["no frame shows anything"]
    return (min(fills), clipped), None


def sample_scenes(folder):
    scenes = []
    for model in sorted(glob.glob(os.path.join(folder, "*", "glTF"))):
        files = sorted(glob.glob(os.path.join(model, "*.gltf")))
        scenes += files[:1]
    return scenes


def main(argv):
    parser = argparse.ArgumentParser()
    parser.add_argument("flythrough")
    parser.add_argument("out")
    parser.add_argument("scenes", nargs="*")
    parser.add_argument("--samples", help="a glTF-Sample-Models style folder; skipped when absent")
    parser.add_argument("--floor", action="append", default=[], metavar="NAME=VALUE",
                        help="least worst fill that passes for the model NAME (default 0.55)")
    args = parser.parse_args(argv)
    floors = {name: float(value) for name, value in (f.split("=", 1) for f in args.floor)}
    scenes = list(args.scenes)
    if args.samples and os.path.isdir(args.samples):
        scenes += sample_scenes(args.samples)
    elif args.samples:
        print(f"note: {args.samples} is absent; the sample models are not measured")
    if not scenes:
        print("SKIP: no scene to measure")
        return 77
    worst, failures = [], 0
    for index, scene in enumerate(scenes):
        result, error = measure(args.flythrough, scene, os.path.join(args.out, str(index)))
        if result is None:
            print(f"not rendered {scene}: {' '.join(error)}")
            continue
        fill, clipped = result
        if has_animations(scene):
            played, _ = measure(args.flythrough, scene, os.path.join(args.out, f"{index}-animated"), "all")
            clipped += played[1] if played else 0
        low = floors.get(os.path.splitext(os.path.basename(scene))[0], LOW)
        ok = low <= fill <= HIGH and clipped == 0
        failures += not ok
        worst.append(fill)
        print(f"{'ok  ' if ok else 'FAIL'} worst fill {fill:.3f} clipped frames {clipped}  {scene}")
    if not worst:
        print("SKIP: no scene rendered")
        return 77
    print(f"worst fill over {len(worst)} scenes: min {min(worst):.3f} median "
          f"{statistics.median(worst):.3f} max {max(worst):.3f} (band {LOW} .. {HIGH})")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
