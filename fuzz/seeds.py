#!/usr/bin/env python3
"""Seed inputs for the scene fuzzer (docs/robustness.md, "Fuzzing and sanitizers").

    python3 fuzz/seeds.py project fuzz/seeds/scene     # the project-made seeds kept in the repository
    python3 fuzz/seeds.py hostile fuzz/seeds/scene-hostile  # seeds the loader must refuse (huge values)
    python3 fuzz/seeds.py pack IN.gltf OUT.glb         # one self-contained GLB from a .gltf and its files

`project` writes small glTF / GLB files, each reaching a different part of the loader: data URIs and
the BIN chunk, every index type and primitive mode, sparse accessors, quantized and interleaved
attributes, textures with samplers and KHR_texture_transform, generated tangents, node hierarchies,
cameras, lights, several scenes, animations. Deterministic (the same bytes on every run); standard library only.
The Draco seed in the same folder, draco.glb, comes from fuzz/make_draco_seed.cpp (Python cannot
encode Draco): ninja -C build-fuzz make_draco_seed && build-fuzz/fuzz/make_draco_seed fuzz/seeds/scene/draco.glb

`pack` makes seeds from sample models at run time (scripts/run-fuzzers.sh does it for
../shared/gltf-samples): the scene fuzzer loads from memory with no base folder, so external buffers
and images are moved into the BIN chunk; images larger than --max-image-bytes are dropped (the loader
then uses its fallback texture) so that seeds stay small enough to mutate quickly.
"""

import argparse
import base64
import copy
import json
import os
import struct
import sys
import urllib.parse
import zlib

BYTE, UBYTE, SHORT, USHORT, UINT, FLOAT = 5120, 5121, 5122, 5123, 5125, 5126
FMT = {BYTE: "b", UBYTE: "B", SHORT: "h", USHORT: "H", UINT: "I", FLOAT: "f"}
COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def png_rgba(width, height, pixel):
    """A PNG of width x height RGBA8 pixels; pixel(x, y) -> (r, g, b, a)."""
    rows = b"".join(b"\x00" + bytes(c for x in range(width) for c in pixel(x, y)) for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b"")


def glb(doc, binary):
    """A GLB container: JSON chunk (space padded) and, when binary is non-empty, a BIN chunk."""
    text = json.dumps(doc, separators=(",", ":"), sort_keys=True).encode()
    text += b" " * (-len(text) % 4)
    out = struct.pack("<II", len(text), 0x4E4F534A) + text
    if binary:
        binary = bytes(binary) + b"\x00" * (-len(binary) % 4)
        out += struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<III", 0x46546C67, 2, 12 + len(out)) + out


class Builder:
    """A glTF document with one binary buffer, written as embedded .gltf or as .glb."""

    def __init__(self):
        self.doc = {"asset": {"version": "2.0", "generator": "flythrough fuzz/seeds.py"}}
        self.bin = bytearray()

    def add(self, array, obj):
        self.doc.setdefault(array, []).append(obj)
        return len(self.doc[array]) - 1

    def view(self, data, stride=0, target=None):
        self.bin += b"\x00" * (-len(self.bin) % 4)
        v = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if stride:
            v["byteStride"] = stride
        if target:
            v["target"] = target
        self.bin += data
        return self.add("bufferViews", v)

    def accessor(self, values, ctype, kind, normalized=False, minmax=False, view=None):
        """A tightly packed accessor over a flat list of numbers (or a given view with values=None)."""
        n = COMPONENTS[kind]
        if view is None:
            view = self.view(struct.pack("<%d%s" % (len(values), FMT[ctype]), *values))
        a = {"bufferView": view, "componentType": ctype, "count": len(values) // n, "type": kind}
        if normalized:
            a["normalized"] = True
        if minmax:
            a["min"] = [min(values[i::n]) for i in range(n)]
            a["max"] = [max(values[i::n]) for i in range(n)]
        return self.add("accessors", a)

    def mesh(self, primitives, name=None):
        m = {"primitives": primitives}
        if name:
            m["name"] = name
        return self.add("meshes", m)

    def node(self, **fields):
        return self.add("nodes", fields)

    def scene(self, nodes):
        s = self.add("scenes", {"nodes": nodes})
        self.doc.setdefault("scene", s)
        return s

    def finished(self, uri):
        d = copy.deepcopy(self.doc)
        if self.bin:
            b = {"byteLength": len(self.bin)}
            if uri:
                b["uri"] = uri
            d["buffers"] = [b]
        return d

    def gltf_embedded(self):
        uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(self.bin)).decode()
        return (json.dumps(self.finished(uri), indent=1, sort_keys=True) + "\n").encode()

    def glb(self):
        return glb(self.finished(None), self.bin)


