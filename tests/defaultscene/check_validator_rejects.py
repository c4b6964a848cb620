#!/usr/bin/env python3
"""Shows that the validator test can fail: breaks copies of the default scene in the ways the scene
generator must avoid and expects tests/defaultscene/validate.mjs to reject each with the right code.

    python3 tests/defaultscene/check_validator_rejects.py scenes/default.glb WORKDIR [NODE]

Exit 0 when every broken copy is rejected, 1 when one is accepted (or rejected for another reason),
2 on unreadable input, 77 (skip) when node or the gltf-validator package is missing.
"""

import json
import os
import shutil
import struct
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_path_clearance as gltf  # noqa: E402  (GLB reading)

SKIP = 77


def glb(doc, binary):
    js = json.dumps(doc, separators=(",", ":")).encode("ascii")
    js += b" " * ((4 - len(js) % 4) % 4)
    total = 12 + 8 + len(js) + 8 + len(binary)
    return (struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(js), 0x4E4F534A) + js +
            struct.pack("<II", len(binary), 0x004E4942) + bytes(binary))


def first_attribute(doc, name):
    for mesh in doc["meshes"]:
        for prim in mesh["primitives"]:
            if name in prim["attributes"]:
                return doc["accessors"][prim["attributes"][name]]
    raise ValueError(f"no {name} attribute in the scene")


def element_offset(doc, accessor, index, component):
    view = doc["bufferViews"][accessor["bufferView"]]
    width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[accessor["type"]]
    return view.get("byteOffset", 0) + accessor.get("byteOffset", 0) + 4 * (index * width + component)


def no_position_bounds(doc, binary):
    acc = first_attribute(doc, "POSITION")
    del acc["min"], acc["max"]


def non_unit_normal(doc, binary):
    off = element_offset(doc, first_attribute(doc, "NORMAL"), 0, 0)
    for k in range(3):
        (v,) = struct.unpack_from("<f", binary, off + 4 * k)
        struct.pack_into("<f", binary, off + 4 * k, 2.0 * v)


def bad_tangent_sign(doc, binary):
    struct.pack_into("<f", binary, element_offset(doc, first_attribute(doc, "TANGENT"), 0, 3), 0.5)


def undeclared_extension(doc, binary):
    doc["extensionsUsed"].remove("KHR_lights_punctual")


def index_out_of_range(doc, binary):
    prim = doc["meshes"][0]["primitives"][0]
    acc = doc["accessors"][prim["indices"]]
    view = doc["bufferViews"][acc["bufferView"]]
    count = doc["accessors"][prim["attributes"]["POSITION"]]["count"]
    struct.pack_into("<H" if acc["componentType"] == 5123 else "<I", binary, view.get("byteOffset", 0), count)


def image_without_mime_type(doc, binary):
    del doc["images"][0]["mimeType"]


def misaligned_accessor(doc, binary):
    first_attribute(doc, "NORMAL")["byteOffset"] = 2  # float data must start on a 4-byte boundary


# (name, mutation, the validator's issue code that must appear)
CASES = [
    ("position accessor without min/max", no_position_bounds, "MESH_PRIMITIVE_POSITION_ACCESSOR_WITHOUT_BOUNDS"),
    ("normal of length 2", non_unit_normal, "ACCESSOR_VECTOR3_NON_UNIT"),
    ("tangent w = 0.5", bad_tangent_sign, "ACCESSOR_INVALID_SIGN"),
    ("extension missing from extensionsUsed", undeclared_extension, "UNDECLARED_EXTENSION"),
    ("index past the vertex count", index_out_of_range, "ACCESSOR_INDEX_OOB"),
    ("embedded image without mimeType", image_without_mime_type, "UNSATISFIED_DEPENDENCY"),
    ("float accessor at a 2-byte offset", misaligned_accessor, "ACCESSOR_TOTAL_OFFSET_ALIGNMENT"),
]


def main(argv):
    if len(argv) not in (2, 3):
        print("usage: check_validator_rejects.py SCENE.glb WORKDIR [NODE]", file=sys.stderr)
        return 2
    scene, workdir = argv[0], argv[1]
    node = argv[2] if len(argv) == 3 else shutil.which("node")
    if not node or not shutil.which(node):
        print("SKIP: node is not installed; run scripts/install-validator.sh")
        return SKIP
    validate = os.path.join(os.path.dirname(os.path.abspath(__file__)), "validate.mjs")
    try:
        doc0, binary0 = gltf.read_glb(scene)
    except gltf.InputError as e:
        print(e, file=sys.stderr)
        return 2
    os.makedirs(workdir, exist_ok=True)
    failures = 0
    for i, (name, mutate, code) in enumerate(CASES):
        doc, binary = json.loads(json.dumps(doc0)), bytearray(binary0)
        mutate(doc, binary)
        path = os.path.join(workdir, f"broken-{i}.glb")
        with open(path, "wb") as f:
            f.write(glb(doc, binary))
        run = subprocess.run([node, validate, path], capture_output=True, text=True, timeout=120)
        output = run.stdout + run.stderr
        if run.returncode == SKIP:
            print(output.strip())
            return SKIP
        if run.returncode == 1 and code in output:
            print(f"rejected as expected: {name} ({code})")
        else:
            failures += 1
            print(f"FAILED: {name}: validate.mjs exited {run.returncode}, expected 1 with {code}:\n{output}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
