#!/usr/bin/env python3
"""Acceleration jumps at the inner knots of a path, from finite differences of `flythrough sample`.

usage: knot_jumps.py FLYTHROUGH PATH.json [STEPS]     (STEPS default 40000)

a_k = (p[k+1] - 2 p[k] + p[k-1]) / dt^2 on the sample grid. At the knot u = K (first sample i with
param >= K), each side's acceleration is extrapolated linearly to the knot's time from the two nearest
second differences that lie wholly on that side (k = i-2, i-3 left; k = i+1, i+2 right), which removes
the O(dt * jerk) bias. Prints, per knot, |a(t+) - a(t-)| / peak |a| (peak over all k), then max and mean.
"""
import csv
import io
import math
import subprocess
import sys


def main():
    exe, path = sys.argv[1], sys.argv[2]
    steps = int(sys.argv[3]) if len(sys.argv) > 3 else 40000
    text = subprocess.run([exe, "sample", path, "--steps", str(steps)], check=True, capture_output=True,
                          text=True).stdout
    rows = list(csv.DictReader(io.StringIO(text)))
    t = [float(r["time"]) for r in rows]
    u = [float(r["param"]) for r in rows]
    p = [(float(r["px"]), float(r["py"]), float(r["pz"])) for r in rows]
    dt = t[1] - t[0]
    acc = [None] + [tuple((p[k + 1][c] - 2 * p[k][c] + p[k - 1][c]) / dt ** 2 for c in range(3))
                    for k in range(1, len(p) - 1)] + [None]
    peak = max(math.sqrt(sum(x * x for x in a)) for a in acc[1:-1])
    jumps = []
    for knot in range(1, int(round(u[-1]))):
        i = next(k for k in range(len(u)) if u[k] >= knot)
        # time of the knot by linear interpolation of param between samples i-1 and i
        tk = t[i - 1] + (knot - u[i - 1]) / (u[i] - u[i - 1]) * dt
        left = [acc[i - 2][c] + (acc[i - 2][c] - acc[i - 3][c]) * (tk - t[i - 2]) / dt for c in range(3)]
        right = [acc[i + 1][c] + (acc[i + 1][c] - acc[i + 2][c]) * (t[i + 1] - tk) / dt for c in range(3)]
        jumps.append(math.sqrt(sum((left[c] - right[c]) ** 2 for c in range(3))) / peak)
    print(path, "peak |a| = %.4g" % peak)
    print("  per knot: " + " ".join("%.2f%%" % (100 * j) for j in jumps))
    print("  max %.3f%%  mean %.3f%%" % (100 * max(jumps), 100 * sum(jumps) / len(jumps)))


if __name__ == "__main__":
    main()
