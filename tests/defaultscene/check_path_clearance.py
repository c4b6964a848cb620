#!/usr/bin/env python3
"""Checks that a camera path flies through a glTF scene without touching it.

    python3 tests/defaultscene/check_path_clearance.py scenes/default.glb scenes/default.path.json \
        [--clearance 0.5] [--min-height 1.5 --max-height 3.2] [--spacing 0.05]

The curve is evaluated as src/motion/curve.cpp does: cubic Hermite segments between the knots, with
Catmull-Rom family tangents (Barry-Goldman form; alpha 0 / 0.5 / 1 for catmull-rom / centripetal /
chordal), phantom end points 2 P0 - P1 and 2 P[n-1] - P[n-2] for open curves, and a knot's own
"in" / "out" tangents where given. The eye is sampled at most --spacing meters apart along the curve
and each sample's distance to every triangle of the scene (world space, all nodes of the default
scene) must be at least --clearance; optional height bounds apply to the eye's y.

Prints the closest approach to each top-level node, and one line per violation; exit 0 when the path
is clear, 1 when it is not, 2 on unreadable or malformed input (with the file and the reason), 77
with --skip-missing-path when the path file does not exist.
Python 3 standard library only.
"""

import argparse
import json
import math
import os
import struct
import sys


class InputError(Exception):
    pass


# --- glTF (GLB) reading: just what is needed to get world-space triangles -------------------------

COMPONENT = {5120: ("b", 1), 5121: ("B", 1), 5122: ("h", 2), 5123: ("H", 2), 5125: ("I", 4), 5126: ("f", 4)}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


def read_glb(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    if len(data) < 20 or data[:4] != b"glTF":
        raise InputError(f"{path}: not a GLB file (no 'glTF' magic)")
    _, _, total = struct.unpack_from("<III", data, 0)
    offset, doc, binary = 12, None, b""
    while offset + 8 <= min(total, len(data)):
        size, kind = struct.unpack_from("<II", data, offset)
        chunk = data[offset + 8:offset + 8 + size]
        if kind == 0x4E4F534A:
            doc = json.loads(chunk.decode("utf-8"))
        elif kind == 0x004E4942:
            binary = chunk
        offset += 8 + size
    if doc is None:
        raise InputError(f"{path}: GLB has no JSON chunk")
    return doc, binary


def read_accessor(doc, binary, index):
    acc = doc["accessors"][index]
    view = doc["bufferViews"][acc["bufferView"]]
    fmt, size = COMPONENT[acc["componentType"]]
    width = WIDTH[acc["type"]]
    stride = view.get("byteStride", size * width)
    base = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    rows = []
    for i in range(acc["count"]):
        rows.append(struct.unpack_from("<%d%s" % (width, fmt), binary, base + i * stride))
    return rows


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def node_matrix(node):
    if "matrix" in node:
        m = node["matrix"]  # column-major
        return [[m[c * 4 + r] for c in range(4)] for r in range(4)]
    tx, ty, tz = node.get("translation", [0, 0, 0])
    x, y, z, w = node.get("rotation", [0, 0, 0, 1])
    sx, sy, sz = node.get("scale", [1, 1, 1])
    r = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    s = (sx, sy, sz)
    return [[r[i][0] * s[0], r[i][1] * s[1], r[i][2] * s[2], (tx, ty, tz)[i]] for i in range(3)] + [[0, 0, 0, 1]]


def transform(m, p):
    return tuple(m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3] for i in range(3))


