"""Write a glTF of one mirror sphere (metallic 1, roughness 0, white) for the orientation check.

A mirror sphere reflects the whole environment, so flythrough and Blender frames of it agree only
when both read the equirectangular HDR with the same orientation (docs/fidelity.md):

  python scripts/fidelity/make_mirror_sphere.py /tmp/fidelity/MirrorSphere.gltf
"""

import base64
import json
import math
import struct
import sys


def sphere(rings=48, segments=96):
    positions, indices = [], []
    for i in range(rings + 1):
        theta = math.pi * i / rings
        for j in range(segments + 1):
            phi = 2 * math.pi * j / segments
            positions.append((math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi)))
    for i in range(rings):
        for j in range(segments):
            a, b = i * (segments + 1) + j, (i + 1) * (segments + 1) + j
            indices += [a, a + 1, b, a + 1, b + 1, b]
    return positions, indices


def main(path):
    positions, indices = sphere()
    vertex_bytes = b"".join(struct.pack("<3f", *p) for p in positions)
    index_bytes = b"".join(struct.pack("<I", i) for i in indices)
    data = vertex_bytes + vertex_bytes + index_bytes  # unit sphere: the normal is the position
    doc = {
        "asset": {"version": "2.0", "generator": "flythrough scripts/fidelity/make_mirror_sphere.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "MirrorSphere"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"name": "mirror", "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1],
                                                                   "metallicFactor": 1, "roughnessFactor": 0}}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(vertex_bytes), "target": 34962},
            {"buffer": 0, "byteOffset": len(vertex_bytes), "byteLength": len(vertex_bytes), "target": 34962},
            {"buffer": 0, "byteOffset": 2 * len(vertex_bytes), "byteLength": len(index_bytes), "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3",
             "min": [-1, -1, -1], "max": [1, 1, 1]},
            {"bufferView": 1, "componentType": 5126, "count": len(positions), "type": "VEC3"},
            {"bufferView": 2, "componentType": 5125, "count": len(indices), "type": "SCALAR"},
        ],
    }
    with open(path, "w") as f:
        json.dump(doc, f)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: make_mirror_sphere.py OUT.gltf")
    main(sys.argv[1])
