#!/usr/bin/env python3
"""Generates the small glTF scenes the golden-image tests render (tests/golden), one per renderer
feature, plus the scene variants the sensitivity tests use. Each is one self-contained .gltf (the
buffer, textures included, is a base64 data URI), so the JSON can be read in review.

Regenerate them (from the repository root) with:

    python3 scenes/test/make-test-scenes.py              # writes scenes/test/*.gltf
    python3 scenes/test/make-test-scenes.py --out DIR    # somewhere else (the reproducibility test)

Python 3 standard library only, deterministic: the same bytes on every run (no timestamps, no random
state). High-contrast checkers are everywhere on purpose: a camera that moves by a fraction of a
pixel then changes many pixels by a lot, so the golden tests can use tight thresholds.

Scenes (+Y up, meters; the "front" of every test wall faces +Z):
  course               checker ground, a ring of checker posts and four colored landmarks: the
                       motion cases (orientation modes, eases, knot times) fly inside the ring
  samplers             magnified and minified checkers: nearest / linear, repeat / clamp / mirror,
                       mipmapped and not
  texture_transform    KHR_texture_transform offset, rotation, scale and texCoord override
  normal_map           bump-grid normal map under a grazing light, with given and generated tangents
  normal_map-no-normal-texture   the same without the normalTexture (sensitivity variant)
  alpha_modes          OPAQUE with ignored alpha, MASK at two cutoffs, BLEND panes sorted by depth
  double_sided         single- and double-sided planes and an open shell seen from both sides
  vertex_colors        COLOR_0 as float RGB, float RGBA (blended), unsigned byte and short, times texture
  emissive             emissive factor, emissive texture, KHR_materials_emissive_strength, unlit
  materials            a large matte wall, metallic / roughness spheres, metallicRoughness and
                       occlusion textures
  materials-base-color-95        the same with the wall's base color 5% darker (sensitivity variant)
  light_point, light_spot, light_directional   one KHR_lights_punctual light each over the same set
  hierarchy            nested TRS and matrix nodes, instancing, negative scale (one and two axes)
  material_layers      KHR_materials_clearcoat (factor, roughness, texture), _specular (factor, color,
                       texture), _ior, _sheen and _iridescence on spheres beside core references, one sun
  material_layers-no-clearcoat   the same with the clearcoat extension removed (sensitivity variant)
  transmission         KHR_materials_transmission + _volume: smooth, rough and thin glass, tinted
                       attenuation through thickness, in front of a checker wall
  transmission-ignored the same without the transmission and volume extensions (sensitivity variant)
"""

import argparse
import base64
import json
import math
import os
import struct
import sys
import zlib

# ---------------------------------------------------------------------------------------------------
# Vectors and quaternions (tuples of floats).


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def mul(a, s):
    return tuple(x * s for x in a)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normalize(a):
    n = math.sqrt(dot(a, a))
    return tuple(x / n for x in a)


def quat_axis_angle(axis, degrees):
    """Unit quaternion [x, y, z, w] rotating by `degrees` about `axis` (right-handed)."""
    axis = normalize(axis)
    h = math.radians(degrees) / 2
    s = math.sin(h)
    return [r(axis[0] * s), r(axis[1] * s), r(axis[2] * s), r(math.cos(h))]


def quat_look(direction):
    """Quaternion turning the node's -Z (where lights shine) onto `direction`."""
    d = normalize(direction)
    f = (0.0, 0.0, -1.0)
    c = cross(f, d)
    q = (c[0], c[1], c[2], 1.0 + dot(f, d))
    n = math.sqrt(sum(v * v for v in q))
    return [r(v / n) for v in q]


def r(x):
    """Rounds to 6 decimals so the JSON stays short; -0.0 becomes 0.0."""
    v = round(x, 6)
    return 0.0 if v == 0 else v


# ---------------------------------------------------------------------------------------------------
# Textures: procedural, written as PNG with zlib ourselves.


def quantize(c):
    """[0, 1] float -> 8-bit value, rounding half up."""
    return 0 if c <= 0.0 else 255 if c >= 1.0 else int(c * 255.0 + 0.5)


def png_bytes(width, height, fn):
    """PNG (8-bit RGBA, filter 0) whose pixel (x, y), y down from the top row, is fn(x, y): 4 floats."""
    raw = bytearray()
    for y in range(height):
        raw.append(0)
        for x in range(width):
            raw.extend(quantize(c) for c in fn(x, y))

    def chunk(tag, data):
        body = tag + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(bytes(raw), 9)) +
            chunk(b"IEND", b""))


DARK = (0.08, 0.08, 0.08, 1.0)
LIGHT = (0.92, 0.92, 0.92, 1.0)


