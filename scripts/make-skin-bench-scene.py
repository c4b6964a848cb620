#!/usr/bin/env python3
"""Writes the skinning benchmark's two scenes (Python stdlib, deterministic): a tube of RINGS x
SEGMENTS vertices (default 250 x 400 = 100,000) with normals, skinned to a chain of 64 joints (each
vertex on 2 neighbouring joints, JOINTS_0 / WEIGHTS_0), and the same mesh with no skin. The rest pose
is the bind pose, so both draw the same pixels and the difference is the skinning work alone.

    python3 scripts/make-skin-bench-scene.py OUTDIR [--rings 250 --segments 400 --joints 64]
    -> OUTDIR/skinned.gltf, OUTDIR/unskinned.gltf (+ .bin files)
"""

import argparse
import json
import math
import os
import struct
import sys


def build(rings, segments, joints, skinned):
    pos, nor, jnt, wgt, idx = bytearray(), bytearray(), bytearray(), bytearray(), bytearray()
    height = 4.0
    for r in range(rings):
        y = height * r / (rings - 1)
        u = (joints - 1) * r / (rings - 1)
        j0 = min(int(u), joints - 2)
        w1 = u - j0
        for s in range(segments):
            a = 2 * math.pi * s / segments
            radius = 0.5 + 0.1 * math.sin(3 * a) * math.sin(y)
            pos += struct.pack("<3f", radius * math.cos(a), y, radius * math.sin(a))
            nor += struct.pack("<3f", math.cos(a), 0.0, math.sin(a))
            jnt += struct.pack("<4H", j0, j0 + 1, 0, 0)
            wgt += struct.pack("<4f", 1.0 - w1, w1, 0.0, 0.0)
    for r in range(rings - 1):
        for s in range(segments):
            a, b = r * segments + s, r * segments + (s + 1) % segments
            idx += struct.pack("<6I", a, b + segments, b, a, a + segments, b + segments)
    n = rings * segments
    blobs = [pos, nor, idx] + ([jnt, wgt] if skinned else [])
    ibm = bytearray()
    if skinned:
        for k in range(joints):
            y = height * k / (joints - 1)
            ibm += struct.pack("<16f", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -y, 0, 1)
        blobs.append(ibm)
    data, views = bytearray(), []
    for blob in blobs:
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(blob)})
        data += blob
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3", "min": [-0.6, 0, -0.6], "max": [0.6, height, 0.6]},
        {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5125, "count": (rings - 1) * segments * 6, "type": "SCALAR"},
    ]
    attributes = {"POSITION": 0, "NORMAL": 1}
    nodes = [{"name": "tube", "mesh": 0}]
    doc = {"asset": {"version": "2.0", "generator": "flythrough make-skin-bench-scene.py"}, "scene": 0}
    if skinned:
        accessors += [{"bufferView": 3, "componentType": 5123, "count": n, "type": "VEC4"},
                      {"bufferView": 4, "componentType": 5126, "count": n, "type": "VEC4"},
                      {"bufferView": 5, "componentType": 5126, "count": joints, "type": "MAT4"}]
        attributes.update({"JOINTS_0": 3, "WEIGHTS_0": 4})
        nodes[0]["skin"] = 0
        for k in range(joints):
            node = {"name": "joint %d" % k, "translation": [0, 0 if k == 0 else height / (joints - 1), 0]}
            if k + 1 < joints:
                node["children"] = [k + 2]
            nodes.append(node)
        doc["skins"] = [{"joints": list(range(1, joints + 1)), "inverseBindMatrices": 5, "skeleton": 1}]
    doc.update({"scenes": [{"nodes": [0, 1] if skinned else [0]}], "nodes": nodes,
                "meshes": [{"primitives": [{"attributes": attributes, "indices": 2}]}],
                "accessors": accessors, "bufferViews": views})
    return doc, data


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("--rings", type=int, default=250)
    parser.add_argument("--segments", type=int, default=400)
    parser.add_argument("--joints", type=int, default=64)
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    for name, skinned in (("skinned", True), ("unskinned", False)):
        doc, data = build(args.rings, args.segments, args.joints, skinned)
        doc["buffers"] = [{"byteLength": len(data), "uri": name + ".bin"}]
        with open(os.path.join(args.out, name + ".bin"), "wb") as f:
            f.write(data)
        with open(os.path.join(args.out, name + ".gltf"), "w", encoding="utf-8") as f:
            json.dump(doc, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
