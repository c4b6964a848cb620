"""Render one frame of a glTF scene in Blender (Cycles or EEVEE) with flythrough's camera and light.

Run by hand (scripts/fidelity/compare.py runs it; not in CI), with a Python that has `bpy`:

  python blender_render.py --scene Model.gltf --cameras out/cameras.json --frame 0 \
      --hdr sky.hdr --engine CYCLES --samples 64 -o cycles.png

The camera is cameras.json's frame: `transform_matrix` camera-to-world in glTF axes (OpenGL
camera, looking down -Z, +Y up), the horizontal fov `camera_angle_x`, the size `w` x `h`. The
glTF importer turns glTF (x, y, z) into Blender (x, -z, y), so the camera goes in as C @ M with C
that axis change. The world is the equirectangular HDR at strength 1 with Blender's default
mapping: Blender reads direction d at u = 0.5 - atan2(d.y, d.x) / 2pi, which for the imported
glTF direction (x, y, z) -> (x, -z, y) is u = 0.5 + atan2(z, x) / 2pi, flythrough's mapping
(docs/lighting.md), so no rotation is needed (docs/fidelity.md shows the check).
View transform Khronos PBR Neutral, look None, exposure 0, gamma 1, sRGB.
"""

import argparse
import json
import math
import sys
import time

import bpy
import mathutils


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--scene", required=True)
    p.add_argument("--cameras", required=True, help="flythrough render's cameras.json")
    p.add_argument("--frame", type=int, default=0, help="index into cameras.json's frames")
    p.add_argument("--hdr", required=True)
    p.add_argument("--engine", choices=["CYCLES", "BLENDER_EEVEE"], default="CYCLES")
    p.add_argument("--samples", type=int, default=64)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--transparent", action="store_true", help="film transparent (default: the HDR behind)")
    p.add_argument("--no-sun-shadow", action="store_true",
                   help="EEVEE: no shadow from the sun it extracts from the HDR (as flythrough, which has none)")
    p.add_argument("-o", "--output", required=True)
    return p.parse_args(argv)


def reset_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    return bpy.context.scene


def import_gltf(path):
    bpy.ops.import_scene.gltf(filepath=path)


def cull_back_faces_for_camera_rays():
    """Cycles draws every back face; glTF culls a single-sided material's (the importer marks them
    use_backface_culling, which only EEVEE obeys). A camera ray that meets such a back face goes
    through it (Transparent BSDF); other rays (refraction inside a closed glass, shadows) do not."""
    for mat in bpy.data.materials:
        if not mat.use_backface_culling or not mat.node_tree:
            continue
        nodes, links = mat.node_tree.nodes, mat.node_tree.links
        out = next((n for n in nodes if n.type == "OUTPUT_MATERIAL" and n.is_active_output), None)
        if out is None or not out.inputs["Surface"].links:
            continue
        surface = out.inputs["Surface"].links[0].from_socket
        geometry, light_path = nodes.new("ShaderNodeNewGeometry"), nodes.new("ShaderNodeLightPath")
        both = nodes.new("ShaderNodeMath")
        both.operation = "MULTIPLY"
        links.new(geometry.outputs["Backfacing"], both.inputs[0])
        links.new(light_path.outputs["Is Camera Ray"], both.inputs[1])
        mix, clear = nodes.new("ShaderNodeMixShader"), nodes.new("ShaderNodeBsdfTransparent")
        links.new(both.outputs["Value"], mix.inputs["Fac"])
        links.new(surface, mix.inputs[1])
        links.new(clear.outputs["BSDF"], mix.inputs[2])
        links.new(mix.outputs["Shader"], out.inputs["Surface"])


def gltf_to_blender():
    # glTF +Y up -> Blender +Z up: (x, y, z) -> (x, -z, y), as the importer converts the scene.
    return mathutils.Matrix(((1, 0, 0, 0), (0, 0, -1, 0), (0, 1, 0, 0), (0, 0, 0, 1)))


def add_camera(scene, cameras, frame):
    entry = cameras["frames"][frame]
    m = mathutils.Matrix(entry["transform_matrix"])
    angle_x = entry.get("camera_angle_x", cameras.get("camera_angle_x"))
    data = bpy.data.cameras.new("flythrough")
    data.lens_unit = "FOV"
    data.sensor_fit = "HORIZONTAL"
    data.angle = angle_x
    extent = max(1e-6, m.to_translation().length)
    data.clip_start = extent * 1e-3
    data.clip_end = extent * 1e3
    obj = bpy.data.objects.new("flythrough", data)
    scene.collection.objects.link(obj)
    obj.matrix_world = gltf_to_blender() @ m
    scene.camera = obj
    scene.render.resolution_x = int(cameras["w"])
    scene.render.resolution_y = int(cameras["h"])
    scene.render.resolution_percentage = 100
    scene.render.pixel_aspect_x = scene.render.pixel_aspect_y = 1


def add_world(scene, hdr, sun_shadow):
    world = bpy.data.worlds.new("hdr")
    # EEVEE turns the HDR's brightest part (over sun_threshold, default 10) into a shadowed sun.
    world.use_sun_shadow = sun_shadow
    world.use_nodes = True
    nodes = world.node_tree.nodes
    nodes.clear()
    tex = nodes.new("ShaderNodeTexEnvironment")
    tex.image = bpy.data.images.load(hdr)
    tex.projection = "EQUIRECTANGULAR"
    tex.interpolation = "Linear"
    bg = nodes.new("ShaderNodeBackground")
    bg.inputs["Strength"].default_value = 1.0
    out = nodes.new("ShaderNodeOutputWorld")
    world.node_tree.links.new(tex.outputs["Color"], bg.inputs["Color"])
    world.node_tree.links.new(bg.outputs["Background"], out.inputs["Surface"])
    scene.world = world


def set_color(scene):
    scene.display_settings.display_device = "sRGB"
    scene.view_settings.view_transform = "Khronos PBR Neutral"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    scene.sequencer_colorspace_settings.name = "sRGB"


def set_engine(scene, args):
    scene.render.engine = args.engine
    scene.render.film_transparent = args.transparent
    scene.render.threads_mode = "FIXED"
    scene.render.threads = args.threads
    if args.engine == "CYCLES":
        cull_back_faces_for_camera_rays()
        scene.cycles.device = "CPU"
        scene.cycles.samples = args.samples
        scene.cycles.use_adaptive_sampling = False
        scene.cycles.use_denoising = True
        scene.cycles.denoiser = "OPENIMAGEDENOISE"
        scene.cycles.seed = 0
    else:
        scene.eevee.taa_render_samples = args.samples


def set_output(scene, path, transparent):
    s = scene.render.image_settings
    s.file_format = "PNG"
    s.color_mode = "RGBA" if transparent else "RGB"
    s.color_depth = "8"
    scene.render.filepath = path


def main(argv):
    args = parse_args(argv)
    with open(args.cameras) as f:
        cameras = json.load(f)
    scene = reset_scene()
    import_gltf(args.scene)
    scene = bpy.context.scene
    add_camera(scene, cameras, args.frame)
    add_world(scene, args.hdr, not args.no_sun_shadow)
    set_color(scene)
    set_engine(scene, args)
    set_output(scene, args.output, args.transparent)
    start = time.time()
    bpy.ops.render.render(write_still=True)
    print(f"blender_render: {args.engine} {args.output}: {time.time() - start:.1f} s", flush=True)


if __name__ == "__main__":
    argv = sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else sys.argv[1:]
    main(argv)
