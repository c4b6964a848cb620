#!/usr/bin/env python3
"""Generates flythrough's embedded default scene, scenes/default.glb (glTF 2.0, one self-contained GLB).

Regenerate it (from the repository root) with:

    python3 scripts/make-default-scene.py            # writes scenes/default.glb
    python3 scripts/make-default-scene.py --out X.glb

Python 3 standard library only, deterministic: the same bytes on every run (no timestamps, no random
state; textures use a pure integer hash). tests/defaultscene checks both that and glTF validity.

The course runs north along -Z from z = +27 (start) to z = -31 (end), +Y up, meters; the ground is the
plane y = 0 and every object stands on it. Stations, south to north (see LAYOUT below for numbers):
arch gate, crates and a vertex-colored cube, lamp post (emissive orb + point light), three slalom
pillars between a sphere showcase under a spot light (west) and an alpha-mask fence (east), a blended
glass pane and a double-sided banner, a 16 m striped tower (KHR_texture_transform) with broken
columns and a boulder (non-uniform scales) west of it, a hoop to fly through, and a mirrored pair of
staircases (negative scale).
"""

import argparse
import json
import math
import os
import struct
import sys
import zlib

# ---------------------------------------------------------------------------------------------------
# Small vector helpers (tuples of floats).


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def mul(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def length(a):
    return math.sqrt(dot(a, a))


def normalize(a):
    n = length(a)
    if n == 0:
        raise ValueError("cannot normalize a zero vector")
    return (a[0] / n, a[1] / n, a[2] / n)


def yaw(degrees):
    """Quaternion [x, y, z, w] for a rotation about +Y (counter-clockwise seen from above)."""
    h = math.radians(degrees) / 2
    return [0.0, math.sin(h), 0.0, math.cos(h)]


def rotation_from_to(a, b):
    """Unit quaternion [x, y, z, w] turning unit vector a onto unit vector b (not antiparallel)."""
    c = cross(a, b)
    q = (c[0], c[1], c[2], 1.0 + dot(a, b))
    n = math.sqrt(sum(v * v for v in q))
    return [q[0] / n, q[1] / n, q[2] / n, q[3] / n]


# ---------------------------------------------------------------------------------------------------
# Textures: procedural, written as PNG with zlib ourselves.


def hash01(x, y, seed):
    """Deterministic value noise in [0, 1) from integer coordinates (no RNG state)."""
    h = (x * 374761393 + y * 668265263 + seed * 2147483647) & 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    h ^= h >> 16
    return (h & 0xFFFF) / 65536.0


def quantize(c):
    """[0, 1] float -> 8-bit value, rounding half up."""
    return 0 if c <= 0.0 else 255 if c >= 1.0 else int(c * 255.0 + 0.5)


def png_bytes(width, height, channels, rows):
    """PNG (8-bit RGB or RGBA, filter 0) of rows[y][x] = tuple of `channels` floats in [0, 1]."""
    raw = bytearray()
    for row in rows:
        raw.append(0)
        raw.extend([quantize(c) for px in row for c in px])

    def chunk(tag, data):
        body = tag + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    color_type = {3: 2, 4: 6}[channels]
    header = struct.pack(">IIBBBBB", width, height, 8, color_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))


def pixels(width, height, fn):
    """rows[y][x] = fn(x, y) for integer pixel coordinates."""
    return [[fn(x, y) for x in range(width)] for y in range(height)]


def antialiased(width, height, fn, n=4):
    """rows[y][x]: the box-filtered average of fn(fx, fy) over the pixel. fn is sampled at the pixel
    corners first; a pixel whose four corners agree takes that value (the patterns here have no
    feature narrower than a pixel), the others average an n x n grid of sub-pixel samples."""
    corners = [[fn(float(x), float(y)) for x in range(width + 1)] for y in range(height + 1)]
    rows = []
    for y in range(height):
        row = []
        for x in range(width):
            c = corners[y][x]
            if c == corners[y][x + 1] == corners[y + 1][x] == corners[y + 1][x + 1]:
                row.append(c)
                continue
            acc = [0.0] * len(c)
            for j in range(n):
                for i in range(n):
                    v = fn(x + (i + 0.5) / n, y + (j + 0.5) / n)
                    for k in range(len(acc)):
                        acc[k] += v[k]
            row.append(tuple(a / (n * n) for a in acc))
        rows.append(row)
    return rows


TILE_PX = 128          # the ground texture holds 2 x 2 tiles of 128 px
GROUT_PX = 2.5         # half-width of the grout line between tiles
BEVEL_PX = 10.0        # width of the bevel from grout up to the tile face


def tile_edge_distance(x, y):
    """Distance in pixels from (x, y) to the nearest tile border (tiles repeat every TILE_PX)."""
    fx, fy = x % TILE_PX, y % TILE_PX
    return min(fx, TILE_PX - fx, fy, TILE_PX - fy)


def tile_height(x, y):
    """Height field of the tiles in pixels: 0 in the grout, a linear bevel, then a flat face."""
    d = tile_edge_distance(x, y)
    return 4.0 * min(1.0, max(0.0, (d - GROUT_PX) / BEVEL_PX))


