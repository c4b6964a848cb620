#!/usr/bin/env python3
"""pyrender's offscreen speed on the same frames flythrough rendered, for docs/performance.md.

    /path/to/venv/bin/python scripts/bench-pyrender.py SCENE.gltf OUTDIR/cameras.json [--frames N]
        [--shadows] [--png DIR]

Reads the camera poses (transform_matrix, camera-to-world in OpenGL axes, the convention pyrender
uses too) and the vertical fov from a flythrough `cameras.json`, loads SCENE through trimesh, adds
one directional light (and pyrender's directional shadow map with --shadows), and renders the first
N poses at the cameras.json size with pyrender's OffscreenRenderer over OSMesa (PYOPENGL_PLATFORM
is set to osmesa; pyrender always draws into a 4x multisampled framebuffer). Loading and the first
frame (shader compilation) are not timed; the line printed is the mean ms per frame of the rest,
with --png including writing each frame as PNG through imageio. The venv: python3 -m venv V &&
V/bin/pip install pyrender PyOpenGL==3.1.7 (pip; not a dependency of the project).
"""
import argparse
import json
import os
import sys
import time

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

import numpy as np  # noqa: E402
import pyrender  # noqa: E402
import trimesh  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("scene")
    parser.add_argument("cameras")
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--shadows", action="store_true")
    parser.add_argument("--png", default="")
    args = parser.parse_args()
    with open(args.cameras) as f:
        cameras = json.load(f)
    frames = cameras["frames"][: args.frames + 1]
    width, height = int(cameras["w"]), int(cameras["h"])
    loaded = trimesh.load(args.scene)
    scene = pyrender.Scene.from_trimesh_scene(loaded) if isinstance(loaded, trimesh.Scene) else pyrender.Scene()
    if not isinstance(loaded, trimesh.Scene):
        scene.add(pyrender.Mesh.from_trimesh(loaded))
    light = pyrender.DirectionalLight(color=np.ones(3), intensity=3.0)
    scene.add(light, pose=np.array([[1, 0, 0, 0], [0, 0.7071, 0.7071, 0], [0, -0.7071, 0.7071, 0], [0, 0, 0, 1]]))
    yfov = 2 * np.arctan(0.5 * height / float(cameras.get("fl_y", height)))
    camera = pyrender.PerspectiveCamera(yfov=yfov, aspectRatio=width / height)
    camera_node = scene.add(camera, pose=np.array(frames[0]["transform_matrix"]))
    renderer = pyrender.OffscreenRenderer(width, height)
    flags = pyrender.RenderFlags.SHADOWS_DIRECTIONAL if args.shadows else pyrender.RenderFlags.NONE
    if args.png:
        import imageio
        os.makedirs(args.png, exist_ok=True)
    times = []
    for i, frame in enumerate(frames):
        scene.set_pose(camera_node, np.array(frame["transform_matrix"]))
        start = time.perf_counter()
        color, _ = renderer.render(scene, flags=flags)
        if args.png:
            imageio.imwrite(os.path.join(args.png, "frame_%05d.png" % i), color)
        if i > 0:  # the first frame compiles pyrender's shaders
            times.append(time.perf_counter() - start)
    renderer.delete()
    print("pyrender %s %dx%d shadows=%s png=%s: %.1f ms/frame over %d frames"
          % (os.path.basename(args.scene), width, height, args.shadows, bool(args.png),
             1000 * sum(times) / max(len(times), 1), len(times)))


if __name__ == "__main__":
    sys.exit(main())