QUAD = [-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]
QUAD_UV = [0, 1, 1, 1, 1, 0, 0, 0]
QUAD_INDICES = [0, 1, 2, 0, 2, 3]


def triangle():
    b = Builder()
    pos = b.accessor([0, 0, 0, 1, 0, 0, 0, 1, 0], FLOAT, "VEC3", minmax=True)
    idx = b.accessor([0, 1, 2, 0], USHORT, "SCALAR")  # 4 u16 = 8 bytes; count fixed below
    b.doc["accessors"][idx]["count"] = 3
    b.scene([b.node(mesh=b.mesh([{"attributes": {"POSITION": pos}, "indices": idx}]))])
    return b


def textured():
    """Normals, two UV sets, a PNG in a buffer view, samplers, texture transform, generated tangents."""
    b = Builder()
    pos = b.accessor(QUAD, FLOAT, "VEC3", minmax=True)
    nrm = b.accessor([0, 0, 1] * 4, FLOAT, "VEC3")
    uv0 = b.accessor(QUAD_UV, FLOAT, "VEC2")
    uv1 = b.accessor([v * 2 for v in QUAD_UV], FLOAT, "VEC2")
    idx = b.accessor(QUAD_INDICES, UINT, "SCALAR")
    checker = png_rgba(4, 4, lambda x, y: (255, 255, 255, 255) if (x + y) % 2 else (40, 80, 160, 255))
    flat = png_rgba(2, 2, lambda x, y: (128, 128, 255, 255))
    img0 = b.add("images", {"bufferView": b.view(checker), "mimeType": "image/png", "name": "checker"})
    img1 = b.add("images", {"uri": "data:image/png;base64," + base64.b64encode(flat).decode()})
    s0 = b.add("samplers", {"magFilter": 9728, "minFilter": 9986, "wrapS": 33071, "wrapT": 33648})
    t0 = b.add("textures", {"source": img0, "sampler": s0})
    t1 = b.add("textures", {"source": img1})
    transform = {"KHR_texture_transform": {"offset": [0.5, 0.25], "rotation": 0.3, "scale": [2, 2], "texCoord": 1}}
    m0 = b.add("materials", {
        "name": "checker",
        "pbrMetallicRoughness": {"baseColorTexture": {"index": t0, "extensions": transform},
                                 "baseColorFactor": [1, 0.9, 0.8, 1], "metallicFactor": 0.2,
                                 "roughnessFactor": 0.7, "metallicRoughnessTexture": {"index": t0}},
        "normalTexture": {"index": t1, "scale": 0.8},
        "occlusionTexture": {"index": t0, "strength": 0.5},
        "emissiveTexture": {"index": t1}, "emissiveFactor": [1, 0.5, 0],
        "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 3}},
        "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": True})
    m1 = b.add("materials", {"extensions": {"KHR_materials_unlit": {}}, "alphaMode": "BLEND"})
    prims = [{"attributes": {"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": uv0, "TEXCOORD_1": uv1},
              "indices": idx, "material": m0},
             {"attributes": {"POSITION": pos, "TEXCOORD_0": uv0}, "indices": idx, "material": m1}]
    b.doc["extensionsUsed"] = ["KHR_texture_transform", "KHR_materials_emissive_strength", "KHR_materials_unlit"]
    b.scene([b.node(mesh=b.mesh(prims, "quad"))])
    return b


def modes():
    """Every primitive mode, u8/u16/u32/implicit indices, vertex colors of two kinds."""
    b = Builder()
    strip = [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0]
    pos = b.accessor(strip, FLOAT, "VEC3", minmax=True)
    col3 = b.accessor([1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, 1, 1], FLOAT, "VEC3")
    col4 = b.accessor([255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 128, 9, 9, 9, 9, 200, 100, 0, 255],
                      UBYTE, "VEC4", normalized=True)
    i8 = b.accessor([0, 1, 2, 3, 4], UBYTE, "SCALAR")
    i16 = b.accessor([0, 1, 2, 3, 4, 0], USHORT, "SCALAR")
    i32 = b.accessor([0, 1, 3, 0, 3, 2], UINT, "SCALAR")
    prims = [{"attributes": {"POSITION": pos, "COLOR_0": col3}, "indices": i8, "mode": 5},
             {"attributes": {"POSITION": pos, "COLOR_0": col4}, "indices": i16, "mode": 6},
             {"attributes": {"POSITION": pos}, "indices": i32, "mode": 4},
             {"attributes": {"POSITION": pos}, "mode": 5},
             {"attributes": {"POSITION": pos}, "mode": 0},
             {"attributes": {"POSITION": pos}, "indices": i8, "mode": 1},
             {"attributes": {"POSITION": pos}, "mode": 2},
             {"attributes": {"POSITION": pos}, "mode": 3}]
    b.scene([b.node(mesh=b.mesh(prims, "modes"))])
    return b