def scene_triangles(path):
    """[(top-level node name, (a, b, c))] in world space, for the default scene."""
    doc, binary = read_glb(path)
    scene = doc.get("scenes", [{}])[doc.get("scene", 0)]
    identity = [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]
    triangles = []

    def visit(index, parent, root_name):
        node = doc["nodes"][index]
        world = mat_mul(parent, node_matrix(node))
        if "mesh" in node:
            for prim in doc["meshes"][node["mesh"]]["primitives"]:
                if prim.get("mode", 4) != 4:
                    continue
                pos = [transform(world, p) for p in read_accessor(doc, binary, prim["attributes"]["POSITION"])]
                if "indices" in prim:
                    idx = [r[0] for r in read_accessor(doc, binary, prim["indices"])]
                else:
                    idx = list(range(len(pos)))
                for i in range(0, len(idx) - 2, 3):
                    triangles.append((root_name, (pos[idx[i]], pos[idx[i + 1]], pos[idx[i + 2]])))
        for child in node.get("children", []):
            visit(child, world, root_name)

    for root in scene.get("nodes", []):
        visit(root, identity, doc["nodes"][root].get("name", f"node {root}"))
    return triangles


# --- The camera curve, as src/motion/curve.cpp builds it -----------------------------------------

ALPHA = {"catmull-rom": 0.0, "centripetal": 0.5, "chordal": 1.0}


def vec(value, where, path):
    if (not isinstance(value, list) or len(value) != 3 or
            not all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in value)):
        raise InputError(f"{path}: {where}: expected [x, y, z] numbers")
    return tuple(float(c) for c in value)


def read_curve(path):
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    except json.JSONDecodeError as e:
        raise InputError(f"{path}:{e.lineno}:{e.colno}: invalid JSON: {e.msg}")
    curve = doc.get("curve") if isinstance(doc, dict) else None
    if not isinstance(curve, dict) or not isinstance(curve.get("points"), list):
        raise InputError(f"{path}: /curve/points: missing (an array of points)")
    kind = curve.get("type", "catmull-rom")
    if kind not in ALPHA:
        raise InputError(f"{path}: /curve/type: '{kind}' is not one of {', '.join(ALPHA)}")
    knots = []
    for i, p in enumerate(curve["points"]):
        where = f"/curve/points/{i}"
        if isinstance(p, dict):
            knots.append((vec(p.get("p"), where + "/p", path),
                          vec(p["in"], where + "/in", path) if "in" in p else None,
                          vec(p["out"], where + "/out", path) if "out" in p else None))
        else:
            knots.append((vec(p, where, path), None, None))
    closed = bool(curve.get("closed", False))
    if len(knots) < (3 if closed else 2):
        raise InputError(f"{path}: /curve/points: too few points")
    pairs = [(i, i + 1) for i in range(len(knots) - 1)] + ([(len(knots) - 1, 0)] if closed else [])
    for i, j in pairs:
        if knots[i][0] == knots[j][0]:
            raise InputError(f"{path}: /curve/points/{j}: duplicates point {i} (consecutive points must differ)")
    return knots, closed, ALPHA[kind]


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


dist = math.dist


def hermite_segments(knots, closed, alpha):
    n = len(knots)

    def point(i):
        if closed:
            return knots[i % n][0]
        if i < 0:
            return tuple(2 * a - b for a, b in zip(knots[0][0], knots[1][0]))
        if i >= n:
            return tuple(2 * a - b for a, b in zip(knots[n - 1][0], knots[n - 2][0]))
        return knots[i][0]

    tangents = []
    for i in range(n):
        p0, p1, p2 = point(i - 1), point(i), point(i + 1)
        d01, d12 = dist(p0, p1) ** alpha, dist(p1, p2) ** alpha
        g = tuple((b - a) / d01 - (c - a) / (d01 + d12) + (c - b) / d12 for a, b, c in zip(p0, p1, p2))
        t_in = knots[i][1] or tuple(d01 * x for x in g)
        t_out = knots[i][2] or tuple(d12 * x for x in g)
        tangents.append((t_in, t_out))
    count = n if closed else n - 1
    return [(knots[i][0], knots[(i + 1) % n][0], tangents[i][1], tangents[(i + 1) % n][0]) for i in range(count)]


