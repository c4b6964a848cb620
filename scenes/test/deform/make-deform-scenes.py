#!/usr/bin/env python3
"""Writes the skin / morph / instancing test scenes of tests/golden/deform (Python stdlib only,
deterministic):

  deform.gltf                    a bar skinned to two joints (the upper joint bent 40 degrees in
                                 the rest pose), a quad whose morph target lifts its top edge (mesh
                                 weight 1.0) and a cube drawn 3 times by EXT_mesh_gpu_instancing
  deform-ibm-dropped.gltf        the same with joint 1's inverse bind matrix replaced by identity
  deform-weight-0.9.gltf         the same with the morph weight 0.9 instead of 1.0

    python3 scenes/test/deform/make-deform-scenes.py [--out DIR]

Its BAD table (the deform scene with one thing broken, and the phrase each error must contain) is
the skin / morph / instancing part of the malformed corpus tests/data/gltf/bad, which
scripts/make-bad-gltf.py writes.
"""

import argparse
import base64
import json
import math
import os
import struct
import sys


class Builder:
    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors = [], []

    def add(self, fmt, values, type_, component, count, minmax=None, target=None):
        while len(self.data) % 4:
            self.data.append(0)
        offset = len(self.data)
        self.data += struct.pack("<" + fmt * len(values), *values)
        view = {"buffer": 0, "byteOffset": offset, "byteLength": len(self.data) - offset}
        if target:
            view["target"] = target
        self.views.append(view)
        acc = {"bufferView": len(self.views) - 1, "componentType": component, "count": count, "type": type_}
        if minmax:
            acc["min"], acc["max"] = minmax
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def vec3(self, points, bounds=True, target=34962):
        flat = [c for p in points for c in p]
        mm = ([min(p[i] for p in points) for i in range(3)], [max(p[i] for p in points) for i in range(3)]) if bounds else None
        return self.add("f", flat, "VEC3", 5126, len(points), mm, target)

    def indices(self, idx):
        return self.add("H", idx, "SCALAR", 5123, len(idx), None, 34963)


def box(x0, x1, ys, z0, z1):
    """A column of rings at heights ys; returns positions, indices (sides + caps)."""
    pos, idx = [], []
    for y in ys:
        pos += [(x0, y, z0), (x1, y, z0), (x1, y, z1), (x0, y, z1)]
    for r in range(len(ys) - 1):
        for s in range(4):
            a, b = 4 * r + s, 4 * r + (s + 1) % 4
            c, d = a + 4, b + 4
            idx += [a, d, b, a, c, d]  # outward, counter-clockwise
    top = 4 * (len(ys) - 1)
    idx += [0, 1, 2, 0, 2, 3, top, top + 2, top + 1, top, top + 3, top + 2]
    return pos, idx