def sparse():
    """Sparse accessors with and without a base view, morph targets."""
    b = Builder()
    base = b.accessor(QUAD, FLOAT, "VEC3", minmax=True)
    idx = b.accessor(QUAD_INDICES, USHORT, "SCALAR")
    sparse_indices = b.view(struct.pack("<2H", 1, 3))
    sparse_values = b.view(struct.pack("<6f", 2, -1, 0.5, -2, 1, 0.25))
    b.doc["accessors"][base]["sparse"] = {"count": 2, "indices": {"bufferView": sparse_indices, "componentType": USHORT},
                                          "values": {"bufferView": sparse_values}}
    zeros = b.add("accessors", {"componentType": FLOAT, "count": 4, "type": "VEC3",
                                "sparse": {"count": 2, "indices": {"bufferView": sparse_indices, "componentType": USHORT},
                                           "values": {"bufferView": sparse_values}}})
    mesh = b.mesh([{"attributes": {"POSITION": base}, "indices": idx, "targets": [{"POSITION": zeros}]}])
    b.doc["meshes"][mesh]["weights"] = [0.5]
    b.scene([b.node(mesh=mesh, name="morphed")])
    return b


def quantized():
    """KHR_mesh_quantization: normalized short positions, byte normals, interleaved with a stride."""
    b = Builder()
    verts = [(-32767, -32767, 0), (32767, -32767, 0), (32767, 32767, 0), (-32767, 32767, 0)]
    interleaved = b"".join(struct.pack("<3h2x3b1x", *p, 0, 0, 127) for p in verts)  # 12 bytes per vertex
    view = b.view(interleaved, stride=12, target=34962)
    pos = b.add("accessors", {"bufferView": view, "componentType": SHORT, "normalized": True, "count": 4,
                              "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]})
    nrm = b.add("accessors", {"bufferView": view, "byteOffset": 8, "componentType": BYTE, "normalized": True,
                              "count": 4, "type": "VEC3"})
    uv = b.accessor([0, 255, 255, 255, 255, 0, 0, 0], UBYTE, "VEC2", normalized=True)
    idx = b.accessor(QUAD_INDICES, UBYTE, "SCALAR")
    b.doc["extensionsUsed"] = b.doc["extensionsRequired"] = ["KHR_mesh_quantization"]
    b.scene([b.node(mesh=b.mesh([{"attributes": {"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": uv},
                                  "indices": idx}]),
                    scale=[2, 2, 2])])
    return b


def hierarchy():
    """TRS and matrix nodes, children, negative scale, cameras, lights, two scenes, a shared mesh."""
    b = Builder()
    pos = b.accessor([0, 0, 0, 1, 0, 0, 0, 1, 0], FLOAT, "VEC3", minmax=True)
    mesh = b.mesh([{"attributes": {"POSITION": pos}}], "tri")
    b.add("cameras", {"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 100, "aspectRatio": 1.5}})
    b.add("cameras", {"type": "orthographic", "orthographic": {"xmag": 2, "ymag": 1, "znear": 0.01, "zfar": 50}})
    b.add("cameras", {"type": "perspective", "perspective": {"yfov": 1.0, "znear": 0.5}})
    b.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "point", "color": [1, 0.8, 0.6], "intensity": 20, "range": 10},
        {"type": "spot", "intensity": 5, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
        {"type": "directional", "name": "sun", "intensity": 3}]}}
    b.doc["extensionsUsed"] = ["KHR_lights_punctual"]
    leaf = b.node(mesh=mesh, scale=[-1, 1, 1], name="mirrored")
    lamp = b.node(translation=[0, 3, 0], extensions={"KHR_lights_punctual": {"light": 0}})
    spot = b.node(rotation=[0.3826834, 0, 0, 0.9238795], extensions={"KHR_lights_punctual": {"light": 1}})
    sun = b.node(rotation=[0, 0, 0, 2], extensions={"KHR_lights_punctual": {"light": 2}})
    cam = b.node(camera=0, translation=[0, 1, 5])
    ortho = b.node(camera=1, matrix=[1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 10, 0, 1])
    mid = b.node(children=[leaf, spot], translation=[1, 2, 3], rotation=[0, 0.7071068, 0, 0.7071068], scale=[2, 2, 2])
    root = b.node(children=[mid, lamp, cam], matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1])
    second = b.node(mesh=mesh, children=[ortho, sun, b.node(camera=2)])
    b.scene([root])
    b.add("scenes", {"nodes": [second], "name": "second"})
    b.doc["scene"] = 1
    return b


