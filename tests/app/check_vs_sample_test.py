#!/usr/bin/env python3
"""`flythrough check`'s motion against finite differences of `flythrough sample --fps 900` (issue 23's done-when): on the
default fly-through, speed, acceleration, angular velocity and jerk agree to 1% (measured: 3e-6, 7e-6, 1.1e-4
and 1.1e-3; jerk is a third difference, on a 4-sample stride, of positions carrying the arc-length inverse's 1e-12 L), on the frames
more than 20 ms from a knot or an ease point (where the one-sided limits differ).

    python3 tests/app/check_vs_sample_test.py FLYTHROUGH SOURCE_DIR
"""
import csv
import io
import json
import math
import subprocess
import sys

TOLERANCE = {"speed": 0.01, "acceleration": 0.01, "angular_velocity": 0.01, "jerk": 0.01}


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(v):
    return math.sqrt(sum(x * x for x in v))


def differences(P, F, i, dt):
    d1 = [(P[i + 1][c] - P[i - 1][c]) / (2 * dt) for c in range(3)]
    d2 = [(P[i + 1][c] - 2 * P[i][c] + P[i - 1][c]) / dt**2 for c in range(3)]
    # Jerk on a 4-sample stride: the positions' noise (~1e-12 L) over dt^3 would swamp it at one sample.
    s = 4
    d3 = [(P[i + 2 * s][c] - 2 * P[i + s][c] + 2 * P[i - s][c] - P[i - 2 * s][c]) / (2 * (s * dt) ** 3) for c in range(3)]
    w = [0.0, 0.0, 0.0]
    for k in range(3):  # forward, up, right: w = 1/2 sum e x e'
        e, a, b = F[i][k], F[i - 1][k], F[i + 1][k]
        c = cross(e, [(y - x) / (2 * dt) for x, y in zip(a, b)])
        w = [w[j] + 0.5 * c[j] for j in range(3)]
    return {"speed": norm(d1), "acceleration": norm(d2), "jerk": norm(d3), "angular_velocity": math.degrees(norm(w))}


def main() -> int:
    exe, source = sys.argv[1], sys.argv[2]
    report = json.loads(subprocess.run([exe, "check", "--format", "json"], capture_output=True, text=True).stdout)
    rate = 900  # a multiple of the path's 30 fps: every frame is a sample
    sample = subprocess.run([exe, "sample", source + "/scenes/default.path.json", "--fps", str(rate)],
                            capture_output=True, text=True, check=True).stdout
    rows = list(csv.DictReader(io.StringIO(sample)))
    P = [tuple(float(r[k]) for k in ("px", "py", "pz")) for r in rows]
    F = []
    for r in rows:
        f, u = tuple(float(r[k]) for k in ("fx", "fy", "fz")), tuple(float(r[k]) for k in ("ux", "uy", "uz"))
        F.append((f, u, cross(f, u)))
    seams = [k["time"] for k in report["knots"]] + [e["time"] for e in report["ease_points"]]
    peak = {key: max(f[key] for f in report["frames"]) for key in TOLERANCE}
    worst, compared = {key: 0.0 for key in TOLERANCE}, 0
    for frame in report["frames"]:
        t = frame["time"]
        i = round(t * rate)
        if i < 8 or i + 8 >= len(P) or any(abs(t - s) < 0.02 for s in seams):
            continue
        compared += 1
        for key, value in differences(P, F, i, 1 / rate).items():
            scale = max(frame[key], 1e-3 * peak[key])  # relative, floored at 1e-3 of the peak near zeros
            worst[key] = max(worst[key], abs(value - frame[key]) / scale)
    print(f"check_vs_sample: {compared} frames; largest relative differences:",
          ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))
    failed = [k for k in TOLERANCE if worst[k] > TOLERANCE[k]]
    for key in failed:
        print(f"check_vs_sample: {key} differs by {worst[key]:.3g} (> {TOLERANCE[key]})")
    return 1 if failed or compared < 800 else 0


if __name__ == "__main__":
    sys.exit(main())