def ground_color(x, y):
    if tile_edge_distance(x + 0.5, y + 0.5) < GROUT_PX:
        return (0.22, 0.21, 0.20)
    dark = ((x // TILE_PX) + (y // TILE_PX)) % 2 == 1
    base = (0.40, 0.42, 0.46) if dark else (0.78, 0.72, 0.60)
    # Coarse plus fine speckle: texture detail the eye can track while the camera moves.
    n = 0.7 * hash01(x // 4, y // 4, 11) + 0.3 * hash01(x, y, 12) - 0.5
    return tuple(c * (1.0 + 0.16 * n) for c in base)


def ground_normal(x, y):
    # Tangent space: +X along +u, +Y toward decreasing v (image up), +Z out of the surface.
    cx, cy = x + 0.5, y + 0.5
    dhdu = (tile_height(cx + 0.5, cy) - tile_height(cx - 0.5, cy))
    dhdv = (tile_height(cx, cy + 0.5) - tile_height(cx, cy - 0.5))
    n = normalize((-dhdu, dhdv, 1.0))
    return tuple(0.5 * c + 0.5 for c in n)


def stripes_color(fx, fy):
    # Diagonal stripes that tile in both directions: 4 red and 4 white bands across the diagonal.
    band = int(math.floor((fx + fy) * 8.0 / 256.0)) % 2
    return (0.80, 0.10, 0.08) if band == 0 else (0.95, 0.93, 0.88)


def crate_color(x, y):
    border = 22
    inner = border <= x < 256 - border and border <= y < 256 - border
    if not inner:
        frame = (0.45, 0.28, 0.14)
        return tuple(c * (0.9 + 0.2 * hash01(x // 2, y // 32, 21)) for c in frame)
    # A diagonal brace across the panel, then planks of 53 px with dark gaps between them.
    if abs((x - border) - (y - border)) < 14:
        return tuple(c * (0.9 + 0.2 * hash01(x + y, 0, 22)) for c in (0.50, 0.32, 0.16))
    plank = (y - border) // 53
    if (y - border) % 53 < 3:
        return (0.16, 0.10, 0.05)
    grain = 0.85 + 0.15 * math.sin(x * 0.09 + plank * 1.7 + 3.0 * hash01(x // 16, plank, 23))
    return tuple(c * grain for c in (0.70, 0.50, 0.28))


def fence_rgba(fx, fy):
    # Diamond (chain-link) lattice with a solid top and bottom rail; alpha 0 in the holes.
    if fy < 14 or fy > 242:
        return (0.12, 0.30, 0.16, 1.0)
    period, half_width = 32.0, 2.2
    a = (fx + fy) % period
    b = (fx - fy) % period
    on_bar = min(a, period - a) < half_width or min(b, period - b) < half_width
    return (0.15, 0.38, 0.20, 1.0) if on_bar else (0.0, 0.0, 0.0, 0.0)


def banner_color(fx, fy):
    # Asymmetric on purpose: a right-pointing arrow and a hoist stripe on the left, so a renderer that
    # shows the back face mirrors it visibly (the arrow points left from behind).
    if fx < 28:
        return (0.98, 0.78, 0.10)
    u, v = (fx - 28) / 228.0, fy / 256.0
    in_shaft = 0.15 < u < 0.62 and 0.40 < v < 0.60
    in_head = 0.55 <= u < 0.90 and abs(v - 0.5) < 0.34 * (0.90 - u) / 0.35
    if in_shaft or in_head:
        return (0.97, 0.97, 0.95)
    return (0.10, 0.22, 0.62)


def make_textures():
    """Name -> PNG bytes, in a fixed order."""
    return {
        "ground_tiles": png_bytes(256, 256, 3, pixels(256, 256, ground_color)),
        "ground_tiles_normal": png_bytes(256, 256, 3, pixels(256, 256, ground_normal)),
        "tower_stripes": png_bytes(256, 256, 3, antialiased(256, 256, stripes_color)),
        "crate": png_bytes(256, 256, 3, pixels(256, 256, crate_color)),
        "fence_mask": png_bytes(256, 256, 4, antialiased(256, 256, fence_rgba)),
        "banner": png_bytes(256, 256, 3, antialiased(256, 256, banner_color)),
    }


# ---------------------------------------------------------------------------------------------------
# Geometry: triangle meshes in our own lists, each with a fixed attribute set.


class Geometry:
    """Vertices (position, normal, optional uv / color) and CCW-front triangles."""

    def __init__(self, name, with_uv=False, with_color=False, with_tangent=False):
        self.name = name
        self.with_uv = with_uv or with_tangent
        self.with_color = with_color
        self.with_tangent = with_tangent
        self.positions, self.normals, self.uvs, self.colors = [], [], [], []
        self.indices = []

    def vertex(self, p, n, uv=None, color=None):
        self.positions.append(tuple(p))
        self.normals.append(normalize(n))
        if self.with_uv:
            self.uvs.append(tuple(uv))
        if self.with_color:
            self.colors.append(tuple(color))
        return len(self.positions) - 1

    def triangle(self, a, b, c):
        """Adds triangle a, b, c, flipped if needed so its front (CCW) side faces its vertex normals."""
        pa, pb, pc = self.positions[a], self.positions[b], self.positions[c]
        face = cross(sub(pb, pa), sub(pc, pa))
        if length(face) < 1e-12:
            return  # degenerate (a pole of a sphere): skip rather than emit a zero-area triangle
        if dot(face, add(add(self.normals[a], self.normals[b]), self.normals[c])) < 0:
            b, c = c, b
        self.indices += [a, b, c]

    def quad(self, a, b, c, d):
        self.triangle(a, b, c)
        self.triangle(a, c, d)

    def tangents(self):
        """Per-vertex TANGENT (xyz, w) from the uv gradients, glTF convention:
        bitangent = cross(normal, tangent) * w points toward decreasing v (the image's up)."""
        acc_t = [(0.0, 0.0, 0.0)] * len(self.positions)
        acc_b = [(0.0, 0.0, 0.0)] * len(self.positions)
        for i in range(0, len(self.indices), 3):
            a, b, c = self.indices[i:i + 3]
            e1, e2 = sub(self.positions[b], self.positions[a]), sub(self.positions[c], self.positions[a])
            du1, dv1 = (self.uvs[b][0] - self.uvs[a][0], self.uvs[b][1] - self.uvs[a][1])
            du2, dv2 = (self.uvs[c][0] - self.uvs[a][0], self.uvs[c][1] - self.uvs[a][1])
            det = du1 * dv2 - du2 * dv1
            if abs(det) < 1e-12:
                raise ValueError(f"{self.name}: triangle {i // 3} has degenerate texture coordinates")
            dpdu = mul(sub(mul(e1, dv2), mul(e2, dv1)), 1.0 / det)
            dpdv = mul(sub(mul(e2, du1), mul(e1, du2)), 1.0 / det)
            for v in (a, b, c):
                acc_t[v] = add(acc_t[v], dpdu)
                acc_b[v] = add(acc_b[v], dpdv)
        result = []
        for n, t, dpdv in zip(self.normals, acc_t, acc_b):
            t = normalize(sub(t, mul(n, dot(n, t))))  # Gram-Schmidt against the normal
            w = 1.0 if dot(cross(n, t), mul(dpdv, -1.0)) > 0 else -1.0
            result.append((t[0], t[1], t[2], w))
        return result


def add_face(g, center, normal, right, up, half_r, half_u, uv_of=None, color_of=None):
    """A rectangle center +- half_r * right +- half_u * up; right x up must equal normal."""
    if length(sub(cross(right, up), normal)) > 1e-9:
        raise ValueError(f"{g.name}: face axes {right} x {up} do not give normal {normal}")
    corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
    ids = []
    for sr, su in corners:
        p = add(center, add(mul(right, sr * half_r), mul(up, su * half_u)))
        uv = uv_of(p, right, up, sr, su) if uv_of else None
        color = color_of(p) if color_of else None
        ids.append(g.vertex(p, normal, uv, color))
    g.quad(*ids)


def uv_per_face(p, right, up, sr, su):
    """The whole texture on each face, upright when the face is seen from outside."""
    return (0.5 + 0.5 * sr, 0.5 - 0.5 * su)


def uv_world(tile):
    """Planar world-space uv: one texture repeat per `tile` meters along the face's axes."""
    def uv_of(p, right, up, sr, su):
        return (dot(p, right) / tile, -dot(p, up) / tile)
    return uv_of


BOX_FACES = [  # normal, right, up (seen from outside, right x up = normal)
    ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
    ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
    ((1, 0, 0), (0, 0, -1), (0, 1, 0)),
    ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ((0, 1, 0), (1, 0, 0), (0, 0, -1)),
    ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
]


def box(name, sx, sy, sz, bottom=True, uv_of=None, color_of=None, tangents=False):
    """Box x in [-sx/2, sx/2], y in [0, sy], z in [-sz/2, sz/2] (origin at the bottom center).
    bottom=False leaves out the face that rests on the ground and is never seen."""
    g = Geometry(name, with_uv=uv_of is not None, with_color=color_of is not None, with_tangent=tangents)
    half = (sx / 2, sy / 2, sz / 2)
    center = (0.0, sy / 2, 0.0)
    for n, r, u in BOX_FACES:
        if n[1] < 0 and not bottom:
            continue
        c = add(center, (n[0] * half[0], n[1] * half[1], n[2] * half[2]))
        hr = abs(dot(r, half))
        hu = abs(dot(u, half))
        add_face(g, c, n, r, u, hr, hu, uv_of, color_of)
    return g


def cylinder(name, radius, height, segments, top=True, bottom=False, with_uv=False):
    """Cylinder around +Y from y = 0 to height; open at the bottom unless bottom (it stands on something).
    uv: u around (increasing counter-clockwise seen from above), v from 0 at the top to 1 at the base."""
    g = Geometry(name, with_uv=with_uv)
    ring = []
    for i in range(segments + 1):
        a = 2 * math.pi * i / segments
        d = (math.sin(a), 0.0, math.cos(a))
        u = i / segments
        lo = g.vertex(mul(d, radius), d, (u, 1.0))
        hi = g.vertex(add(mul(d, radius), (0, height, 0)), d, (u, 0.0))
        ring.append((lo, hi))
    for i in range(segments):
        g.quad(ring[i][0], ring[i + 1][0], ring[i + 1][1], ring[i][1])
    if top:
        up = (0.0, 1.0, 0.0)
        c = g.vertex((0, height, 0), up, (0.5, 0.5))
        rim = []
        for i in range(segments):
            a = 2 * math.pi * i / segments
            rim.append(g.vertex((radius * math.sin(a), height, radius * math.cos(a)), up,
                                (0.5 + 0.5 * math.sin(a), 0.5 + 0.5 * math.cos(a))))
        for i in range(segments):
            g.triangle(c, rim[i], rim[(i + 1) % segments])
    if bottom:
        down = (0.0, -1.0, 0.0)
        c = g.vertex((0, 0, 0), down, (0.5, 0.5))
        rim = []
        for i in range(segments):
            a = 2 * math.pi * i / segments
            rim.append(g.vertex((radius * math.sin(a), 0.0, radius * math.cos(a)), down,
                                (0.5 + 0.5 * math.sin(a), 0.5 - 0.5 * math.cos(a))))
        for i in range(segments):
            g.triangle(c, rim[i], rim[(i + 1) % segments])
    return g


def sphere(name, segments, rings):
    """Unit sphere at the origin (scale it with the node)."""
    g = Geometry(name)
    grid = []
    for j in range(rings + 1):
        phi = math.pi * j / rings
        row = []
        for i in range(segments + 1):
            a = 2 * math.pi * i / segments
            # Exact poles so every normal there is exactly (0, +-1, 0).
            p = (math.sin(phi) * math.sin(a), math.cos(phi), math.sin(phi) * math.cos(a))
            if j == 0 or j == rings:
                p = (0.0, 1.0 if j == 0 else -1.0, 0.0)
            row.append(g.vertex(p, p))
        grid.append(row)
    for j in range(rings):
        for i in range(segments):
            g.quad(grid[j][i], grid[j + 1][i], grid[j + 1][i + 1], grid[j][i + 1])
    return g


def torus(name, major, minor, seg_major, seg_minor, a0=0.0, a1=2 * math.pi):
    """Torus with its ring in the XY plane around the origin (it faces +-Z); a0..a1 sweeps part of it."""
    g = Geometry(name)
    closed = abs((a1 - a0) - 2 * math.pi) < 1e-12
    count = seg_major if closed else seg_major + 1
    grid = []
    for i in range(count):
        a = a0 + (a1 - a0) * i / seg_major
        radial = (math.cos(a), math.sin(a), 0.0)
        row = []
        for j in range(seg_minor):
            b = 2 * math.pi * j / seg_minor
            n = add(mul(radial, math.cos(b)), (0.0, 0.0, math.sin(b)))
            row.append(g.vertex(add(mul(radial, major), mul(n, minor)), n))
        grid.append(row)
    for i in range(seg_major):
        i1 = (i + 1) % count
        for j in range(seg_minor):
            j1 = (j + 1) % seg_minor
            g.quad(grid[i][j], grid[i1][j], grid[i1][j1], grid[i][j1])
    return g


def ground(name, size, cells, tile):
    """The ground: a grid on y = 0 centered at the origin, size x size meters, tangents for the normal map."""
    g = Geometry(name, with_uv=True, with_tangent=True)
    uv_of = uv_world(tile)
    step = size / cells
    ids = []
    for j in range(cells + 1):
        row = []
        for i in range(cells + 1):
            p = (-size / 2 + i * step, 0.0, -size / 2 + j * step)
            row.append(g.vertex(p, (0, 1, 0), uv_of(p, (1, 0, 0), (0, 0, -1), 0, 0)))
        ids.append(row)
    for j in range(cells):
        for i in range(cells):
            g.quad(ids[j + 1][i], ids[j + 1][i + 1], ids[j][i + 1], ids[j][i])
    return g


def stairs(name, steps, run, rise, depth, tile):
    """A solid staircase rising toward +x from x = 0 (first riser) to x = steps * run, z centered.
    Asymmetric on purpose: its mirror image (node scale x = -1) rises the other way."""
    g = Geometry(name, with_uv=True, with_tangent=True)
    uv_of = uv_world(tile)
    hd = depth / 2
    for i in range(steps):
        x0, x1, top = i * run, (i + 1) * run, (i + 1) * rise
        xc = (x0 + x1) / 2
        add_face(g, (xc, top, 0), (0, 1, 0), (1, 0, 0), (0, 0, -1), run / 2, hd, uv_of)  # tread
        add_face(g, (x0, top - rise / 2, 0), (-1, 0, 0), (0, 0, 1), (0, 1, 0), hd, rise / 2, uv_of)  # riser
        add_face(g, (xc, top / 2, hd), (0, 0, 1), (1, 0, 0), (0, 1, 0), run / 2, top / 2, uv_of)  # side
        add_face(g, (xc, top / 2, -hd), (0, 0, -1), (-1, 0, 0), (0, 1, 0), run / 2, top / 2, uv_of)
    h = steps * rise
    add_face(g, (steps * run, h / 2, 0), (1, 0, 0), (0, 0, -1), (0, 1, 0), hd, h / 2, uv_of)  # back
    return g


def quad_xy(name, x0, x1, y0, y1, with_uv=True):
    """A rectangle in the plane z = 0 facing +Z, with_uv: the whole texture on it, upright."""
    g = Geometry(name, with_uv=with_uv)
    c = ((x0 + x1) / 2, (y0 + y1) / 2, 0.0)
    add_face(g, c, (0, 0, 1), (1, 0, 0), (0, 1, 0), (x1 - x0) / 2, (y1 - y0) / 2,
             uv_per_face if with_uv else None)
    return g


def check_winding(g):
    """Our own invariant: every triangle's CCW face normal agrees with its vertex normals."""
    for i in range(0, len(g.indices), 3):
        a, b, c = g.indices[i:i + 3]
        pa, pb, pc = g.positions[a], g.positions[b], g.positions[c]
        face = cross(sub(pb, pa), sub(pc, pa))
        if dot(face, add(add(g.normals[a], g.normals[b]), g.normals[c])) <= 0:
            raise AssertionError(f"{g.name}: triangle {i // 3} is wound against its normals")


# ---------------------------------------------------------------------------------------------------
# glTF assembly.

FLOAT, UINT16, UINT32 = 5126, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963


def f32(v):
    """The value a float32 accessor will hold (so min/max match the stored data exactly)."""
    return struct.unpack("<f", struct.pack("<f", v))[0]


class GltfWriter:
    def __init__(self):
        self.bin = bytearray()
        self.doc = {
            "asset": {"version": "2.0", "generator": "flythrough scripts/make-default-scene.py"},
            "extensionsUsed": [],
            "scene": 0,
            "scenes": [],
            "nodes": [],
            "meshes": [],
            "materials": [],
            "textures": [],
            "images": [],
            "samplers": [],
            "accessors": [],
            "bufferViews": [],
            "buffers": [],
        }
        self.geometry_accessors = {}
        self.mesh_ids = {}

    def use_extension(self, name):
        if name not in self.doc["extensionsUsed"]:
            self.doc["extensionsUsed"].append(name)

    def view(self, data, target=None):
        while len(self.bin) % 4:
            self.bin.append(0)  # every bufferView starts 4-byte aligned
        v = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target is not None:
            v["target"] = target
        self.bin += data
        self.doc["bufferViews"].append(v)
        return len(self.doc["bufferViews"]) - 1

    def float_accessor(self, rows, kind, with_bounds=False):
        width = len(rows[0])
        data = struct.pack("<%df" % (len(rows) * width), *[c for r in rows for c in r])
        acc = {"bufferView": self.view(data, ARRAY_BUFFER), "componentType": FLOAT,
               "count": len(rows), "type": kind}
        if with_bounds:
            acc["min"] = [min(f32(r[k]) for r in rows) for k in range(width)]
            acc["max"] = [max(f32(r[k]) for r in rows) for k in range(width)]
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def index_accessor(self, indices, vertex_count):
        wide = vertex_count > 65535
        data = struct.pack("<%d%s" % (len(indices), "I" if wide else "H"), *indices)
        acc = {"bufferView": self.view(data, ELEMENT_ARRAY_BUFFER),
               "componentType": UINT32 if wide else UINT16, "count": len(indices), "type": "SCALAR"}
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def geometry(self, g):
        """Accessors for a Geometry, written once however many meshes share it."""
        if g.name in self.geometry_accessors:
            return self.geometry_accessors[g.name]
        check_winding(g)
        attrs = {"POSITION": self.float_accessor(g.positions, "VEC3", with_bounds=True),
                 "NORMAL": self.float_accessor(g.normals, "VEC3")}
        if g.with_uv:
            attrs["TEXCOORD_0"] = self.float_accessor(g.uvs, "VEC2")
        if g.with_tangent:
            attrs["TANGENT"] = self.float_accessor(g.tangents(), "VEC4")
        if g.with_color:
            attrs["COLOR_0"] = self.float_accessor(g.colors, "VEC3")
        result = (attrs, self.index_accessor(g.indices, len(g.positions)))
        self.geometry_accessors[g.name] = result
        return result

    def mesh(self, g, material):
        key = (g.name, material)
        if key not in self.mesh_ids:
            attrs, indices = self.geometry(g)
            name = f"{g.name}/{self.doc['materials'][material]['name']}"
            self.doc["meshes"].append({"name": name, "primitives": [
                {"attributes": dict(attrs), "indices": indices, "material": material, "mode": 4}]})
            self.mesh_ids[key] = len(self.doc["meshes"]) - 1
        return self.mesh_ids[key]

    def image(self, name, png):
        self.doc["images"].append({"name": name, "mimeType": "image/png", "bufferView": self.view(png)})
        return len(self.doc["images"]) - 1

    def texture(self, image, sampler=0):
        self.doc["textures"].append({"sampler": sampler, "source": image})
        return len(self.doc["textures"]) - 1

    def material(self, m):
        for ext in m.get("extensions", {}):
            self.use_extension(ext)
        self.doc["materials"].append(m)
        return len(self.doc["materials"]) - 1

    def node(self, name, mesh=None, t=None, r=None, s=None, children=None, extensions=None):
        n = {"name": name}
        if mesh is not None:
            n["mesh"] = mesh
        if t is not None:
            n["translation"] = [float(v) for v in t]
        if r is not None:
            n["rotation"] = [round(v, 9) for v in r]
        if s is not None:
            n["scale"] = [float(v) for v in s]
        if children:
            n["children"] = children
        if extensions:
            n["extensions"] = extensions
            for ext in extensions:
                self.use_extension(ext)
        self.doc["nodes"].append(n)
        return len(self.doc["nodes"]) - 1

    def glb(self):
        while len(self.bin) % 4:
            self.bin.append(0)
        self.doc["buffers"] = [{"byteLength": len(self.bin)}]
        self.doc = {k: v for k, v in self.doc.items() if v != []}
        js = json.dumps(self.doc, separators=(",", ":"), ensure_ascii=True).encode("ascii")
        js += b" " * ((4 - len(js) % 4) % 4)  # the JSON chunk is padded with spaces
        total = 12 + 8 + len(js) + 8 + len(self.bin)
        return (struct.pack("<III", 0x46546C67, 2, total) +
                struct.pack("<II", len(js), 0x4E4F534A) + js +
                struct.pack("<II", len(self.bin), 0x004E4942) + bytes(self.bin))


# ---------------------------------------------------------------------------------------------------
# The scene.

# Where things stand, (x, z) on the ground in meters; the course runs north along -Z. The suggested
# camera path scenes/default.path.suggested.json weaves through these (tests/defaultscene checks its
# clearance): move an object and rerun that check.
LAYOUT = {
    "arch": (0.0, 20.0),            # gate: pillars at x = +-2.5, crown 5.3 m high
    "crates": (-4.5, 15.0),
    "color_cube": (4.5, 15.0),
    "lamp": (3.2, 11.5),            # pole 3 m, emissive orb and point light at y = 3.28
    "pillars_z": (9.0, 5.0, 1.0),   # slalom pillars at x = 0
    "showcase": (-4.8, 4.0),        # five spheres along z = 1.2 .. 6.8 under the spot light
    "spot_rig": (-6.6, 4.0),
    "fence_x": 5.0,                 # fence panels along x = 5 from z = 11 to z = -1
    "glass": (-2.1, -4.0),          # pane x = -3.6 .. -0.6
    "banner": (4.0, -4.0),          # cloth x = 2.97 .. 5.03
    "tower": (0.0, -12.0),          # r = 1 shaft, 16 m, ball top r = 1.2 at y = 16
    "hoop": (1.6, -21.5),           # ring center y = 2.8, R = 1.8
    "hoop_yaw": 30.0,            # the ring faces the suggested path's direction there
    "stairs": (0.0, -26.0),         # aisle x = -1.5 .. 1.5, stairs rise outward to 2.4 m
    "ruins": (-10.0, -16.5),        # broken columns west of the tower loop, seen heading west
    "boulder": (-8.5, -11.5),       # ellipsoid 3.2 x 1.6 x 2.4 m (non-uniform scale)
}


def build_scene():
    w = GltfWriter()
    w.doc["samplers"].append({"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497})

    tex = {name: w.texture(w.image(name, png)) for name, png in make_textures().items()}

    def pbr(name, color, metallic, roughness, base_texture=None, texture_transform=None, **extra):
        m = {"name": name, "pbrMetallicRoughness": {
            "baseColorFactor": [float(c) for c in color], "metallicFactor": float(metallic),
            "roughnessFactor": float(roughness)}}
        if base_texture is not None:
            info = {"index": tex[base_texture]}
            if texture_transform is not None:
                info["extensions"] = {"KHR_texture_transform": texture_transform}
                w.use_extension("KHR_texture_transform")
            m["pbrMetallicRoughness"]["baseColorTexture"] = info
        m.update(extra)
        return w.material(m)

    mat = {}
    mat["ground"] = pbr("ground_tiles", (1, 1, 1, 1), 0.0, 0.85, base_texture="ground_tiles",
                        normalTexture={"index": tex["ground_tiles_normal"]})
    mat["stone"] = pbr("stone", (0.82, 0.78, 0.70, 1), 0.0, 0.6)
    # The ground's tile normal map on untextured concrete: normal mapping under a mirrored node.
    mat["concrete"] = pbr("concrete_tiled", (0.62, 0.62, 0.64, 1), 0.0, 0.8,
                          normalTexture={"index": tex["ground_tiles_normal"]})
    mat["crate"] = pbr("crate_wood", (1, 1, 1, 1), 0.0, 0.75, base_texture="crate")
    mat["vertex_color"] = pbr("vertex_color", (1, 1, 1, 1), 0.0, 0.45)
    mat["dark_metal"] = pbr("dark_metal", (0.16, 0.16, 0.18, 1), 0.9, 0.35)
    mat["glow"] = pbr("lamp_glow", (1.0, 0.85, 0.6, 1), 0.0, 0.5, emissiveFactor=[1.0, 0.62, 0.25],
                      extensions={"KHR_materials_emissive_strength": {"emissiveStrength": 5.0}})
    mat["gold"] = pbr("gold_polished", (1.0, 0.78, 0.34, 1), 1.0, 0.12)
    showcase = [
        pbr("showcase_gold_mirror", (1.0, 0.78, 0.34, 1), 1.0, 0.05),
        pbr("showcase_copper_satin", (0.95, 0.64, 0.54, 1), 1.0, 0.4),
        pbr("showcase_steel_rough", (0.56, 0.57, 0.58, 1), 1.0, 0.8),
        pbr("showcase_red_gloss", (0.75, 0.08, 0.06, 1), 0.0, 0.12),
        pbr("showcase_blue_matte", (0.10, 0.25, 0.70, 1), 0.0, 0.95),
    ]
    mat["fence"] = pbr("fence_mask", (1, 1, 1, 1), 0.6, 0.5, base_texture="fence_mask", alphaMode="MASK",
                       alphaCutoff=0.5, doubleSided=True)
    mat["glass"] = pbr("glass_blend", (0.55, 0.78, 1.0, 0.28), 0.0, 0.05, alphaMode="BLEND",
                       doubleSided=True)
    mat["banner"] = pbr("banner_double_sided", (1, 1, 1, 1), 0.0, 0.9, base_texture="banner",
                        doubleSided=True)
    # 3 repeats around the shaft and 8 up its 16 m, turned a quarter; the integer repeat count
    # around keeps the stripes seamless at u = 0 / 1 whatever the rotation.
    mat["tower"] = pbr("tower_stripes", (1, 1, 1, 1), 0.0, 0.5, base_texture="tower_stripes",
                       texture_transform={"offset": [0.0, 0.25], "rotation": round(math.pi / 2, 9),
                                          "scale": [3.0, 8.0]})

    # Geometry, built once each.
    geo = {
        "ground": ground("ground", 200.0, 40, 2.0),  # edges 100 m out: far past the course
        "sphere": sphere("sphere_unit", 48, 24),
        "arch_pillar": cylinder("arch_pillar", 0.42, 2.5, 32),
        # Swept a little past the half circle so the tube's open ends sink into the pillars' tops.
        "arch_ring": torus("arch_ring", 2.5, 0.3, 48, 16, -0.12, math.pi + 0.12),
        "crate": box("crate_unit", 1.0, 1.0, 1.0, uv_of=uv_per_face),
        "color_cube": box("color_cube", 1.6, 1.6, 1.6, bottom=False,
                          color_of=lambda p: (p[0] / 1.6 + 0.5, p[1] / 1.6, p[2] / 1.6 + 0.5)),
        "lamp_pole": cylinder("lamp_pole", 0.07, 3.0, 16),
        "pillar": cylinder("slalom_pillar", 0.4, 4.5, 32, top=False),
        "capital": box("pillar_capital", 1.0, 0.35, 1.0),
        "pedestal": cylinder("pedestal", 0.3, 0.8, 24),
        "spot_post": cylinder("spot_post", 0.1, 5.9, 16),
        "spot_arm": box("spot_arm", 1.9, 0.12, 0.12),
        "spot_head": box("spot_head", 0.34, 0.22, 0.34),
        "fence_post": box("fence_post", 0.12, 1.5, 0.12, bottom=False),
        "fence_panel": quad_xy("fence_panel", -1.0, 1.0, 0.15, 1.35),
        # Posts stand 7 cm above the top rail and the rails are thinner than the posts: no two
        # coplanar faces overlap where they meet.
        "glass_post": box("glass_post", 0.12, 3.05, 0.12, bottom=False),
        "glass_rail": box("glass_rail", 3.0, 0.12, 0.08),
        "glass_pane": quad_xy("glass_pane", -1.5, 1.5, 0.26, 2.92, with_uv=False),
        "banner_pole": cylinder("banner_pole", 0.05, 3.1, 12),
        "banner_cloth": quad_xy("banner_cloth", -1.03, 1.03, 1.5, 2.9),
        "plinth": box("tower_plinth", 3.0, 0.6, 3.0, bottom=False),
        "tower": cylinder("tower_shaft", 1.0, 16.0, 48, top=False, with_uv=True),
        "hoop": torus("hoop_ring", 1.8, 0.18, 64, 16),
        "hoop_post": cylinder("hoop_post", 0.06, 2.8, 12, top=False),
        "stairs": stairs("stairs", 6, 0.5, 0.4, 3.0, 2.0),
        "ruin_column": cylinder("ruin_column", 0.45, 1.0, 32, top=True, bottom=True),
    }
    def m(g, material):
        return w.mesh(geo[g], mat[material] if isinstance(material, str) else material)

    roots = []
    node = w.node

    roots.append(node("Ground", m("ground", "ground")))

    ax, az = LAYOUT["arch"]
    roots.append(node("ArchGate", t=(ax, 0, az), children=[
        node("ArchPillarWest", m("arch_pillar", "stone"), t=(-2.5, 0, 0)),
        node("ArchPillarEast", m("arch_pillar", "stone"), t=(2.5, 0, 0)),
        node("ArchRing", m("arch_ring", "stone"), t=(0, 2.5, 0)),
    ]))

    cx, cz = LAYOUT["crates"]
    roots.append(node("Crates", t=(cx, 0, cz), children=[
        node("CrateLarge", m("crate", "crate"), r=yaw(10), s=(1.2, 1.2, 1.2), children=[
            # A child of the large crate: its transform composes (scale 1.2 * 0.75 = 0.9 m).
            node("CrateStacked", m("crate", "crate"), t=(0, 1.0, 0), r=yaw(25), s=(0.75, 0.75, 0.75)),
        ]),
        node("CrateSmall", m("crate", "crate"), t=(1.3, 0, -0.7), r=yaw(-20), s=(0.7, 0.7, 0.7)),
    ]))

    qx, qz = LAYOUT["color_cube"]
    roots.append(node("VertexColorCube", m("color_cube", "vertex_color"), t=(qx, 0, qz), r=yaw(35)))

    lx, lz = LAYOUT["lamp"]
    point_light = 0
    roots.append(node("LampPost", t=(lx, 0, lz), children=[
        node("LampPole", m("lamp_pole", "dark_metal")),
        node("LampOrb", m("sphere", "glow"), t=(0, 3.28, 0), s=(0.3, 0.3, 0.3)),
        node("LampPointLight", t=(0, 3.28, 0), extensions={"KHR_lights_punctual": {"light": point_light}}),
    ]))

    for i, pz in enumerate(LAYOUT["pillars_z"]):
        roots.append(node(f"SlalomPillar{i + 1}", m("pillar", "stone"), t=(0, 0, pz), children=[
            node(f"SlalomCapital{i + 1}", m("capital", "stone"), t=(0, 4.5, 0)),
        ]))

    sx, sz = LAYOUT["showcase"]
    pedestals = []
    for i, material in enumerate(showcase):
        dz = 2.8 - 1.4 * i
        pedestals.append(node(f"Pedestal{i + 1}", m("pedestal", "stone"), t=(0, 0, dz), children=[
            node(f"ShowcaseSphere{i + 1}", m("sphere", material), t=(0, 1.24, 0), s=(0.45, 0.45, 0.45)),
        ]))
    roots.append(node("MaterialShowcase", t=(sx, 0, sz), children=pedestals))

    rx, rz = LAYOUT["spot_rig"]
    spot_light = 1
    down = rotation_from_to((0, 0, -1), (0, -1, 0))  # lights shine along their node's -Z
    roots.append(node("SpotRig", t=(rx, 0, rz), children=[
        node("SpotPost", m("spot_post", "dark_metal")),
        node("SpotArm", m("spot_arm", "dark_metal"), t=(0.95, 5.75, 0)),
        node("SpotHead", m("spot_head", "dark_metal"), t=(1.8, 5.55, 0)),  # sinks 2 cm into the arm
        node("SpotLight", t=(1.8, 5.5, 0), r=down, extensions={"KHR_lights_punctual": {"light": spot_light}}),
    ]))

    fence_children = []
    for i in range(7):
        fence_children.append(node(f"FencePost{i + 1}", m("fence_post", "dark_metal"), t=(2.0 * i, 0, 0)))
    for i in range(6):
        fence_children.append(node(f"FencePanel{i + 1}", m("fence_panel", "fence"), t=(2.0 * i + 1.0, 0, 0)))
    # The fence's local +x runs south to north (world -z); its panels' front faces east (world +x).
    roots.append(node("Fence", t=(LAYOUT["fence_x"], 0, 11.0), r=yaw(90), children=fence_children))

    gx, gz = LAYOUT["glass"]
    roots.append(node("GlassPane", t=(gx, 0, gz), children=[
        node("GlassPostWest", m("glass_post", "dark_metal"), t=(-1.5, 0, 0)),
        node("GlassPostEast", m("glass_post", "dark_metal"), t=(1.5, 0, 0)),
        node("GlassRailBottom", m("glass_rail", "dark_metal"), t=(0, 0.2, 0)),
        node("GlassRailTop", m("glass_rail", "dark_metal"), t=(0, 2.86, 0)),
        node("GlassSheet", m("glass_pane", "glass")),
    ]))

    bx, bz = LAYOUT["banner"]
    roots.append(node("Banner", t=(bx, 0, bz), children=[
        node("BannerPoleWest", m("banner_pole", "dark_metal"), t=(-1.05, 0, 0)),
        node("BannerPoleEast", m("banner_pole", "dark_metal"), t=(1.05, 0, 0)),
        node("BannerCloth", m("banner_cloth", "banner")),
    ]))

    tx, tz = LAYOUT["tower"]
    roots.append(node("Tower", t=(tx, 0, tz), children=[
        node("TowerPlinth", m("plinth", "stone")),
        node("TowerShaft", m("tower", "tower")),
        node("TowerBall", m("sphere", "gold"), t=(0, 16.0, 0), s=(1.2, 1.2, 1.2)),
    ]))

    hx, hz = LAYOUT["hoop"]
    roots.append(node("Hoop", t=(hx, 0, hz), r=yaw(LAYOUT["hoop_yaw"]), children=[
        node("HoopRing", m("hoop", "gold"), t=(0, 2.8, 0)),
        node("HoopPostWest", m("hoop_post", "dark_metal"), t=(-1.8, 0, 0)),
        node("HoopPostEast", m("hoop_post", "dark_metal"), t=(1.8, 0, 0)),
    ]))

    px, pz = LAYOUT["stairs"]
    roots.append(node("MirroredStairs", t=(px, 0, pz), children=[
        node("StairsEast", m("stairs", "concrete"), t=(1.5, 0, 0)),
        # Negative scale: the same mesh mirrored, so its triangles' winding flips in world space.
        node("StairsWestMirrored", m("stairs", "concrete"), t=(-1.5, 0, 0), s=(-1.0, 1.0, 1.0)),
    ]))

    # Non-uniform node scales: columns stretched in y, one toppled, and a squashed sphere; a renderer
    # must transform their normals by the inverse transpose to shade them right.
    ux, uz = LAYOUT["ruins"]
    roots.append(node("Ruins", t=(ux, 0, uz), children=[
        node("RuinColumnTall", m("ruin_column", "stone"), t=(-0.5, 0, 0), s=(1.0, 2.6, 1.0)),
        node("RuinColumnMid", m("ruin_column", "stone"), t=(0.5, 0, -2.0), s=(1.0, 1.8, 1.0)),
        node("RuinColumnLow", m("ruin_column", "stone"), t=(0.5, 0, 2.0), s=(1.0, 1.2, 1.0)),
        # Lying along x (rotated about z) on one edge of its 32-gon: a line contact, no shared face.
        node("RuinColumnToppled", m("ruin_column", "stone"), t=(-1.2, 0.45, -3.6),
             r=rotation_from_to((0, 1, 0), (1, 0, 0)), s=(1.0, 3.0, 1.0)),
    ]))
    ox, oz = LAYOUT["boulder"]
    roots.append(node("Boulder", m("sphere", "stone"), t=(ox, 0.8, oz), r=yaw(20), s=(1.6, 0.8, 1.2)))

    sun_dir = normalize((0.35, -0.75, -0.55))  # from behind the start, high in the south-west
    roots.append(node("Sun", r=rotation_from_to((0, 0, -1), sun_dir),
                      extensions={"KHR_lights_punctual": {"light": 2}}))

    w.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "lamp_point", "type": "point", "color": [1.0, 0.72, 0.42], "intensity": 30.0, "range": 12.0},
        {"name": "showcase_spot", "type": "spot", "color": [0.85, 0.92, 1.0], "intensity": 200.0,
         "range": 14.0, "spot": {"innerConeAngle": 0.3, "outerConeAngle": 0.65}},
        {"name": "sun", "type": "directional", "color": [1.0, 0.96, 0.90], "intensity": 3.0},
    ]}}
    w.use_extension("KHR_lights_punctual")
    w.doc["scenes"].append({"name": "flythrough default scene", "nodes": roots})
    return w.glb()


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description="Write flythrough's default scene as one GLB file.")
    parser.add_argument("--out", default=os.path.join(here, "..", "scenes", "default.glb"),
                        help="output path (default: scenes/default.glb in this repository)")
    args = parser.parse_args(argv)
    data = build_scene()
    out = os.path.normpath(args.out)
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    tmp = out + ".tmp"
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, out)  # never leave a half-written scene behind
    print(f"wrote {out} ({len(data)} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