def animated():
    """Animations: every path (translation, rotation, scale, weights) and interpolation (LINEAR,
    STEP, CUBICSPLINE), a normalized-short rotation output, a sampler shared by two channels, two
    animations on one node and a KHR_animation_pointer channel (ignored with a warning)."""
    b = Builder()
    pos = b.accessor([0, 0, 0, 1, 0, 0, 0, 1, 0], FLOAT, "VEC3", minmax=True)
    target = b.accessor([0, 0, 0.5, 0, 0, 0.5, 0, 0, 0.5], FLOAT, "VEC3")
    mesh = b.add("meshes", {"primitives": [{"attributes": {"POSITION": pos}, "targets": [{"POSITION": target}]}],
                            "weights": [0.25]})
    child = b.node(mesh=mesh, translation=[0, 1, 0], name="child")
    root = b.node(children=[child], name="root")
    b.scene([root])
    times = b.accessor([0, 0.5, 1], FLOAT, "SCALAR")
    moves = b.accessor([0, 0, 0, 1, 0, 0, 1, 1, 0], FLOAT, "VEC3")
    turns = b.accessor([0, 0, 0, 32767, 0, 0, 23170, 23170, 0, 0, 32767, 0], SHORT, "VEC4", normalized=True)
    cubic = b.accessor([0, 1, 0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 0, 2, 0, 1, 1, 1, 0, 1, 0, 0, 1, 1, 0, 1, 0], FLOAT, "VEC3")
    weights = b.accessor([0, 1, 0], FLOAT, "SCALAR")
    b.add("animations", {"name": "all paths", "samplers": [
        {"input": times, "output": moves},
        {"input": times, "output": turns, "interpolation": "LINEAR"},
        {"input": times, "output": cubic, "interpolation": "CUBICSPLINE"},
        {"input": times, "output": weights, "interpolation": "STEP"}], "channels": [
        {"sampler": 0, "target": {"node": root, "path": "translation"}},
        {"sampler": 1, "target": {"node": child, "path": "rotation"}},
        {"sampler": 2, "target": {"node": child, "path": "scale"}},
        {"sampler": 3, "target": {"node": child, "path": "weights"}},
        {"sampler": 0, "target": {"node": child, "path": "translation"}},
        {"sampler": 3, "target": {"path": "pointer", "extensions": {
            "KHR_animation_pointer": {"pointer": "/materials/0/alphaCutoff"}}}}]})
    b.add("animations", {"name": "second", "samplers": [{"input": times, "output": moves, "interpolation": "STEP"}],
                         "channels": [{"sampler": 0, "target": {"node": root, "path": "translation"}}]})
    b.doc["extensionsUsed"] = ["KHR_animation_pointer"]
    return b


def empty_scene():
    """No meshes at all, no buffers: the smallest valid file."""
    b = Builder()
    b.scene([b.node(name="empty")])
    return b


def jpeg_header(width, height):
    """A baseline JPEG that declares width x height and holds no scan (the decoder must not trust it)."""
    sof = b"\xff\xc0" + struct.pack(">HBHHB", 17, 8, height, width, 3) + b"\x01\x22\x00\x02\x11\x01\x03\x11\x01"
    return b"\xff\xd8" + sof + b"\xff\xd9"