def hermite(seg, u):
    p0, p1, m0, m1 = seg
    u2, u3 = u * u, u * u * u
    h00, h10, h01, h11 = 2 * u3 - 3 * u2 + 1, u3 - 2 * u2 + u, -2 * u3 + 3 * u2, u3 - u2
    return tuple(h00 * a + h10 * b + h01 * c + h11 * d for a, b, c, d in zip(p0, m0, p1, m1))


def sample_curve(segments, spacing):
    """[(segment index + u, eye)], consecutive eyes at most about `spacing` apart."""
    samples = []
    for i, seg in enumerate(segments):
        # A 64-step polyline bounds the segment's length from below closely enough to pick a count.
        coarse = [hermite(seg, k / 64) for k in range(65)]
        approx = sum(dist(a, b) for a, b in zip(coarse, coarse[1:]))
        steps = max(8, 2 * int(math.ceil(approx / spacing)))
        last = len(segments) - 1
        for k in range(steps + (1 if i == last else 0)):
            u = k / steps
            samples.append((i + u, hermite(seg, u)))
    return samples


# --- Point-triangle distance (Ericson, Real-Time Collision Detection, 5.1.5) ----------------------

def closest_on_triangle(p, a, b, c):
    abx, aby, abz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    acx, acy, acz = c[0] - a[0], c[1] - a[1], c[2] - a[2]
    apx, apy, apz = p[0] - a[0], p[1] - a[1], p[2] - a[2]
    d1 = abx * apx + aby * apy + abz * apz
    d2 = acx * apx + acy * apy + acz * apz
    if d1 <= 0 and d2 <= 0:
        return a
    bpx, bpy, bpz = p[0] - b[0], p[1] - b[1], p[2] - b[2]
    d3 = abx * bpx + aby * bpy + abz * bpz
    d4 = acx * bpx + acy * bpy + acz * bpz
    if d3 >= 0 and d4 <= d3:
        return b
    vc = d1 * d4 - d3 * d2
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        v = d1 / (d1 - d3)
        return (a[0] + v * abx, a[1] + v * aby, a[2] + v * abz)
    cpx, cpy, cpz = p[0] - c[0], p[1] - c[1], p[2] - c[2]
    d5 = abx * cpx + aby * cpy + abz * cpz
    d6 = acx * cpx + acy * cpy + acz * cpz
    if d6 >= 0 and d5 <= d6:
        return c
    vb = d5 * d2 - d1 * d6
    if vb <= 0 and d2 >= 0 and d6 <= 0:
        w = d2 / (d2 - d6)
        return (a[0] + w * acx, a[1] + w * acy, a[2] + w * acz)
    va = d3 * d6 - d5 * d4
    if va <= 0 and (d4 - d3) >= 0 and (d5 - d6) >= 0:
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        return (b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2]))
    denom = 1.0 / (va + vb + vc)
    v, w = vb * denom, vc * denom
    return (a[0] + v * abx + w * acx, a[1] + v * aby + w * acy, a[2] + v * abz + w * acz)


class TriangleGrid:
    """Triangles bucketed on a grid over x and z, each in every cell its box (grown by reach) meets,
    with a bounding sphere (center, radius) to skip the exact distance when it cannot be nearer."""

    def __init__(self, triangles, cell, reach):
        self.cell, self.cells = cell, {}
        for t in triangles:
            a, b, c = t[1]
            x0 = math.floor((min(a[0], b[0], c[0]) - reach) / cell)
            x1 = math.floor((max(a[0], b[0], c[0]) + reach) / cell)
            z0 = math.floor((min(a[2], b[2], c[2]) - reach) / cell)
            z1 = math.floor((max(a[2], b[2], c[2]) + reach) / cell)
            center = tuple((a[j] + b[j] + c[j]) / 3 for j in range(3))
            entry = (t[0], a, b, c, center, max(dist(center, a), dist(center, b), dist(center, c)))
            for i in range(x0, x1 + 1):
                for k in range(z0, z1 + 1):
                    self.cells.setdefault((i, k), []).append(entry)

    def near(self, p):
        return self.cells.get((math.floor(p[0] / self.cell), math.floor(p[2] / self.cell)), [])


