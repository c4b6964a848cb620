#!/usr/bin/env python3
"""Generates the render benchmark's test scenes (docs/performance.md) as GLB files in a folder.

They are made at run time by scripts/bench-render.sh, not committed: 1M triangles is 20 MB.

    python3 scripts/make-bench-scenes.py OUTDIR            # writes all four
    python3 scripts/make-bench-scenes.py OUTDIR --only tri100k

Scenes (plain lit: one untextured metallic-roughness material per mesh; no lights, so the renderer
adds its default key light, except draws4k's sun; each is a closed object the automatic orbit of
`flythrough render SCENE` circles):
  tri100k.glb  one UV sphere, 250 segments x 201 rings: 100,000 triangles, 50,702 vertices, 1 draw
  tri1m.glb    one UV sphere, 1000 x 501: 1,000,000 triangles, 502,502 vertices (32-bit indices), 1 draw
  draws1k.glb  1000 separate small spheres (10 x 6: 100 triangles each, every one its own mesh and
               buffer views) on a 10 x 10 x 10 grid, 10 materials: 1000 draws, 100,000 triangles,
               so it differs from tri100k only in the number of draw calls and state changes.
  draws4k.glb  4096 small spheres (6 x 4: 36 triangles each, radius 0.25) on a 16 x 16 x 16 grid of
               spacing 3, 10 materials, and one KHR_lights_punctual sun: 4096 draws covering a
               small part of the frame, so the draw calls (and the sun's shadow pass, which draws
               them all again) rather than the pixels set the frame's cost.

Python 3 standard library only, deterministic (same bytes every run).
"""

import argparse
import array
import json
import math
import os
import struct
import sys

ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963
FLOAT = 5126
UINT16 = 5123
UINT32 = 5125


def uv_sphere(segments, rings, radius, center=(0.0, 0.0, 0.0)):
    """Positions, normals (flat float lists) and counter-clockwise triangle indices of a UV sphere.

    rings + 1 rows of segments + 1 vertices (poles and the seam duplicated, as a textured mesh
    has them); the degenerate triangles at the poles are left out: 2 * segments * (rings - 1)
    triangles."""
    positions = array.array("f")
    normals = array.array("f")
    for j in range(rings + 1):
        theta = math.pi * j / rings  # 0 at the north pole (+Y)
        y, r = math.cos(theta), math.sin(theta)
        for i in range(segments + 1):
            phi = 2.0 * math.pi * i / segments
            n = (r * math.sin(phi), y, r * math.cos(phi))
            normals.extend(n)
            positions.extend((center[0] + radius * n[0], center[1] + radius * n[1], center[2] + radius * n[2]))
    indices = []
    row = segments + 1
    for j in range(rings):
        for i in range(segments):
            a = j * row + i          # upper left
            b = a + row              # lower left
            c = b + 1                # lower right
            d = a + 1                # upper right
            if j != 0:
                indices.extend((a, b, d))
            if j != rings - 1:
                indices.extend((d, b, c))
    return positions, normals, indices