def checker(cells, cell_px, a=DARK, b=LIGHT):
    """fn for a cells x cells checker of cell_px pixels per cell, starting with `a` at the top left."""
    return lambda x, y: a if ((x // cell_px) + (y // cell_px)) % 2 == 0 else b


def marked_checker(x, y):
    """16 x 16 px, 4 x 4 cells, with a red top-left and a green top-right cell and a blue bottom row
    stripe: orientation, mirroring and clamping all show in it."""
    cx, cy = x // 4, y // 4
    if cy == 0 and cx == 0:
        return (0.9, 0.1, 0.1, 1.0)
    if cy == 0 and cx == 3:
        return (0.1, 0.8, 0.1, 1.0)
    if y == 15:
        return (0.1, 0.2, 0.9, 1.0)
    return DARK if (cx + cy) % 2 == 0 else LIGHT


def arrow(x, y):
    """32 x 32 px: an upward yellow arrow on a checker of 8 px cells; tells rotation from mirroring."""
    u, v = (x + 0.5) / 32.0, (y + 0.5) / 32.0  # v down
    head = v < 0.5 and abs(u - 0.5) < (v - 0.1) * 0.9 and v > 0.1
    shaft = 0.5 <= v < 0.9 and abs(u - 0.5) < 0.12
    if head or shaft:
        return (0.95, 0.8, 0.1, 1.0)
    return (0.15, 0.15, 0.3, 1.0) if ((x // 8) + (y // 8)) % 2 == 0 else (0.8, 0.8, 0.85, 1.0)


BUMP_PX = 16  # the bump map has 4 x 4 bumps of 16 px


def bump_height(fx, fy):
    """Height (px) of a grid of spherical caps of radius 7 px, one per 16 px cell."""
    dx = (fx % BUMP_PX) - BUMP_PX / 2
    dy = (fy % BUMP_PX) - BUMP_PX / 2
    d2 = dx * dx + dy * dy
    return math.sqrt(49.0 - d2) if d2 < 49.0 else 0.0


def bump_normal(x, y):
    # Tangent space: +X along +u, +Y toward decreasing v (image up), +Z out of the surface.
    cx, cy = x + 0.5, y + 0.5
    dhdx = (bump_height(cx + 0.5, cy) - bump_height(cx - 0.5, cy))
    dhdy_down = (bump_height(cx, cy + 0.5) - bump_height(cx, cy - 0.5))
    n = normalize((-dhdx, dhdy_down, 1.0))
    return (0.5 * n[0] + 0.5, 0.5 * n[1] + 0.5, 0.5 * n[2] + 0.5, 1.0)


def ring_alpha(x, y):
    """32 x 32 px checker whose alpha falls off in rings: 1, 0.6, 0.35, 0.1 from the center out."""
    d = math.hypot(x + 0.5 - 16, y + 0.5 - 16)
    alpha = 1.0 if d < 6 else 0.6 if d < 10 else 0.35 if d < 13 else 0.1
    c = (0.9, 0.5, 0.1) if ((x // 8) + (y // 8)) % 2 == 0 else (0.2, 0.3, 0.8)
    return (c[0], c[1], c[2], alpha)


def metal_rough(x, y):
    """16 x 16 px: metallic (B) in the left half, roughness (G) rising from 0.1 (top) to 1 (bottom)."""
    metallic = 1.0 if x < 8 else 0.0
    rough = 0.1 + 0.9 * (y // 4) / 3.0
    return (0.0, rough, metallic, 1.0)


def occlusion(x, y):
    """16 x 16 px: R = occlusion, dark grooves every 4 px."""
    return (0.15, 1.0, 1.0, 1.0) if x % 4 == 0 or y % 4 == 0 else (1.0, 1.0, 1.0, 1.0)


# ---------------------------------------------------------------------------------------------------
# Geometry: dicts of attribute lists and an index list, counter-clockwise front faces.


def quad(center, right, up, width, height, uv_scale=(1.0, 1.0), uv_offset=(0.0, 0.0), tangents=False):
    """A rectangle facing right x up; UV (0, 0) at its top-left corner (glTF's v points down)."""
    hw, hh = mul(right, width / 2), mul(up, height / 2)
    normal = normalize(cross(right, up))
    corners = [sub(sub(center, hw), hh), sub(add(center, hw), hh), add(add(center, hw), hh), add(sub(center, hw), hh)]
    su, sv = uv_scale
    ou, ov = uv_offset
    uvs = [(ou, ov + sv), (ou + su, ov + sv), (ou + su, ov), (ou, ov)]
    mesh = {"POSITION": corners, "NORMAL": [normal] * 4, "TEXCOORD_0": uvs, "indices": [0, 1, 2, 0, 2, 3]}
    if tangents:
        t = normalize(right)
        mesh["TANGENT"] = [(t[0], t[1], t[2], 1.0)] * 4
    return mesh


def merge(*meshes):
    out = {}
    for m in meshes:
        base = len(out.get("POSITION", []))
        for key, values in m.items():
            if key == "indices":
                out.setdefault(key, []).extend(i + base for i in values)
            else:
                out.setdefault(key, []).extend(values)
    return out


def box(center, size, uv_per_meter=None):
    """Axis-aligned box with outward faces; UVs span each face once, or uv_per_meter repeats."""
    c, (sx, sy, sz) = center, size
    X, Y, Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)

    def face(offset, right, up, w, h):
        uv = (1.0, 1.0) if uv_per_meter is None else (w * uv_per_meter, h * uv_per_meter)
        return quad(add(c, offset), right, up, w, h, uv)

    return merge(
        face((0, 0, sz / 2), X, Y, sx, sy), face((0, 0, -sz / 2), mul(X, -1), Y, sx, sy),
        face((sx / 2, 0, 0), mul(Z, -1), Y, sz, sy), face((-sx / 2, 0, 0), Z, Y, sz, sy),
        face((0, sy / 2, 0), X, mul(Z, -1), sx, sz), face((0, -sy / 2, 0), X, Z, sx, sz))


def sphere(center, radius, rings=16, segments=24):
    positions, normals, uvs, indices = [], [], [], []
    for i in range(rings + 1):
        theta = math.pi * i / rings
        for j in range(segments + 1):
            phi = 2 * math.pi * j / segments
            n = (math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi))
            positions.append(add(center, mul(n, radius)))
            normals.append(n)
            uvs.append((j / segments, i / rings))
    for i in range(rings):
        for j in range(segments):
            a, b = i * (segments + 1) + j, (i + 1) * (segments + 1) + j
            indices += [a, b, b + 1, a, b + 1, a + 1]
    return {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs, "indices": indices}


def half_cylinder(center, radius, height, segments=16):
    """An open half shell (the back half of a cylinder about +Y), normals facing the inside (+Z side)."""
    positions, normals, uvs, indices = [], [], [], []
    for j in range(segments + 1):
        a = math.pi * j / segments  # from +X round the back (-Z) to -X
        d = (math.cos(a), 0.0, -math.sin(a))
        for k, y in enumerate((height, 0.0)):
            positions.append(add(center, (d[0] * radius, y, d[2] * radius)))
            normals.append(mul(d, -1.0))
            uvs.append((4.0 * j / segments, 2.0 * k))
    for j in range(segments):
        t0, b0, t1, b1 = 2 * j, 2 * j + 1, 2 * j + 2, 2 * j + 3
        indices += [b0, t1, t0, b0, b1, t1]
    return {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs, "indices": indices}


def staircase(steps=3, width=0.6, step=0.3):
    """An L-shaped stair of `steps` boxes rising toward +X: asymmetric, so a mirror image shows."""
    return merge(*[box((step * i + step / 2, step * (i + 1) / 2, 0.0), (step, step * (i + 1), width), 2.0)
                   for i in range(steps)])


# ---------------------------------------------------------------------------------------------------
# glTF builder: one buffer, written as a data URI.


class Gltf:
    def __init__(self, name):
        self.doc = {"asset": {"version": "2.0", "generator": "flythrough scenes/test/make-test-scenes.py"},
                    "scene": 0, "scenes": [{"name": name, "nodes": []}], "nodes": [], "meshes": [],
                    "materials": [], "accessors": [], "bufferViews": [], "buffers": []}
        self.bin = bytearray()
        self.used = set()

    def _view(self, data, target=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target:
            view["target"] = target
        self.bin.extend(data)
        self.doc["bufferViews"].append(view)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, values, kind, component="f32", normalized=False, target=34962, bounds=False):
        comps = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[kind]
        code, fmt, scale = {"f32": (5126, "f", None), "u8": (5121, "B", 255), "u16": (5123, "H", 65535),
                            "u32": (5125, "I", None)}[component]
        flat = [v for value in values for v in (value if comps > 1 else (value,))]
        if normalized:
            flat = [int(round(max(0.0, min(1.0, v)) * scale)) for v in flat]
        stride_pad = (4 - (comps * struct.calcsize(fmt)) % 4) % 4 if target == 34962 and fmt in "BH" else 0
        data = bytearray()
        for i in range(len(values)):
            data += struct.pack("<%d%s" % (comps, fmt), *flat[i * comps:(i + 1) * comps])
            data += b"\0" * stride_pad
        view = self._view(bytes(data), target)
        if stride_pad:
            self.doc["bufferViews"][view]["byteStride"] = comps * struct.calcsize(fmt) + stride_pad
        acc = {"bufferView": view, "componentType": code, "count": len(values), "type": kind}
        if normalized:
            acc["normalized"] = True
        if bounds:
            acc["min"] = [r(min(v[k] for v in values)) for k in range(comps)]
            acc["max"] = [r(max(v[k] for v in values)) for k in range(comps)]
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def time_accessor(self, times):
        """An animation sampler's input: float key times with the min and max glTF requires."""
        index = self.accessor(times, "SCALAR", target=None)
        self.doc["accessors"][index].update(min=[r(min(times))], max=[r(max(times))])
        return index

    def mesh(self, name, geometry, material, colors=None):
        """colors: (values, component, normalized) for COLOR_0."""
        attrs = {"POSITION": self.accessor(geometry["POSITION"], "VEC3", bounds=True),
                 "NORMAL": self.accessor(geometry["NORMAL"], "VEC3")}
        # UV sets only where the material samples them (the validator flags unused ones).
        sets = texcoord_sets(self.doc["materials"][material])
        for i in sorted(sets):
            attrs["TEXCOORD_%d" % i] = self.accessor(geometry["TEXCOORD_%d" % i], "VEC2")
        if "TANGENT" in geometry and sets:
            attrs["TANGENT"] = self.accessor(geometry["TANGENT"], "VEC4")
        if colors is not None:
            values, component, normalized = colors
            attrs["COLOR_0"] = self.accessor(values, "VEC%d" % len(values[0]), component, normalized)
        indices = self.accessor(geometry["indices"], "SCALAR", "u16" if len(geometry["POSITION"]) < 65536 else "u32",
                                target=34963)
        self.doc["meshes"].append({"name": name, "primitives": [
            {"attributes": attrs, "indices": indices, "material": material}]})
        return len(self.doc["meshes"]) - 1

    def texture(self, name, width, height, fn, sampler=None):
        """sampler: dict of magFilter, minFilter, wrapS, wrapT (glTF enums); None = all defaults."""
        view = self._view(png_bytes(width, height, fn))
        self.doc.setdefault("images", []).append({"name": name, "bufferView": view, "mimeType": "image/png"})
        samplers = self.doc.setdefault("samplers", [])
        sampler = sampler or {}
        if sampler not in samplers:
            samplers.append(sampler)
        self.doc.setdefault("textures", []).append(
            {"name": name, "source": len(self.doc["images"]) - 1, "sampler": samplers.index(sampler)})
        return len(self.doc["textures"]) - 1

    def material(self, name, **fields):
        m = {"name": name}
        pbr = {}
        for key in ("baseColorFactor", "baseColorTexture", "metallicFactor", "roughnessFactor",
                    "metallicRoughnessTexture"):
            if key in fields:
                pbr[key] = fields.pop(key)
        if pbr:
            m["pbrMetallicRoughness"] = pbr
        m.update(fields)
        for ext in m.get("extensions", {}):
            self.used.add(ext)
        for slot in list(pbr.values()) + list(m.values()):
            if isinstance(slot, dict):
                self.used.update(slot.get("extensions", {}))
        self.doc["materials"].append(m)
        return len(self.doc["materials"]) - 1

    def node(self, name=None, mesh=None, children=None, root=True, **fields):
        n = {}
        if name:
            n["name"] = name
        if mesh is not None:
            n["mesh"] = mesh
        if children:
            n["children"] = children
        n.update(fields)
        self.doc["nodes"].append(n)
        index = len(self.doc["nodes"]) - 1
        if root:
            self.doc["scenes"][0]["nodes"].append(index)
        return index

    def light(self, name, light, **node_fields):
        lights = self.doc.setdefault("extensions", {}).setdefault("KHR_lights_punctual", {}).setdefault("lights", [])
        lights.append(dict(name=name, **light))
        self.used.add("KHR_lights_punctual")
        return self.node(name, extensions={"KHR_lights_punctual": {"light": len(lights) - 1}}, **node_fields)

    def write(self, path):
        doc = dict(self.doc)
        if self.used:
            doc["extensionsUsed"] = sorted(self.used)
        doc["buffers"] = [{"byteLength": len(self.bin),
                           "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.bin)).decode()}]
        for key in [k for k, v in doc.items() if v == []]:
            del doc[key]
        text = json.dumps(doc, indent=1, sort_keys=False) + "\n"
        tmp = path + ".tmp"
        with open(tmp, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.replace(tmp, path)


def texcoord_sets(material):
    """The TEXCOORD sets a material's textures read (texCoord, after KHR_texture_transform's override)."""
    sets = set()

    def visit(value):
        if isinstance(value, dict):
            if "index" in value:
                transform = value.get("extensions", {}).get("KHR_texture_transform", {})
                sets.add(value.get("texCoord", 0))
                sets.add(transform.get("texCoord", 0))
            for v in value.values():
                visit(v)

    visit(material)
    return set(range(max(sets) + 1)) if sets else sets  # glTF wants the sets numbered from 0 without gaps


# glTF sampler enums
NEAREST, LINEAR = 9728, 9729
LINEAR_MIPMAP_LINEAR, NEAREST_MIPMAP_NEAREST = 9987, 9984
REPEAT, CLAMP, MIRROR = 10497, 33071, 33648
X, Y, Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)
NEG_Z = (0.0, 0.0, -1.0)


def ground(g, size=24.0, cells_per_meter=2.0, name="ground"):
    """A checker ground plane at y = 0, mipmapped and repeating."""
    tex = g.texture("ground checker", 16, 16, checker(2, 8, (0.25, 0.25, 0.28, 1), (0.75, 0.72, 0.65, 1)),
                    {"magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR, "wrapS": REPEAT, "wrapT": REPEAT})
    mat = g.material(name, baseColorTexture={"index": tex}, metallicFactor=0.0, roughnessFactor=0.9)
    reps = size * cells_per_meter / 2
    return g.node(name, g.mesh(name, quad((0, 0, 0), X, NEG_Z, size, size, (reps, reps)), mat))


# ---------------------------------------------------------------------------------------------------
# The scenes.


def scene_course():
    g = Gltf("course")
    ground(g)
    tex = g.texture("post checker", 16, 16, checker(4, 4),
                    {"magFilter": NEAREST, "minFilter": LINEAR_MIPMAP_LINEAR})
    post = g.mesh("post", box((0, 1.25, 0), (0.5, 2.5, 0.5), 2.0),
                  g.material("post", baseColorTexture={"index": tex}, metallicFactor=0.0, roughnessFactor=0.7))
    for i in range(12):
        a = 2 * math.pi * i / 12
        g.node("post %d" % i, post, translation=[r(7 * math.sin(a)), 0.0, r(7 * math.cos(a))])
    # Landmarks: red +X, green -Z, blue +Z, yellow -X; a white block in the middle.
    for name, color, pos in (("red", (0.8, 0.1, 0.1, 1), (4.5, 0, 0)), ("green", (0.1, 0.7, 0.1, 1), (0, 0, -4.5)),
                             ("blue", (0.1, 0.2, 0.8, 1), (0, 0, 4.5)), ("yellow", (0.8, 0.7, 0.1, 1), (-4.5, 0, 0))):
        mat = g.material(name, baseColorFactor=list(color), metallicFactor=0.0, roughnessFactor=0.5)
        g.node(name, g.mesh(name, box((0, 0.4, 0), (0.8, 0.8, 0.8)), mat), translation=list(pos))
    centre = g.material("centre", baseColorTexture={"index": tex}, metallicFactor=0.0, roughnessFactor=0.6)
    g.node("centre", g.mesh("centre", box((0, 0.6, 0), (1.2, 1.2, 1.2), 3.0), centre))
    return g


def scene_samplers():
    g = Gltf("samplers")
    ground(g)
    small = checker(4, 4, (0.1, 0.1, 0.5, 1), (0.95, 0.9, 0.5, 1))  # 16 px, 4 x 4 cells
    wall = [
        ("nearest", {"magFilter": NEAREST, "minFilter": NEAREST}, (1, 1), (0, 0), small),
        ("linear", {"magFilter": LINEAR, "minFilter": LINEAR}, (1, 1), (0, 0), small),
        ("repeat", {"magFilter": NEAREST, "wrapS": REPEAT, "wrapT": REPEAT}, (2.5, 2.5), (-0.25, -0.25), marked_checker),
        ("clamp", {"magFilter": NEAREST, "wrapS": CLAMP, "wrapT": CLAMP}, (2.0, 2.0), (-0.5, -0.5), marked_checker),
        ("mirror", {"magFilter": NEAREST, "wrapS": MIRROR, "wrapT": MIRROR}, (2.5, 2.5), (0, 0), marked_checker),
        ("clamp s repeat t", {"magFilter": NEAREST, "wrapS": CLAMP, "wrapT": REPEAT}, (2.0, 2.0), (-0.5, 0), marked_checker),
    ]
    for i, (name, sampler, scale, offset, fn) in enumerate(wall):
        tex = g.texture(name, 16, 16, fn, sampler)
        mat = g.material(name, baseColorTexture={"index": tex}, metallicFactor=0.0, roughnessFactor=0.8)
        x, y = -2.2 + 2.2 * (i % 3), 2.9 - 1.6 * (i // 3)
        g.node(name, g.mesh(name, quad((x, y, 0), X, Y, 1.4, 1.4, scale, offset), mat))
    # Two strips on the ground receding from the camera: the same fine checker, mipmapped and not.
    fine = checker(8, 2)
    for name, sampler, x in (("mipmapped", {"magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR}, -1.0),
                             ("no mipmaps", {"magFilter": LINEAR, "minFilter": NEAREST}, 1.0)):
        tex = g.texture(name, 16, 16, fine, sampler)
        mat = g.material(name, baseColorTexture={"index": tex}, metallicFactor=0.0, roughnessFactor=0.8)
        g.node(name, g.mesh(name, quad((x, 0.01, 3.0), X, NEG_Z, 1.6, 8.0, (2, 10)), mat))
    return g


def scene_texture_transform():
    g = Gltf("texture_transform")
    ground(g)
    tex = g.texture("arrow", 32, 32, arrow, {"magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR})
    cases = [
        ("none", None),
        ("offset 0.25, 0.5", {"offset": [0.25, 0.5]}),
        ("rotation 30 deg", {"rotation": r(math.radians(30))}),
        ("scale 2, 1.5", {"scale": [2.0, 1.5]}),
        ("all three", {"offset": [0.5, 0.0], "rotation": r(math.radians(-45)), "scale": [1.5, 1.5]}),
        ("texCoord 1, rotation 90 deg", {"texCoord": 1, "rotation": r(math.radians(90))}),
    ]
    for i, (name, transform) in enumerate(cases):
        info = {"index": tex}
        if transform:
            info["extensions"] = {"KHR_texture_transform": transform}
        mat = g.material(name, baseColorTexture=info, metallicFactor=0.0, roughnessFactor=0.8)
        x, y = -2.2 + 2.2 * (i % 3), 2.9 - 1.6 * (i // 3)
        geometry = quad((x, y, 0), X, Y, 1.4, 1.4)
        # TEXCOORD_1 is the first set mirrored left-right: only a texCoord override shows it.
        geometry["TEXCOORD_1"] = [(1.0 - u, v) for u, v in geometry["TEXCOORD_0"]]
        g.node(name, g.mesh(name, geometry, mat))
    return g


def scene_normal_map(with_normal_texture=True):
    g = Gltf("normal_map" if with_normal_texture else "normal_map without normalTexture")
    ground(g)
    if with_normal_texture:
        normal = g.texture("bumps", 64, 64, bump_normal, {"magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR})
    panels = [("given tangents, scale 1", True, 1.0, (-1.6, 1.6, 0)),
              ("generated tangents, scale 1", False, 1.0, (1.6, 1.6, 0)),
              ("generated tangents, scale 0.4", False, 0.4, (0.0, 0.01, 2.0))]
    for name, given, scale, center in panels:
        fields = dict(baseColorFactor=[0.75, 0.75, 0.75, 1.0], metallicFactor=0.0, roughnessFactor=0.45)
        if with_normal_texture:
            fields["normalTexture"] = {"index": normal, "scale": scale}
        mat = g.material(name, **fields)
        if center[1] < 0.5:  # on the ground
            geometry = quad(center, X, NEG_Z, 3.0, 2.0, (3, 2), tangents=given)
        else:
            geometry = quad(center, X, Y, 2.8, 2.8, (3, 3), tangents=given)
        g.node(name, g.mesh(name, geometry, mat))
    # A low sun from the upper left so each bump has a lit and a dark side.
    g.light("grazing sun", {"type": "directional", "color": [1.0, 0.97, 0.9], "intensity": 4.0},
            rotation=quat_look((0.8, -0.35, -0.5)))
    return g


def scene_alpha_modes():
    g = Gltf("alpha_modes")
    ground(g)
    back = g.texture("backdrop", 16, 16, checker(4, 4), {"magFilter": NEAREST, "minFilter": LINEAR_MIPMAP_LINEAR})
    g.node("backdrop", g.mesh("backdrop", quad((0, 2.0, -1.0), X, Y, 8.0, 4.0, (4, 2)),
                              g.material("backdrop", baseColorTexture={"index": back}, metallicFactor=0.0)))
    rings = g.texture("alpha rings", 32, 32, ring_alpha, {"magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR})
    panels = [("opaque ignores alpha", {}, (-2.4, 2.6)),
              ("mask cutoff 0.5", {"alphaMode": "MASK"}, (0.0, 2.6)),
              ("mask cutoff 0.2", {"alphaMode": "MASK", "alphaCutoff": 0.2}, (2.4, 2.6)),
              ("blend texture alpha", {"alphaMode": "BLEND"}, (-2.4, 0.9))]
    for name, fields, (x, y) in panels:
        mat = g.material(name, baseColorTexture={"index": rings}, metallicFactor=0.0, roughnessFactor=0.8, **fields)
        g.node(name, g.mesh(name, quad((x, y, 0), X, Y, 1.5, 1.5), mat))
    # Three overlapping panes at different depths: back-to-front sorting decides the colors.
    for name, color, (x, z) in (("blend red far", (0.9, 0.1, 0.1, 0.5), (0.4, -0.4)),
                                ("blend green middle", (0.1, 0.8, 0.1, 0.5), (1.0, 0.0)),
                                ("blend blue near", (0.1, 0.2, 0.9, 0.5), (1.6, 0.4))):
        mat = g.material(name, baseColorFactor=list(color), metallicFactor=0.0, roughnessFactor=0.8,
                         alphaMode="BLEND")
        g.node(name, g.mesh(name, quad((x, 0.9, z), X, Y, 1.2, 1.2), mat))
    return g


def scene_double_sided():
    g = Gltf("double_sided")
    ground(g)
    tex = g.texture("arrow", 32, 32, arrow, {"magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR})
    for name, double, x in (("single-sided", False, -1.3), ("double-sided", True, 1.3)):
        mat = g.material(name, baseColorTexture={"index": tex}, metallicFactor=0.0, roughnessFactor=0.6,
                         doubleSided=double)
        g.node(name, g.mesh(name, quad((x, 1.2, 0), X, Y, 2.0, 2.0), mat))
    shell_tex = g.texture("shell checker", 16, 16, checker(4, 4, (0.5, 0.1, 0.1, 1), (0.95, 0.85, 0.8, 1)),
                          {"magFilter": NEAREST, "minFilter": LINEAR_MIPMAP_LINEAR})
    shell = g.material("double-sided shell", baseColorTexture={"index": shell_tex}, metallicFactor=0.0,
                       roughnessFactor=0.6, doubleSided=True)
    g.node("shell", g.mesh("shell", half_cylinder((3.0, 0, -1.5), 1.0, 1.4), shell))
    return g


def scene_vertex_colors():
    g = Gltf("vertex_colors")
    ground(g)
    corner4 = [(0.9, 0.1, 0.1), (0.1, 0.9, 0.1), (0.1, 0.1, 0.9), (0.95, 0.95, 0.1)]
    tex = g.texture("checker", 16, 16, checker(4, 4, (0.4, 0.4, 0.4, 1), (1, 1, 1, 1)),
                    {"magFilter": NEAREST, "minFilter": LINEAR_MIPMAP_LINEAR})
    plain = g.material("white", metallicFactor=0.0, roughnessFactor=0.8)
    textured = g.material("checker times colors", baseColorTexture={"index": tex},
                          baseColorFactor=[1.0, 0.9, 0.8, 1.0], metallicFactor=0.0, roughnessFactor=0.8)
    blend = g.material("blended colors", metallicFactor=0.0, roughnessFactor=0.8, alphaMode="BLEND")
    panels = [("float rgb", plain, (corner4, "f32", False), (-2.4, 2.6)),
              ("unsigned byte rgba", plain, ([c + (1.0,) for c in corner4], "u8", True), (0.0, 2.6)),
              ("unsigned short rgb", plain, (corner4, "u16", True), (2.4, 2.6)),
              ("float rgb times texture", textured, (corner4, "f32", False), (-1.2, 0.9)),
              ("float rgba blended", blend, ([c + (a,) for c, a in zip(corner4, (1.0, 0.2, 0.2, 1.0))], "f32", False),
               (1.2, 0.9))]
    for name, mat, colors, (x, y) in panels:
        g.node(name, g.mesh(name, quad((x, y, 0), X, Y, 1.6, 1.6), mat, colors))
    return g


def scene_emissive():
    g = Gltf("emissive")
    ground(g)
    tex = g.texture("emissive checker", 16, 16, checker(4, 4, (0.0, 0.0, 0.0, 1), (1.0, 1.0, 1.0, 1)),
                    {"magFilter": NEAREST, "minFilter": LINEAR_MIPMAP_LINEAR})
    black = dict(baseColorFactor=[0.02, 0.02, 0.02, 1.0], metallicFactor=0.0, roughnessFactor=0.9)
    panels = [
        ("emissive factor", dict(black, emissiveFactor=[1.0, 0.45, 0.1]), (-2.4, 2.6)),
        ("emissive texture", dict(black, emissiveFactor=[0.2, 0.9, 1.0], emissiveTexture={"index": tex}), (0.0, 2.6)),
        ("emissive strength 4", dict(black, emissiveFactor=[0.1, 0.1, 0.25],
                                     extensions={"KHR_materials_emissive_strength": {"emissiveStrength": 4.0}}),
         (2.4, 2.6)),
        ("unlit", dict(baseColorFactor=[0.9, 0.3, 0.6, 1.0], baseColorTexture={"index": tex},
                       extensions={"KHR_materials_unlit": {}}), (-1.2, 0.9)),
        ("not emissive", dict(baseColorFactor=[0.9, 0.3, 0.6, 1.0], baseColorTexture={"index": tex},
                              metallicFactor=0.0, roughnessFactor=0.9), (1.2, 0.9)),
    ]
    for name, fields, (x, y) in panels:
        g.node(name, g.mesh(name, quad((x, y, 0), X, Y, 1.6, 1.6), g.material(name, **fields)))
    return g


def scene_materials(wall_scale=1.0):
    g = Gltf("materials" if wall_scale == 1.0 else "materials, wall base color x %g" % wall_scale)
    ground(g)
    wall_color = [r(c * wall_scale) for c in (0.8, 0.45, 0.25)] + [1.0]
    wall = g.material("matte wall", baseColorFactor=wall_color, metallicFactor=0.0, roughnessFactor=1.0)
    g.node("wall", g.mesh("wall", quad((0, 2.0, -1.0), X, Y, 9.0, 4.0), wall))
    ball = sphere((0, 0, 0), 0.45)
    for i, (metal, rough) in enumerate(((0.0, 0.2), (0.0, 0.7), (1.0, 0.2), (1.0, 0.6))):
        mat = g.material("metallic %g roughness %g" % (metal, rough), baseColorFactor=[0.9, 0.85, 0.8, 1.0],
                         metallicFactor=metal, roughnessFactor=rough)
        g.node("sphere %d" % i, g.mesh("sphere %d" % i, ball, mat), translation=[r(-2.4 + 1.6 * i), 0.45, 0.6])
    mr = g.texture("metal rough", 16, 16, metal_rough, {"magFilter": NEAREST, "minFilter": LINEAR_MIPMAP_LINEAR})
    ao = g.texture("occlusion", 16, 16, occlusion, {"magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR})
    textured = g.material("metallicRoughness and occlusion textures", baseColorFactor=[0.95, 0.9, 0.85, 1.0],
                          metallicRoughnessTexture={"index": mr}, occlusionTexture={"index": ao, "strength": 1.0})
    g.node("textured block", g.mesh("textured block", box((0, 0, 0), (1.6, 1.2, 0.4)), textured),
           translation=[0.0, 2.4, -0.7])
    return g


def lit_set(g):
    """What the light scenes share: grey ground (no key light of its own), white blocks and spheres."""
    grey = g.material("grey ground", baseColorFactor=[0.6, 0.6, 0.6, 1.0], metallicFactor=0.0, roughnessFactor=0.8)
    g.node("ground", g.mesh("ground", quad((0, 0, 0), X, NEG_Z, 16.0, 16.0, (8, 8)), grey))
    white = g.material("white", baseColorFactor=[0.85, 0.85, 0.85, 1.0], metallicFactor=0.0, roughnessFactor=0.6)
    metal = g.material("polished metal", baseColorFactor=[0.95, 0.93, 0.88, 1.0], metallicFactor=1.0,
                       roughnessFactor=0.25)
    ball = sphere((0, 0, 0), 0.5)
    g.node("white ball", g.mesh("white ball", ball, white), translation=[-1.5, 0.5, 0.0])
    g.node("metal ball", g.mesh("metal ball", ball, metal), translation=[1.5, 0.5, 0.0])
    g.node("block", g.mesh("block", box((0, 0.6, 0), (0.8, 1.2, 0.8)), white), translation=[0.0, 0.0, -1.5])
    back = g.texture("wall checker", 16, 16, checker(4, 4, (0.3, 0.3, 0.3, 1), (0.9, 0.9, 0.9, 1)),
                     {"magFilter": NEAREST, "minFilter": LINEAR_MIPMAP_LINEAR})
    g.node("wall", g.mesh("wall", quad((0, 2.0, -3.0), X, Y, 10.0, 4.0, (5, 2)),
                          g.material("wall", baseColorTexture={"index": back}, metallicFactor=0.0)))


def scene_light(kind):
    g = Gltf("light_" + kind)
    lit_set(g)
    if kind == "point":
        # Warm bulb in front of the balls; range 6 m: the far wall corners fall off to nothing.
        g.light("bulb", {"type": "point", "color": [1.0, 0.8, 0.55], "intensity": 12.0, "range": 6.0},
                translation=[0.0, 1.6, 1.2])
    elif kind == "spot":
        # A spot from above and in front: a sharp-edged pool (inner 20, outer 28 degrees).
        g.light("spot", {"type": "spot", "color": [0.8, 0.9, 1.0], "intensity": 60.0,
                         "spot": {"innerConeAngle": r(math.radians(20)), "outerConeAngle": r(math.radians(28))}},
                translation=[0.5, 4.0, 2.0], rotation=quat_look((-0.15, -1.0, -0.55)))
    else:
        # A low yellow-white sun from the right: long shading gradients, lit right sides.
        g.light("sun", {"type": "directional", "color": [1.0, 0.9, 0.7], "intensity": 3.5},
                rotation=quat_look((-0.7, -0.45, -0.55)))
    return g


def scene_hierarchy():
    g = Gltf("hierarchy")
    ground(g)
    tex = g.texture("arrow", 32, 32, arrow, {"magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR})
    mat = g.material("arrow", baseColorTexture={"index": tex}, metallicFactor=0.0, roughnessFactor=0.6)
    cube = g.mesh("cube", box((0, 0, 0), (0.6, 0.6, 0.6)), mat)
    stair_tex = g.texture("stair checker", 16, 16, checker(4, 4, (0.2, 0.3, 0.6, 1), (0.95, 0.9, 0.8, 1)),
                          {"magFilter": NEAREST, "minFilter": LINEAR_MIPMAP_LINEAR})
    stairs = g.mesh("stairs", staircase(), g.material("stairs", baseColorTexture={"index": stair_tex},
                                                     metallicFactor=0.0, roughnessFactor=0.7))
    # A chain of three levels: each child turns 25 degrees more and is scaled 0.8 from its parent.
    leaf = g.node("level 3", cube, root=False, translation=[0.9, 0.0, 0.0], rotation=quat_axis_angle(Y, 25),
                  scale=[0.8, 0.8, 0.8])
    middle = g.node("level 2", cube, [leaf], root=False, translation=[0.9, 0.0, 0.0],
                    rotation=quat_axis_angle(Y, 25), scale=[0.8, 0.8, 0.8])
    g.node("level 1", cube, [middle], translation=[-3.0, 0.5, 0.0], rotation=quat_axis_angle(Z, 10))
    # The same cube by a matrix: scale (1, 2, 1) then 30 degrees about X, then a translation.
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    g.node("matrix", cube, matrix=[1, 0, 0, 0, 0, r(2 * c), r(2 * s), 0, 0, r(-s), r(c), 0, 0.5, 1.2, -1.0, 1])
    # Stairs: as authored, mirrored in X by the node, and mirrored by a parent (the child inherits
    # the flipped winding), and mirrored in two axes (a rotation: no flip).
    g.node("stairs", stairs, translation=[1.2, 0.0, 0.8])
    g.node("stairs mirrored x", stairs, translation=[1.0, 0.0, 0.8], scale=[-1.0, 1.0, 1.0])
    child = g.node("stairs under mirrored parent", stairs, root=False, translation=[0.0, 0.0, 0.0])
    g.node("mirroring parent", children=[child], translation=[3.2, 0.0, -1.2], scale=[1.0, 1.0, -1.0])
    g.node("stairs mirrored x and z", stairs, translation=[-1.0, 0.0, -1.0], scale=[-1.0, 1.0, -1.0])
    g.light("sun", {"type": "directional", "color": [1.0, 0.95, 0.9], "intensity": 3.0},
            rotation=quat_look((0.45, -0.8, -0.4)))
    return g


def scene_animated(rotation_time_scale=1.0):
    """Rigid node animation: a cube turning about Y (LINEAR rotation, slerp) carrying a child cube
    (the hierarchy follows), a cube that jumps (STEP translation) and one that swells (CUBICSPLINE
    scale), over 4 s. rotation_time_scale stretches the turn's key times (1.05: 5% slower)."""
    g = Gltf("animated")
    ground(g)
    tex = g.texture("arrow", 32, 32, arrow, {"magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR})
    mat = g.material("arrow", baseColorTexture={"index": tex}, metallicFactor=0.0, roughnessFactor=0.6)
    red = g.material("red", baseColorFactor=[0.8, 0.15, 0.1, 1.0], metallicFactor=0.0, roughnessFactor=0.5)
    cube = g.mesh("cube", box((0, 0, 0), (0.6, 0.6, 0.6)), mat)
    small = g.mesh("small cube", box((0, 0, 0), (0.3, 0.3, 0.3)), red)
    child = g.node("carried", small, root=False, translation=[0.9, 0.0, 0.0])
    spinner = g.node("spinner", cube, [child], translation=[-1.2, 0.5, 0.0])
    stepper = g.node("stepper", cube, translation=[1.0, 0.5, -0.8])
    pulser = g.node("pulser", cube, translation=[1.4, 0.5, 1.0])
    g.light("sun", {"type": "directional", "color": [1.0, 0.95, 0.9], "intensity": 3.0},
            rotation=quat_look((0.45, -0.8, -0.4)))
    times = [0.0, 1.0, 2.0, 3.0, 4.0]

    def sampler(input_times, values, kind, interpolation):
        return {"input": g.time_accessor(input_times),
                "output": g.accessor(values, kind, target=None), "interpolation": interpolation}

    turns = [quat_axis_angle(Y, 90 * k) for k in range(5)]
    steps = [[1.0 + 0.4 * k, 0.5, -0.8] for k in range(5)]
    # CUBICSPLINE (in-tangent, value, out-tangent) per key: scale 1 -> 1.6 -> 1 -> 1.6 -> 1.
    swell = []
    for k in range(5):
        v = 1.0 if k % 2 == 0 else 1.6
        swell += [[0.0, 0.0, 0.0], [v, v, v], [0.0, 0.0, 0.0]]
    g.doc["animations"] = [{"name": "move", "samplers": [
        sampler([t * rotation_time_scale for t in times], turns, "VEC4", "LINEAR"),
        sampler(times, steps, "VEC3", "STEP"),
        sampler(times, swell, "VEC3", "CUBICSPLINE")], "channels": [
        {"sampler": 0, "target": {"node": spinner, "path": "rotation"}},
        {"sampler": 1, "target": {"node": stepper, "path": "translation"}},
        {"sampler": 2, "target": {"node": pulser, "path": "scale"}}]}]
    return g


def stripes(x, y):
    """Vertical stripes, white and black: a clearcoat / specular mask (R and A channels alike)."""
    v = 1.0 if (x // 4) % 2 == 0 else 0.0
    return (v, v, v, v)


def shared_mesh(g, cache, name, geometry, material):
    """A mesh of `geometry` for `material`, reusing the accessors of an earlier one with the same UV sets."""
    key = tuple(sorted(texcoord_sets(g.doc["materials"][material])))
    if key not in cache:
        cache[key] = g.mesh(name, geometry, material)
        return cache[key]
    primitive = dict(g.doc["meshes"][cache[key]]["primitives"][0], material=material)
    g.doc["meshes"].append({"name": name, "primitives": [primitive]})
    return len(g.doc["meshes"]) - 1


def scene_material_layers(clearcoat=True):
    g = Gltf("material_layers" if clearcoat else "material_layers without clearcoat")
    ground(g)
    wall = g.material("matte wall", baseColorFactor=[0.35, 0.4, 0.45, 1.0], metallicFactor=0.0, roughnessFactor=1.0)
    g.node("wall", g.mesh("wall", quad((0, 2.0, -1.4), X, Y, 14.0, 4.0), wall))
    mask = g.texture("stripes", 16, 16, stripes, {"magFilter": NEAREST, "minFilter": LINEAR_MIPMAP_LINEAR})
    tint = g.texture("specular tint", 16, 16, checker(2, 8, (1.0, 0.3, 0.2, 1), (0.2, 0.5, 1.0, 1)),
                     {"magFilter": NEAREST, "minFilter": LINEAR_MIPMAP_LINEAR})
    red = dict(baseColorFactor=[0.7, 0.08, 0.05, 1.0], metallicFactor=0.0, roughnessFactor=0.8)
    coat = {"clearcoatFactor": 1.0, "clearcoatRoughnessFactor": 0.05}
    coat_striped = {"clearcoatFactor": 1.0, "clearcoatTexture": {"index": mask}, "clearcoatRoughnessFactor": 0.3}
    blue = dict(baseColorFactor=[0.05, 0.08, 0.3, 1.0], metallicFactor=0.0, roughnessFactor=0.9)
    rows = [
        # Back row (z -0.5): the base red, coated smooth, coated in stripes, a coated metal, sheen.
        ("red, no coat", dict(red), (-5.0, -0.5)),
        ("red, clearcoat", dict(red, extensions={"KHR_materials_clearcoat": coat}), (-3.0, -0.5)),
        ("red, striped clearcoat", dict(red, extensions={"KHR_materials_clearcoat": coat_striped}), (-1.0, -0.5)),
        ("gold, clearcoat", dict(baseColorFactor=[1.0, 0.78, 0.34, 1.0], metallicFactor=1.0, roughnessFactor=0.5,
                                 extensions={"KHR_materials_clearcoat": coat}), (1.0, -0.5)),
        # Front row (z 1), between them: specular off, specular tinted by a texture, ior 2.4 (a
        # diamond's F0 0.17), then thin-film iridescence over a dark dielectric and, film thickness by
        # texture, over a metal.
        ("red, specular 0", dict(red, roughnessFactor=0.3,
                                 extensions={"KHR_materials_specular": {"specularFactor": 0.0}}), (-4.0, 1.0)),
        ("red, specular color texture", dict(red, roughnessFactor=0.3, extensions={"KHR_materials_specular": {
            "specularColorFactor": [1.0, 1.0, 1.0], "specularColorTexture": {"index": tint},
            "specularTexture": {"index": mask}}}), (-2.0, 1.0)),
        ("red, ior 2.4", dict(red, roughnessFactor=0.3, extensions={"KHR_materials_ior": {"ior": 2.4}}), (0.0, 1.0)),
        ("blue, sheen", dict(blue, extensions={"KHR_materials_sheen": {
            "sheenColorFactor": [1.0, 0.85, 0.6], "sheenRoughnessFactor": 0.5}}), (3.0, -0.5)),
        ("black, iridescence", dict(baseColorFactor=[0.02, 0.02, 0.02, 1.0], metallicFactor=0.0, roughnessFactor=0.25,
                                    extensions={"KHR_materials_iridescence": {
                                        "iridescenceFactor": 1.0, "iridescenceIor": 1.5,
                                        "iridescenceThicknessMaximum": 550}}), (2.0, 1.0)),
        ("silver, iridescence thickness texture", dict(
            baseColorFactor=[0.9, 0.9, 0.9, 1.0], metallicFactor=1.0, roughnessFactor=0.3,
            extensions={"KHR_materials_iridescence": {
                "iridescenceFactor": 1.0, "iridescenceThicknessTexture": {"index": mask},
                "iridescenceThicknessMinimum": 200, "iridescenceThicknessMaximum": 800}}), (4.0, 1.0)),
    ]
    ball, meshes = sphere((0, 0, 0), 0.6, rings=24, segments=36), {}
    for name, fields, (x, z) in rows:
        if not clearcoat:
            fields.get("extensions", {}).pop("KHR_materials_clearcoat", None)
            if not fields.get("extensions", True):
                del fields["extensions"]
        g.node(name, shared_mesh(g, meshes, name, ball, g.material(name, **fields)), translation=[x, 0.6, z])
    g.light("sun", {"type": "directional", "color": [1.0, 0.95, 0.9], "intensity": 3.0},
            rotation=quat_look((-0.4, -0.6, -0.7)))
    return g


def scene_transmission(transmission=True):
    g = Gltf("transmission" if transmission else "transmission ignored")
    ground(g)
    back = g.texture("wall checker", 16, 16, checker(4, 4, (0.1, 0.15, 0.5, 1), (0.95, 0.9, 0.8, 1)),
                     {"magFilter": NEAREST, "minFilter": LINEAR_MIPMAP_LINEAR})
    g.node("wall", g.mesh("wall", quad((0, 2.0, -1.5), X, Y, 10.0, 4.0, (5, 2)),
                          g.material("wall", baseColorTexture={"index": back}, metallicFactor=0.0)))
    glass = dict(baseColorFactor=[1.0, 1.0, 1.0, 1.0], metallicFactor=0.0, roughnessFactor=0.0)
    items = [
        ("clear glass ball", dict(glass), {"transmissionFactor": 1.0},
         {"thicknessFactor": 0.3}, (-2.4, 0.6, 0.0), sphere((0, 0, 0), 0.6, rings=24, segments=36)),
        ("green glass ball", dict(glass), {"transmissionFactor": 1.0},
         {"thicknessFactor": 1.2, "attenuationColor": [0.2, 0.8, 0.3], "attenuationDistance": 0.5},
         (0.0, 0.6, 0.0), sphere((0, 0, 0), 0.6, rings=24, segments=36)),
        ("frosted glass pane", dict(glass, roughnessFactor=0.4), {"transmissionFactor": 1.0}, None,
         (2.4, 1.0, 0.0), box((0, 0, 0), (1.6, 2.0, 0.05))),
    ]
    meshes = {}
    for name, fields, tx, volume, position, geometry in items:
        if transmission:
            ext = {"KHR_materials_transmission": tx}
            if volume is not None:
                ext["KHR_materials_volume"] = volume
            fields["extensions"] = ext
        cache = meshes.setdefault(len(geometry["POSITION"]), {})  # the two balls share theirs
        g.node(name, shared_mesh(g, cache, name, geometry, g.material(name, **fields)), translation=list(position))
    g.light("sun", {"type": "directional", "color": [1.0, 0.95, 0.9], "intensity": 3.0},
            rotation=quat_look((-0.4, -0.7, -0.6)))
    return g


SCENES = {
    "course": scene_course,
    "samplers": scene_samplers,
    "texture_transform": scene_texture_transform,
    "normal_map": scene_normal_map,
    "normal_map-no-normal-texture": lambda: scene_normal_map(with_normal_texture=False),
    "alpha_modes": scene_alpha_modes,
    "double_sided": scene_double_sided,
    "vertex_colors": scene_vertex_colors,
    "emissive": scene_emissive,
    "materials": scene_materials,
    "materials-base-color-95": lambda: scene_materials(wall_scale=0.95),
    "light_point": lambda: scene_light("point"),
    "light_spot": lambda: scene_light("spot"),
    "light_directional": lambda: scene_light("directional"),
    "hierarchy": scene_hierarchy,
    "animated": scene_animated,
    "animated-rotation-slower": lambda: scene_animated(rotation_time_scale=1.05),
    "material_layers": scene_material_layers,
    "material_layers-no-clearcoat": lambda: scene_material_layers(clearcoat=False),
    "transmission": scene_transmission,
    "transmission-ignored": lambda: scene_transmission(transmission=False),
}


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)),
                        help="output folder (default: this script's folder)")
    parser.add_argument("names", nargs="*", help="scenes to write (default: all): " + ", ".join(SCENES))
    args = parser.parse_args(argv)
    unknown = [n for n in args.names if n not in SCENES]
    if unknown:
        print("make-test-scenes.py: unknown scene %s (known: %s)" % (", ".join(unknown), ", ".join(SCENES)),
              file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    for name in args.names or SCENES:
        SCENES[name]().write(os.path.join(args.out, name + ".gltf"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