def hostile_values():
    """Values past what float rendering holds: a node scale of 1e300, a base color of 1e300, a
    texture-transform scale of 1e308 and a JPEG declaring 16000x16000 (docs/robustness.md, "Limits")."""
    b = Builder()
    pos = b.accessor(QUAD, FLOAT, "VEC3", minmax=True)
    uv0 = b.accessor(QUAD_UV, FLOAT, "VEC2")
    img = b.add("images", {"bufferView": b.view(jpeg_header(16000, 16000)), "mimeType": "image/jpeg"})
    tex = b.add("textures", {"source": img})
    transform = {"KHR_texture_transform": {"scale": [1e308, 1], "offset": [0, 1e300]}}
    mat = b.add("materials", {"pbrMetallicRoughness": {"baseColorTexture": {"index": tex, "extensions": transform},
                                                       "baseColorFactor": [1e300, 1, 1, 1]}})
    b.doc["extensionsUsed"] = ["KHR_texture_transform"]
    mesh = b.mesh([{"attributes": {"POSITION": pos, "TEXCOORD_0": uv0}, "material": mat}])
    b.scene([b.node(mesh=mesh, scale=[1e300, 1, 1]), b.node(mesh=mesh, translation=[0, 3e38, 0])])
    return b


def version_one():
    b = triangle()
    b.doc["asset"] = {"version": "1.0", "minVersion": "2.1"}
    return b


def draco_huge_counts():
    """A Draco stream (bitstream 2.2, sequential) whose header declares 2^28 faces: the loader must
    refuse it from the header, before libdraco allocates for them (docs/robustness.md)."""
    def varint(n):
        out = b""
        while True:
            low, n = n & 0x7F, n >> 7
            if not n:
                return out + bytes([low])
            out += bytes([low | 0x80])
    stream = b"DRACO" + bytes([2, 2, 1, 0, 0, 0]) + varint(1 << 28) + varint(3) + bytes([1])
    b = Builder()
    view = b.view(stream)
    pos = b.add("accessors", {"componentType": FLOAT, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]})
    idx = b.add("accessors", {"componentType": 5125, "count": 3, "type": "SCALAR"})
    b.doc["extensionsUsed"] = b.doc["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    draco = {"KHR_draco_mesh_compression": {"bufferView": view, "attributes": {"POSITION": 0}}}
    mesh = b.mesh([{"attributes": {"POSITION": pos}, "indices": idx, "extensions": draco}])
    b.scene([b.node(mesh=mesh)])
    return b


def budget_hazards():
    """What the load budget must see before allocating (docs/robustness.md, "Budget round 3"): a 1x1
    PNG whose IDAT inflates to 4 MB (a zlib bomb; not decoded), a light of intensity and color 1e300
    (clamped, warned) and a node declaring 3e7 instances from an accessor without a buffer view,
    refused before its 1.92 GB of matrices are built."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    ihdr = struct.pack(">IIBBBBB", 1, 1, 8, 6, 0, 0, 0)
    bomb = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"\0" * (4 << 20), 9)) +
            chunk(b"IEND", b""))
    b = Builder()
    pos = b.accessor(QUAD[:9], FLOAT, "VEC3", minmax=True)  # one triangle: no index buffer needed
    uv0 = b.accessor(QUAD_UV[:6], FLOAT, "VEC2")
    img = b.add("images", {"bufferView": b.view(bomb), "mimeType": "image/png"})
    tex = b.add("textures", {"source": img})
    mat = b.add("materials", {"pbrMetallicRoughness": {"baseColorTexture": {"index": tex}}})
    mesh = b.mesh([{"attributes": {"POSITION": pos, "TEXCOORD_0": uv0}, "material": mat}])
    b.doc["extensionsUsed"] = ["KHR_lights_punctual", "EXT_mesh_gpu_instancing"]
    b.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "spot", "intensity": 1e300, "color": [1e300, 1, -1], "range": 1e300,
         "spot": {"innerConeAngle": 9, "outerConeAngle": 9}}]}}
    many = b.add("accessors", {"componentType": FLOAT, "count": 30000000, "type": "VEC3"})
    instancing = {"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": many}}}
    b.scene([b.node(extensions={"KHR_lights_punctual": {"light": 0}}), b.node(mesh=mesh, extensions=instancing)])
    return b


SEEDS = {
    "triangle.gltf": lambda: triangle().gltf_embedded(),
    "triangle.glb": lambda: triangle().glb(),
    "textured.glb": lambda: textured().glb(),
    "textured.gltf": lambda: textured().gltf_embedded(),
    "modes.gltf": lambda: modes().gltf_embedded(),
    "sparse.gltf": lambda: sparse().gltf_embedded(),
    "quantized.glb": lambda: quantized().glb(),
    "hierarchy.gltf": lambda: hierarchy().gltf_embedded(),
    "hierarchy.glb": lambda: hierarchy().glb(),
    "empty.gltf": lambda: empty_scene().gltf_embedded(),
    # Skins (JOINTS/WEIGHTS, inverse bind matrices), a morph target with weights, EXT_mesh_gpu_instancing.
    "deform.gltf": lambda: deform_scene(),
    "animated.gltf": lambda: animated().gltf_embedded(),
    "animated.glb": lambda: animated().glb(),
}

# Seeds the loader must refuse with a one-line error (tests/fuzzregress checks that they are).
HOSTILE_SEEDS = {
    "hostile-values.glb": lambda: hostile_values().glb(),
    "version-one.gltf": lambda: version_one().gltf_embedded(),
    "draco-huge-counts.glb": lambda: draco_huge_counts().glb(),
    "budget-hazards.glb": lambda: budget_hazards().glb(),
}


def deform_scene():
    """scenes/test/deform/deform.gltf (made by its generator there): skins, morphs, instancing."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes", "test", "deform", "deform.gltf")
    with open(path, "rb") as f:
        return f.read()


