#!/usr/bin/env python3
"""Writes the malformed-glTF corpus tests/data/gltf/bad/ (each file named after what it breaks) and
tests/data/gltf/bad/expected.json (a phrase each error message must contain), plus the tiny good
scene tests/data/gltf/quad.gltf. Deterministic. Regenerate: python3 scripts/make-bad-gltf.py"""
import base64, copy, importlib.util, json, os, struct, zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "gltf")

def buffer_bytes():
    # A unit quad: 4 positions (float32 x3), 6 uint16 indices.
    pos = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    data = b"".join(struct.pack("<3f", *p) for p in pos)
    data += struct.pack("<6H", 0, 1, 2, 0, 2, 3) + b"\0\0"
    return data

def quad():
    data = buffer_bytes()
    return {
        "asset": {"version": "2.0", "generator": "flythrough make-bad-gltf.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.2, 0.2, 1]}}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [-1, -1, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 48, "target": 34962},
            {"buffer": 0, "byteOffset": 48, "byteLength": 12, "target": 34963},
        ],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
    }

def variant(edit):
    doc = copy.deepcopy(quad())
    edit(doc)
    return doc

def set_index_out_of_range(doc):
    data = bytearray(buffer_bytes())
    struct.pack_into("<H", data, 48 + 4, 9)  # index 9 of 4 vertices
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bytes(data)).decode()

def cycle(doc):
    doc["nodes"] = [{"mesh": 0, "children": [1]}, {"children": [0]}]

def huge_coordinates(doc):
    # Corners at +-3e38 (finite floats): their box's size and center overflow float.
    pos = [(-3e38, -3e38, 0), (3e38, -3e38, 0), (3e38, 3e38, 0), (-3e38, 3e38, 0)]
    data = b"".join(struct.pack("<3f", *p) for p in pos) + struct.pack("<6H", 0, 1, 2, 0, 2, 3) + b"\0\0"
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    doc["accessors"][0].update(min=[-3e38, -3e38, 0], max=[3e38, 3e38, 0])

def jpeg_header(width, height):
    """A baseline JPEG that declares width x height and holds no scan: 23 bytes."""
    sof = b"\xff\xc0" + struct.pack(">HBHHB", 17, 8, height, width, 3) + b"\x01\x22\x00\x02\x11\x01\x03\x11\x01"
    return b"\xff\xd8" + sof + b"\xff\xd9"

def png_header(width, height):
    """A PNG signature and IHDR declaring width x height RGBA8, nothing else."""
    ihdr = b"IHDR" + struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + ihdr + struct.pack(">I", zlib.crc32(ihdr))

def with_images(doc, blobs, mime):
    doc["images"] = [{"uri": "data:%s;base64,%s" % (mime, base64.b64encode(b).decode())} for b in blobs]
    doc["textures"] = [{"source": i} for i in range(len(blobs))]
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}