def main(argv):
    ap = argparse.ArgumentParser(description="Check that a camera path keeps clear of a glTF scene.")
    ap.add_argument("scene", help="the .glb file")
    ap.add_argument("path", help="the path .json file")
    ap.add_argument("--clearance", type=float, default=0.5, help="least eye-to-surface distance, meters")
    ap.add_argument("--min-height", type=float, default=None, help="least eye height y, meters")
    ap.add_argument("--max-height", type=float, default=None, help="greatest eye height y, meters")
    ap.add_argument("--spacing", type=float, default=0.1,
                    help="largest step between samples, meters: the clearance holds between samples "
                         "to within half of it")
    ap.add_argument("--report-radius", type=float, default=2.5,
                    help="report the closest approach to each top-level node nearer than this")
    ap.add_argument("--skip-missing-path", action="store_true",
                    help="exit 77 (CTest's skip code) when the path file does not exist yet")
    args = ap.parse_args(argv)
    if args.skip_missing_path and not os.path.exists(args.path):
        print(f"SKIP: {args.path} does not exist")
        return 77

    try:
        triangles = scene_triangles(args.scene)
        knots, closed, alpha = read_curve(args.path)
    except InputError as e:
        print(e, file=sys.stderr)
        return 2
    except (KeyError, IndexError, TypeError, ValueError, struct.error) as e:
        print(f"{args.scene}: malformed glTF: {type(e).__name__}: {e}", file=sys.stderr)
        return 2

    segments = hermite_segments(knots, closed, alpha)
    samples = sample_curve(segments, args.spacing)
    reach = max(args.clearance, args.report_radius)
    grid = TriangleGrid(triangles, 2.0, reach)
    length = sum(dist(a[1], b[1]) for a, b in zip(samples, samples[1:]))
    print(f"{args.path}: {len(knots)} knots, {len(segments)} segments, length {length:.1f} m, "
          f"{len(samples)} samples; scene {args.scene}: {len(triangles)} triangles")

    closest = {}  # top-level node name -> (distance, param, eye)
    violations = 0
    lowest, highest = min(s[1][1] for s in samples), max(s[1][1] for s in samples)
    for param, eye in samples:
        best = {}
        for name, a, b, c, center, radius in grid.near(eye):
            if dist(eye, center) - radius >= best.get(name, reach):
                continue  # the bounding sphere is already farther than what we have
            d = dist(eye, closest_on_triangle(eye, a, b, c))
            if d < best.get(name, math.inf):
                best[name] = d
        for name, d in best.items():
            if d < closest.get(name, (math.inf,))[0]:
                closest[name] = (d, param, eye)
            if d < args.clearance:
                violations += 1
                if violations <= 20:
                    print(f"  TOO CLOSE: param {param:.3f} eye ({eye[0]:.2f}, {eye[1]:.2f}, {eye[2]:.2f}) is "
                          f"{d:.3f} m from {name} (clearance {args.clearance} m)")
        if ((args.min_height is not None and eye[1] < args.min_height) or
                (args.max_height is not None and eye[1] > args.max_height)):
            violations += 1
            if violations <= 20:
                print(f"  HEIGHT: param {param:.3f} eye y {eye[1]:.3f} outside "
                      f"[{args.min_height}, {args.max_height}]")
    print(f"  eye height {lowest:.2f} .. {highest:.2f} m")
    for name, (d, param, eye) in sorted(closest.items(), key=lambda kv: kv[1][1]):
        if d <= args.report_radius:
            print(f"  passes {name} at {d:.2f} m (param {param:.2f}, eye {eye[0]:.1f}, {eye[1]:.1f}, {eye[2]:.1f})")
    if violations:
        print(f"{args.path}: FAILED: {violations} samples break the clearance or height limits")
        return 1
    print(f"{args.path}: clear of {args.scene} by at least {args.clearance} m")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