def write_project_seeds(out, seeds):
    os.makedirs(out, exist_ok=True)
    for name, make in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(make())
    print("seeds: wrote %d files to %s" % (len(seeds), out))


def read_glb(data):
    """(json document, BIN chunk bytes) of a GLB."""
    length = struct.unpack_from("<I", data, 8)[0]
    offset, doc, binary = 12, None, b""
    while offset + 8 <= min(length, len(data)):
        size, kind = struct.unpack_from("<II", data, offset)
        chunk = data[offset + 8:offset + 8 + size]
        if kind == 0x4E4F534A:
            doc = json.loads(chunk.decode())
        elif kind == 0x004E4942:
            binary = chunk
        offset += 8 + size
    return doc, binary


def pack(src, dst, max_image_bytes):
    """src (.gltf with external or data: URIs, or .glb) -> one GLB with everything in its BIN chunk."""
    with open(src, "rb") as f:
        data = f.read()
    if data[:4] == b"glTF":
        doc, glb_bin = read_glb(data)
    else:
        doc, glb_bin = json.loads(data.decode("utf-8")), b""
    folder = os.path.dirname(src)

    def fetch(uri):
        if uri.startswith("data:"):
            return base64.b64decode(uri.split(",", 1)[1])
        with open(os.path.join(folder, urllib.parse.unquote(uri)), "rb") as f:
            return f.read()

    out = bytearray()
    starts = []  # where each old buffer starts in the new one
    for i, buf in enumerate(doc.get("buffers", [])):
        out += b"\x00" * (-len(out) % 8)
        starts.append(len(out))
        out += fetch(buf["uri"]) if "uri" in buf else glb_bin
        if len(out) - starts[-1] < buf["byteLength"]:
            out += b"\x00" * (buf["byteLength"] - (len(out) - starts[-1]))
    for view in doc.get("bufferViews", []):
        view["byteOffset"] = view.get("byteOffset", 0) + starts[view["buffer"]]
        view["buffer"] = 0
    for image in doc.get("images", []):
        if "uri" not in image:
            continue
        try:
            pixels = fetch(image["uri"])
        except OSError:
            pixels = b""
        del image["uri"]
        if 0 < len(pixels) <= max_image_bytes:
            out += b"\x00" * (-len(out) % 4)
            doc.setdefault("bufferViews", []).append({"buffer": 0, "byteOffset": len(out), "byteLength": len(pixels)})
            image["bufferView"] = len(doc["bufferViews"]) - 1
            image.setdefault("mimeType", "image/jpeg" if pixels[:2] == b"\xff\xd8" else "image/png")
            out += pixels
        else:
            image["name"] = image.get("name", "dropped")  # no data: the loader's fallback checker
    if out:
        doc["buffers"] = [{"byteLength": len(out)}]
    else:
        doc.pop("buffers", None)
    with open(dst, "wb") as f:
        f.write(glb(doc, out))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("project", help="write the project-made scene seeds")
    p.add_argument("out")
    h = sub.add_parser("hostile", help="write the scene seeds the loader must refuse")
    h.add_argument("out")
    k = sub.add_parser("pack", help="pack a .gltf and its files into one .glb")
    k.add_argument("src")
    k.add_argument("dst")
    k.add_argument("--max-image-bytes", type=int, default=64 << 10)
    args = parser.parse_args()
    if args.command in ("project", "hostile"):
        write_project_seeds(args.out, SEEDS if args.command == "project" else HOSTILE_SEEDS)
    else:
        try:
            pack(args.src, args.dst, args.max_image_bytes)
        except (OSError, ValueError, KeyError, struct.error) as e:
            print("seeds: cannot pack %s: %s" % (args.src, e), file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