class Glb:
    """A minimal glTF 2.0 binary writer: one buffer, meshes of one primitive each."""

    def __init__(self, generator):
        self.bin = bytearray()
        self.doc = {"asset": {"version": "2.0", "generator": generator}, "scene": 0,
                    "scenes": [{"nodes": []}], "nodes": [], "meshes": [], "materials": [],
                    "accessors": [], "bufferViews": [], "buffers": []}

    def _view(self, data, target):
        while len(self.bin) % 4:
            self.bin.append(0)  # every bufferView starts 4-byte aligned
        self.doc["bufferViews"].append({"buffer": 0, "byteOffset": len(self.bin),
                                        "byteLength": len(data), "target": target})
        self.bin += data
        return len(self.doc["bufferViews"]) - 1

    def _accessor(self, view, component, count, kind, bounds=None):
        acc = {"bufferView": view, "componentType": component, "count": count, "type": kind}
        if bounds is not None:
            acc["min"], acc["max"] = bounds
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def material(self, name, rgb):
        self.doc["materials"].append({"name": name, "pbrMetallicRoughness": {
            "baseColorFactor": [rgb[0], rgb[1], rgb[2], 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.5}})
        return len(self.doc["materials"]) - 1

    def mesh(self, name, positions, normals, indices, material):
        count = len(positions) // 3
        # min/max of the stored float32 values (array "f" holds exactly those).
        lo = [min(positions[k::3]) for k in range(3)]
        hi = [max(positions[k::3]) for k in range(3)]
        wide = count > 65536
        idx = array.array("I" if wide else "H", indices)
        if sys.byteorder != "little":  # glTF buffers are little-endian
            positions, normals = array.array("f", positions), array.array("f", normals)
            for a in (positions, normals, idx):
                a.byteswap()
        pos = self._accessor(self._view(positions.tobytes(), ARRAY_BUFFER), FLOAT, count, "VEC3", (lo, hi))
        nor = self._accessor(self._view(normals.tobytes(), ARRAY_BUFFER), FLOAT, count, "VEC3")
        ind = self._accessor(self._view(idx.tobytes(), ELEMENT_ARRAY_BUFFER), UINT32 if wide else UINT16,
                             len(idx), "SCALAR")
        self.doc["meshes"].append({"name": name, "primitives": [
            {"attributes": {"POSITION": pos, "NORMAL": nor}, "indices": ind, "material": material, "mode": 4}]})
        return len(self.doc["meshes"]) - 1

    def sun(self, name, rotation):
        """A KHR_lights_punctual directional light on its own node (rotation: a unit quaternion)."""
        ext = self.doc.setdefault("extensions", {}).setdefault("KHR_lights_punctual", {"lights": []})
        ext["lights"].append({"name": name, "type": "directional", "color": [1.0, 0.97, 0.92], "intensity": 3.0})
        self.doc.setdefault("extensionsUsed", []).append("KHR_lights_punctual")
        self.doc["nodes"].append({"name": name, "rotation": [float(v) for v in rotation],
                                  "extensions": {"KHR_lights_punctual": {"light": len(ext["lights"]) - 1}}})
        self.doc["scenes"][0]["nodes"].append(len(self.doc["nodes"]) - 1)

    def node(self, name, mesh, translation=None):
        n = {"name": name, "mesh": mesh}
        if translation is not None:
            n["translation"] = [float(v) for v in translation]
        self.doc["nodes"].append(n)
        self.doc["scenes"][0]["nodes"].append(len(self.doc["nodes"]) - 1)

    def bytes(self):
        while len(self.bin) % 4:
            self.bin.append(0)
        self.doc["buffers"] = [{"byteLength": len(self.bin)}]
        js = json.dumps(self.doc, separators=(",", ":"), ensure_ascii=True).encode("ascii")
        js += b" " * ((4 - len(js) % 4) % 4)  # the JSON chunk is padded with spaces
        total = 12 + 8 + len(js) + 8 + len(self.bin)
        return (struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(js), 0x4E4F534A) + js +
                struct.pack("<II", len(self.bin), 0x004E4942) + bytes(self.bin))


def one_sphere(segments, rings):
    g = Glb("flythrough scripts/make-bench-scenes.py")
    material = g.material("clay", (0.8, 0.55, 0.4))
    p, n, i = uv_sphere(segments, rings, 1.0)
    g.node("sphere", g.mesh("sphere", p, n, i, material))
    return g.bytes()


def many_spheres(per_side=10, segments=10, rings=6, spacing=3.0, radius=1.0, sun=False):
    g = Glb("flythrough scripts/make-bench-scenes.py")
    materials = [g.material("m%d" % k, (0.25 + 0.07 * k, 0.9 - 0.06 * k, 0.3 + 0.05 * (k % 3)))
                 for k in range(10)]
    half = (per_side - 1) / 2.0
    for x in range(per_side):
        for y in range(per_side):
            for z in range(per_side):
                # Each its own mesh and buffers: a VAO bind per draw, as in a real scene of parts.
                p, n, i = uv_sphere(segments, rings, radius)
                name = "s%d_%d_%d" % (x, y, z)
                mesh = g.mesh(name, p, n, i, materials[(x + y + z) % len(materials)])
                g.node(name, mesh, ((x - half) * spacing, (y - half) * spacing, (z - half) * spacing))
    if sun:
        g.sun("sun", (-0.3696, 0.2391, 0.0990, 0.8924))  # from above and the side: pitch -45, yaw 30 degrees
    return g.bytes()


SCENES = {
    "tri100k": lambda: one_sphere(250, 201),
    "tri1m": lambda: one_sphere(1000, 501),
    "draws1k": lambda: many_spheres(),
    "draws4k": lambda: many_spheres(per_side=16, segments=6, rings=4, radius=0.25, sun=True),
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir", help="folder to write the .glb files into (created if missing)")
    parser.add_argument("--only", choices=sorted(SCENES), action="append", help="write only this scene")
    args = parser.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    for name in args.only or SCENES:
        path = os.path.join(args.outdir, name + ".glb")
        data = SCENES[name]()
        tmp = path + ".tmp"
        with open(tmp, "wb") as f:
            f.write(data)
        os.replace(tmp, path)  # a half-written scene never has the final name
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