def make(ibm_dropped=False, weight=1.0, break_doc=None):
    b = Builder()
    # Skinned bar: rings at y = 0, 0.5, 1, 1.5, 2; joint 0 at the root, joint 1 at y = 1.
    ys = [0.0, 0.5, 1.0, 1.5, 2.0]
    bar_pos, bar_idx = box(-0.15, 0.15, ys, -0.15, 0.15)
    joints, weights = [], []
    for y in ys:
        w1 = 0.0 if y < 1 else (0.5 if y == 1 else 1.0)
        for _ in range(4):
            joints += [0, 1, 0, 0]
            weights += [1 - w1, w1, 0, 0]
    bar = {"attributes": {"POSITION": b.vec3(bar_pos),
                          "JOINTS_0": b.add("B", joints, "VEC4", 5121, len(bar_pos), None, 34962),
                          "WEIGHTS_0": b.add("f", weights, "VEC4", 5126, len(bar_pos), None, 34962)},
           "indices": b.indices(bar_idx), "material": 0}
    ident = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    ibm1 = ident if ibm_dropped else [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1]
    ibm = b.add("f", ident + ibm1, "MAT4", 5126, 2)
    # Morph quad: the target lifts the top edge by 1.
    quad_pos = [(0.8, 0, 0), (1.8, 0, 0), (1.8, 1, 0), (0.8, 1, 0)]
    delta = [(0, 0, 0), (0, 0, 0), (0, 1, 0), (0, 1, 0)]
    quad = {"attributes": {"POSITION": b.vec3(quad_pos)}, "indices": b.indices([0, 1, 2, 0, 2, 3]),
            "targets": [{"POSITION": b.vec3(delta, target=None)}], "material": 1}
    # Instanced cube: 3 instances in a row, the middle one turned 45 degrees about y.
    cube_pos, cube_idx = box(-0.2, 0.2, [0.0, 0.4], -0.2, 0.2)
    cube = {"attributes": {"POSITION": b.vec3(cube_pos)}, "indices": b.indices(cube_idx), "material": 2}
    s = math.sin(math.pi / 8)
    trans = b.add("f", [-0.8, 0, 0, 0, 0, 0, 0.8, 0, 0], "VEC3", 5126, 3)
    rot = b.add("f", [0, 0, 0, 1, 0, s, 0, math.cos(math.pi / 8), 0, 0, 0, 1], "VEC4", 5126, 3)
    scale = b.add("f", [1, 1, 1, 1, 1.5, 1, 1, 1, 1], "VEC3", 5126, 3)
    doc = {
        "asset": {"version": "2.0", "generator": "flythrough make-deform-scenes.py"},
        "extensionsUsed": ["EXT_mesh_gpu_instancing"],
        "scene": 0,
        "scenes": [{"nodes": [0, 1, 3, 4]}],
        "nodes": [
            {"name": "root joint", "translation": [-1.2, 0, 0], "children": [2]},
            {"name": "bar", "mesh": 0, "skin": 0, "translation": [5, 5, 5]},  # ignored: skinned
            {"name": "upper joint", "translation": [0, 1, 0],
             "rotation": [0, 0, math.sin(math.radians(20)), math.cos(math.radians(20))]},
            {"name": "quad", "mesh": 1},
            {"name": "cubes", "mesh": 2, "translation": [0, 0, -1],
             "extensions": {"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": trans, "ROTATION": rot,
                                                                        "SCALE": scale}}}},
        ],
        "skins": [{"joints": [0, 2], "inverseBindMatrices": ibm, "skeleton": 0}],
        "meshes": [{"name": "bar", "primitives": [bar]}, {"name": "quad", "primitives": [quad], "weights": [weight]},
                   {"name": "cube", "primitives": [cube]}],
        "materials": [
            {"name": "bar", "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.3, 0.2, 1], "metallicFactor": 0}},
            {"name": "quad", "doubleSided": True,
             "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.7, 0.3, 1], "metallicFactor": 0}},
            {"name": "cube", "pbrMetallicRoughness": {"baseColorFactor": [0.3, 0.4, 0.9, 1], "metallicFactor": 0}},
        ],
        "accessors": b.accessors,
        "bufferViews": b.views,
        "buffers": [{"byteLength": len(b.data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(b.data)).decode()}],
    }
    if break_doc:
        break_doc(doc, b)
        doc["buffers"][0] = {"byteLength": len(b.data),
                             "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(b.data)).decode()}
    return json.dumps(doc, indent=1, sort_keys=True) + "\n"


SCENES = {
    "deform": lambda: make(),
    "deform-ibm-dropped": lambda: make(ibm_dropped=True),
    "deform-weight-0.9": lambda: make(weight=0.9),
}


def joint_past_count(doc, b):
    doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = b.add(
        "B", [0, 5, 0, 0] * 20, "VEC4", 5121, 20, None, 34962)


def negative_weight(doc, b):
    doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = b.add(
        "f", [1.5, -0.5, 0, 0] * 20, "VEC4", 5126, 20, None, 34962)


def joint_not_a_node(doc, b):
    doc["skins"][0]["joints"] = [0, 99]


def too_few_inverse_binds(doc, b):
    doc["skins"][0]["inverseBindMatrices"] = b.add("f", [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "MAT4", 5126, 1)


def target_count_mismatch(doc, b):
    doc["meshes"][1]["primitives"][0]["targets"][0]["POSITION"] = b.vec3([(0, 0, 0)] * 3, target=None)


def instance_count_mismatch(doc, b):
    attributes = doc["nodes"][4]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]
    attributes["ROTATION"] = b.add("f", [0, 0, 0, 1] * 2, "VEC4", 5126, 2)


BAD = {
    "skin-joint-past-joint-count.gltf": (joint_past_count, "uses joint 5 but skins[0] has 2 joints"),
    "skin-negative-weight.gltf": (negative_weight, "weights must be finite and not negative"),
    "skin-joint-not-a-node.gltf": (joint_not_a_node, "node 99 does not exist"),
    "skin-too-few-inverse-bind-matrices.gltf": (too_few_inverse_binds, "has 1 matrices for 2 joints"),
    "morph-target-count-mismatch.gltf": (target_count_mismatch, "has 3 elements but POSITION has 4"),
    "instancing-count-mismatch.gltf": (instance_count_mismatch, "has 2 elements, expected 3"),
}


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    for name, make_scene in SCENES.items():
        with open(os.path.join(args.out, name + ".gltf"), "w", encoding="utf-8", newline="\n") as f:
            f.write(make_scene())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
