#!/usr/bin/env python3
"""Checks that the default scene still holds every feature the fly-through showcase relies on.

    python3 tests/defaultscene/check_scene_features.py scenes/default.glb

The glTF-Validator says the file is valid; this says it is the scene we want: the extensions, the
material kinds (metal/rough range, emissive with strength, MASK with a cutout, BLEND, double-sided,
vertex colors, a transformed texture, a normal map with tangents), the three punctual light types, a
node hierarchy with a mirrored (negative determinant) node, indexed primitives with their bufferView
targets and 4-byte aligned views, everything standing on the ground plane
without a surface that could z-fight with it, a course 40-60 m long, and a small self-contained GLB.
Prints one line per failed expectation; exit 0 when all hold, 1 otherwise, 2 on unreadable input.
"""

import math
import os
import sys
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_path_clearance as gltf  # noqa: E402  (GLB reading and node transforms)

MAX_BYTES = 2 * 1024 * 1024  # the scene is embedded in the program: keep it small
# A surface this close to y = 0 facing up would fight the ground for depth: 1 mm is far below any
# intended offset and far above float rounding of the positions (1e-7 m at these magnitudes).
GROUND_EPS = 1e-3


def png_has_cutout(png):
    """True when an RGBA PNG (filter 0, as our generator writes) has both alpha 0 and alpha 255."""
    if png[25] != 6:
        return False
    width = int.from_bytes(png[16:20], "big")
    pos, idat = 8, b""
    while pos < len(png):
        n = int.from_bytes(png[pos:pos + 4], "big")
        if png[pos + 4:pos + 8] == b"IDAT":
            idat += png[pos + 8:pos + 8 + n]
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = 1 + 4 * width
    alphas = {raw[r + 1 + 4 * x + 3] for r in range(0, len(raw), stride) for x in range(width)}
    return 0 in alphas and 255 in alphas