def animated(times, values, kind="VEC3", path="translation", interpolation="LINEAR", node=0):
    """An edit that adds one animation (its data in a second buffer): times, flat values of `kind`."""
    def edit(doc):
        data = struct.pack("<%df" % len(times), *times) + struct.pack("<%df" % len(values), *values)
        doc["buffers"].append({"byteLength": len(data),
                               "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()})
        doc["bufferViews"] += [{"buffer": 1, "byteOffset": 0, "byteLength": 4 * len(times)},
                               {"buffer": 1, "byteOffset": 4 * len(times), "byteLength": 4 * len(values)}]
        width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[kind]
        doc["accessors"] += [{"bufferView": 2, "componentType": 5126, "count": len(times), "type": "SCALAR"},
                             {"bufferView": 3, "componentType": 5126, "count": len(values) // width, "type": kind}]
        doc["animations"] = [{"samplers": [{"input": 2, "output": 3, "interpolation": interpolation}],
                              "channels": [{"sampler": 0, "target": {"node": node, "path": path}}]}]
    return edit


def declares_instances(count):
    """An edit: node 0 draws `count` instances from a TRANSLATION accessor without a buffer view."""
    def edit(doc):
        doc["extensionsUsed"] = ["EXT_mesh_gpu_instancing"]
        doc["accessors"].append({"componentType": 5126, "count": count, "type": "VEC3"})
        doc["nodes"][0]["extensions"] = {"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": 2}}}
    return edit

def variant_mapping_out_of_range(doc):
    doc["extensions"] = {"KHR_materials_variants": {"variants": [{"name": "a"}]}}
    doc["meshes"][0]["primitives"][0]["extensions"] = {
        "KHR_materials_variants": {"mappings": [{"material": 9, "variants": [0]}]}}

CASES = {
    "animation-times-not-increasing.gltf": (variant(animated([0, 1, 0.5], [0] * 9)), "key times must increase"),
    "animation-output-count-mismatch.gltf": (variant(animated([0, 1, 2], [0] * 6)), "has 2 values for 3 keys"),
    "animation-cubicspline-needs-3-per-key.gltf": (variant(animated([0, 1], [0] * 8, "VEC4", "rotation", "CUBICSPLINE")),
                                                   "in-tangent, value, out-tangent"),
    "animation-channel-node-missing.gltf": (variant(animated([0, 1], [0] * 6, node=5)), "node 5 does not exist"),
    # name: (document or bytes, phrase the message must contain)
    "index-out-of-range.gltf": (variant(set_index_out_of_range), "index"),
    "accessor-past-end-of-buffer.gltf": (variant(lambda d: d["accessors"][0].update(count=400)), "accessors[0]"),
    "bufferview-past-end-of-buffer.gltf": (variant(lambda d: d["bufferViews"][1].update(byteLength=4000)), "bufferViews[1]"),
    "missing-buffer-file.gltf": (variant(lambda d: d["buffers"][0].update(uri="no-such-file.bin")), "no-such-file.bin"),
    "absolute-uri.gltf": (variant(lambda d: d["buffers"][0].update(uri="/etc/passwd")), "/etc/passwd"),
    "dotdot-uri.gltf": (variant(lambda d: d["buffers"][0].update(uri="../../secret.bin")), "secret.bin"),
    "percent-encoded-dotdot-uri.gltf": (variant(lambda d: d["buffers"][0].update(uri="%2E%2E/secret.bin")), "secret.bin"),
    "http-uri.gltf": (variant(lambda d: d["buffers"][0].update(uri="http://example.invalid/a.bin")), "http"),
    "node-cycle.gltf": (variant(cycle), "cycle"),
    "bad-component-type.gltf": (variant(lambda d: d["accessors"][0].update(componentType=5000)), "componentType"),
    "scene-out-of-range.gltf": (variant(lambda d: d.update(scene=7)), "scene"),
    "mesh-index-out-of-range.gltf": (variant(lambda d: d["nodes"][0].update(mesh=5)), "mesh"),
    "not-json.gltf": (b"{ this is not json", "JSON"),
    # Hostile values (docs/robustness.md, "Limits"): each must fail with exit 2, naming the problem.
    "asset-version-1.gltf": (variant(lambda d: d["asset"].update(version="1.0")), "glTF 1.0 is not supported"),
    "asset-min-version-2-1.gltf": (variant(lambda d: d["asset"].update(minVersion="2.1")), "needs glTF 2.1"),
    "node-scale-1e300.gltf": (variant(lambda d: d["nodes"][0].update(scale=[1e300, 1e300, 1e300])), "limit is 1e15"),
    "huge-coordinates.gltf": (variant(huge_coordinates), "beyond the +-1e18"),
    "jpeg-declares-16000x16000.gltf": (variant(lambda d: with_images(d, [jpeg_header(16000, 16000)] * 2, "image/jpeg")), "decoding image 16000x16000"),
    "truncated.glb": (None, "truncated"),
    # Material extensions (docs/materials.md): a texture that does not exist is an error, as for core slots.
    "clearcoat-texture-out-of-range.gltf": (variant(lambda d: d["materials"][0].update(extensions={
        "KHR_materials_clearcoat": {"clearcoatFactor": 1.0, "clearcoatTexture": {"index": 3}}})),
        "KHR_materials_clearcoat.clearcoatTexture: texture 3 does not exist"),
    "variant-mapping-material-out-of-range.gltf": (variant(variant_mapping_out_of_range), "mappings[0].material"),
    # The load budget (docs/robustness.md, "Budget round 3"): 3e7 instance matrices (1.92 GB) from 1 KB.
    "instancing-declares-3e7-instances.gltf": (variant(declares_instances(30000000)),
                                               "the matrices of 30000000 instances needs 1920000000 bytes"),
}

def glb(doc):
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    body = struct.pack("<II", len(js), 0x4E4F534A) + js
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body

def deform_cases():
    """The skin / morph / instancing cases: the deform test scene with one thing broken, made by
    scenes/test/deform/make-deform-scenes.py (its BAD table)."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes", "test", "deform",
                        "make-deform-scenes.py")
    spec = importlib.util.spec_from_file_location("make_deform_scenes", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return {name: (module.make(break_doc=breaker).encode(), phrase) for name, (breaker, phrase) in module.BAD.items()}

def main():
    os.makedirs(os.path.join(ROOT, "bad"), exist_ok=True)
    with open(os.path.join(ROOT, "quad.gltf"), "w") as f:
        json.dump(quad(), f, indent=1, sort_keys=True)
        f.write("\n")
    expected = {}
    for name, (content, phrase) in {**CASES, **deform_cases()}.items():
        path = os.path.join(ROOT, "bad", name)
        if name == "truncated.glb":
            content = glb(quad())[:40]
        with open(path, "wb") as f:
            f.write(content if isinstance(content, bytes) else (json.dumps(content, indent=1, sort_keys=True) + "\n").encode())
        expected[name] = phrase
    with open(os.path.join(ROOT, "bad", "expected.json"), "w") as f:
        json.dump(expected, f, indent=1, sort_keys=True)
        f.write("\n")

if __name__ == "__main__":
    main()