def det3(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
            m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
            m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def main(argv):
    if len(argv) != 1:
        print("usage: check_scene_features.py SCENE.glb", file=sys.stderr)
        return 2
    path = argv[0]
    try:
        doc, binary = gltf.read_glb(path)
        size = os.path.getsize(path)
    except (gltf.InputError, OSError, ValueError) as e:
        print(e, file=sys.stderr)
        return 2

    failures = []

    def expect(ok, what):
        if not ok:
            failures.append(what)

    expect(size <= MAX_BYTES, f"GLB is {size} bytes, more than {MAX_BYTES}")
    used = set(doc.get("extensionsUsed", []))
    for ext in ("KHR_lights_punctual", "KHR_texture_transform", "KHR_materials_emissive_strength"):
        expect(ext in used, f"extensionsUsed lacks {ext}")
    expect(not doc.get("extensionsRequired"), "extensionsRequired is set: every extension must be optional")
    expect(all("uri" not in b for b in doc.get("buffers", [])), "a buffer refers to an external file")
    expect(all("bufferView" in im and im.get("mimeType") == "image/png" for im in doc.get("images", [])),
           "an image is not an embedded PNG")

    views = doc.get("bufferViews", [])
    expect(all(v.get("byteOffset", 0) % 4 == 0 for v in views), "a bufferView does not start 4-byte aligned")
    for mesh in doc.get("meshes", []):
        for prim in mesh["primitives"]:
            for attr, a in prim["attributes"].items():
                expect(views[doc["accessors"][a]["bufferView"]].get("target") == 34962,
                       f"mesh {mesh.get('name')}: {attr} bufferView has no ARRAY_BUFFER target")
            index = doc["accessors"][prim["indices"]] if "indices" in prim else None
            expect(index is not None and index["componentType"] in (5123, 5125) and
                   views[index["bufferView"]].get("target") == 34963,
                   f"mesh {mesh.get('name')}: indices missing, not uint16/uint32, or without ELEMENT_ARRAY_BUFFER")

    materials = doc.get("materials", [])
    pbr = [m.get("pbrMetallicRoughness", {}) for m in materials]
    metallic = [p.get("metallicFactor", 1.0) for p in pbr]
    rough = [p.get("roughnessFactor", 1.0) for p in pbr]
    expect(min(metallic) == 0.0 and max(metallic) == 1.0, "metallic factors do not span 0 .. 1")
    expect(min(rough) <= 0.1 and max(rough) >= 0.9, "roughness factors do not span <= 0.1 .. >= 0.9")
    expect(any(max(m.get("emissiveFactor", [0])) > 0 and
               m.get("extensions", {}).get("KHR_materials_emissive_strength", {}).get("emissiveStrength", 1) > 1
               for m in materials), "no emissive material with KHR_materials_emissive_strength > 1")
    images = doc.get("images", [])

    def texture_png(info):
        image = images[doc["textures"][info["index"]]["source"]]
        view = doc["bufferViews"][image["bufferView"]]
        return binary[view.get("byteOffset", 0):view.get("byteOffset", 0) + view["byteLength"]]

    expect(any(m.get("alphaMode") == "MASK" and "baseColorTexture" in p and png_has_cutout(texture_png(p["baseColorTexture"]))
               for m, p in zip(materials, pbr)), "no MASK material whose texture has a cutout (alpha 0 and 255)")
    expect(any(m.get("alphaMode") == "BLEND" and 0 < p.get("baseColorFactor", [1, 1, 1, 1])[3] < 1
               for m, p in zip(materials, pbr)), "no BLEND material with 0 < alpha < 1")
    expect(any(m.get("doubleSided") and m.get("alphaMode", "OPAQUE") == "OPAQUE" for m in materials),
           "no opaque double-sided material")
    expect(any("KHR_texture_transform" in p.get("baseColorTexture", {}).get("extensions", {}) for p in pbr),
           "no base color texture with KHR_texture_transform")

    prims = [(i, p) for i, mesh in enumerate(doc.get("meshes", [])) for p in mesh["primitives"]]
    expect(any("COLOR_0" in p["attributes"] for _, p in prims), "no primitive with vertex colors (COLOR_0)")
    normal_mapped = [p for _, p in prims if "normalTexture" in materials[p["material"]]]
    expect(normal_mapped and all("TANGENT" in p["attributes"] for p in normal_mapped),
           "no normal-mapped primitive, or one without TANGENT")

    lights = doc.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])
    expect({"directional", "point", "spot"} <= {light.get("type") for light in lights},
           "KHR_lights_punctual lacks a directional, point or spot light")

    # Walk the scene: world transforms, hierarchy depth, mirrored mesh nodes, what lies where.
    scene = doc["scenes"][doc.get("scene", 0)]
    identity = [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]
    lit = set()
    state = {"depth": 0, "mirrored": [], "ground": [], "below": [], "fighting": []}
    lo = [math.inf] * 3
    hi = [-math.inf] * 3

    def visit(index, parent, depth):
        node = doc["nodes"][index]
        world = gltf.mat_mul(parent, gltf.node_matrix(node))
        state["depth"] = max(state["depth"], depth)
        if "KHR_lights_punctual" in node.get("extensions", {}):
            lit.add(node["extensions"]["KHR_lights_punctual"]["light"])
        if "mesh" in node:
            name = node.get("name", f"node {index}")
            if det3(world) < 0:
                state["mirrored"].append(name)
            for prim in doc["meshes"][node["mesh"]]["primitives"]:
                pos = [gltf.transform(world, p) for p in gltf.read_accessor(doc, binary, prim["attributes"]["POSITION"])]
                idx = [r[0] for r in gltf.read_accessor(doc, binary, prim["indices"])]
                ys = [p[1] for p in pos]
                if max(abs(y) for y in ys) < GROUND_EPS:
                    state["ground"].append(name)
                    continue
                if min(ys) < -GROUND_EPS:
                    state["below"].append(f"{name} (y {min(ys):.3f})")
                for k in range(3):
                    lo[k] = min(lo[k], min(p[k] for p in pos))
                    hi[k] = max(hi[k], max(p[k] for p in pos))
                for t in range(0, len(idx), 3):
                    a, b, c = pos[idx[t]], pos[idx[t + 1]], pos[idx[t + 2]]
                    if max(abs(a[1]), abs(b[1]), abs(c[1])) >= GROUND_EPS:
                        continue
                    # World-space facing: the cross product flips with a mirroring transform, as the
                    # glTF winding rule does, so compare the sign of the normal's y directly.
                    ny = (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2])
                    if (ny > 0) != (det3(world) < 0):
                        state["fighting"].append(name)
                        break
        for child in node.get("children", []):
            visit(child, world, depth + 1)

    for root in scene["nodes"]:
        visit(root, identity, 1)

    expect(lit == set(range(len(lights))), f"lights placed by nodes {sorted(lit)} != all {len(lights)} lights")
    expect(state["depth"] >= 3, f"node hierarchy only {state['depth']} deep (want >= 3)")
    expect(state["mirrored"], "no mesh node with a mirroring (negative determinant) world transform")
    expect(state["ground"] == ["Ground"], f"ground-plane meshes are {state['ground']}, want just ['Ground']")
    expect(not state["below"], f"meshes reach below the ground: {state['below']}")
    expect(not state["fighting"], f"upward faces on the ground plane (z-fighting): {state['fighting']}")
    course = hi[2] - lo[2]
    expect(40.0 <= course <= 60.0, f"objects span {course:.1f} m along z, want a 40-60 m course")
    expect(hi[1] >= 10.0, f"tallest object is {hi[1]:.1f} m, want something >= 10 m to pass by")

    print(f"{path}: {size} bytes, {len(materials)} materials, {len(lights)} lights, "
          f"{len(doc['nodes'])} nodes (depth {state['depth']}), mirrored: {', '.join(state['mirrored'])}; "
          f"objects x {lo[0]:.1f} .. {hi[0]:.1f}, y {lo[1]:.1f} .. {hi[1]:.1f}, z {lo[2]:.1f} .. {hi[2]:.1f}")
    for f in failures:
        print(f"  FAILED: {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
