#!/usr/bin/env python3
"""Frames per second of `import flythrough` against pyrender, and the binding's own overhead against
the CLI's render loop (docs/performance.md, "From Python"). A benchmark, run by hand, not a test.

    PYTHONPATH=build/python V/bin/python bench/python/bench_fps.py [SCENE.gltf] [--size 640x360]
        [--frames 30] [--rounds 3] [--cli build/src/app/flythrough]

Same scene, poses (the automatic orbit of the scene, ft.Path.orbit), size and MSAA (4x: pyrender
always draws 4x) for both; environment none and no shadows for flythrough, one directional light and
no shadows for pyrender; both return NumPy arrays (pyrender color and depth; flythrough color, and
color + depth). Each engine runs in its own process (both use OSMesa, whose current context is
per thread: pyrender assumes its context stays current), alternating, `--rounds` times; the first
frame of each process (shader compilation) is not timed. Overhead: Python's Renderer.render(path,
frame=k) against the CLI's GL-thread time per frame (draw + readback + to RGB, from its summary line)
on the same frames. The venv: python3 -m venv --system-site-packages V && V/bin/pip install pyrender
PyOpenGL==3.1.7 (not a dependency of the project).
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import time


def poses(scene_file, width, height, frames):
    import flythrough as ft
    scene = ft.Scene(scene_file, quiet=True)
    path = ft.Path.orbit(scene, aspect=width / height)
    step = max(1, (path.frame_count - 1) // frames)
    ks = [k * step for k in range(frames + 1)]
    cams = path.sample([k / path.fps for k in ks])
    return ks, cams["c2w"].tolist(), cams["fov"].tolist()


def run_flythrough(args, ks, c2w, fov):
    import flythrough as ft
    scene = ft.Scene(args.scene, quiet=True)
    r = ft.Renderer(scene, args.width, args.height, samples=4, environment="none", shadows=False)
    path = ft.Path.orbit(scene, aspect=args.width / args.height)
    result = {}
    for name, call in (("color", lambda i: r.render(pose=c2w[i], fov=fov[i])),
                       ("color+depth", lambda i: r.render(pose=c2w[i], fov=fov[i], passes=("color", "depth"))),
                       ("path frame", lambda i: r.render(path, frame=ks[i]))):
        call(0)  # shaders, targets
        start = time.perf_counter()
        for i in range(1, len(c2w)):
            out = call(i)
            assert out["color"].shape == (args.height, args.width, 3)
        result[name] = 1000 * (time.perf_counter() - start) / (len(c2w) - 1)
    result["device"] = r.device
    return result


def run_pyrender(args, c2w, fov):
    os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
    import numpy as np
    import pyrender
    import trimesh
    loaded = trimesh.load(args.scene)
    scene = pyrender.Scene.from_trimesh_scene(loaded) if isinstance(loaded, trimesh.Scene) else pyrender.Scene()
    if not isinstance(loaded, trimesh.Scene):
        scene.add(pyrender.Mesh.from_trimesh(loaded))
    light = pyrender.DirectionalLight(color=np.ones(3), intensity=3.0)
    scene.add(light, pose=np.array([[1, 0, 0, 0], [0, 0.7071, 0.7071, 0], [0, -0.7071, 0.7071, 0], [0, 0, 0, 1]]))
    camera = pyrender.PerspectiveCamera(yfov=np.radians(fov[0]), aspectRatio=args.width / args.height)
    node = scene.add(camera, pose=np.array(c2w[0]))
    renderer = pyrender.OffscreenRenderer(args.width, args.height)
    scene.set_pose(node, np.array(c2w[0]))
    renderer.render(scene, flags=pyrender.RenderFlags.NONE)
    start = time.perf_counter()
    for i in range(1, len(c2w)):
        camera.yfov = np.radians(fov[i])
        scene.set_pose(node, np.array(c2w[i]))
        color, depth = renderer.render(scene, flags=pyrender.RenderFlags.NONE)
        assert color.shape == (args.height, args.width, 3)
    ms = 1000 * (time.perf_counter() - start) / (len(c2w) - 1)
    renderer.delete()
    return {"color+depth": ms}


def run_cli(args, ks, out):
    spec = ",".join(str(k) for k in ks[1:])
    line = subprocess.run([args.cli, "render", args.scene, "-o", out, "--frames", spec, "--size",
                           f"{args.width}x{args.height}", "--samples", "4", "--environment", "none", "--shadows",
                           "off", "--no-check"], capture_output=True, text=True, check=True).stderr
    m = re.search(r"GL thread ms/frame: draw ([\d.]+), readback ([\d.]+), to RGB ([\d.]+)", line)
    return {"loop": sum(float(g) for g in m.groups())}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("scene", nargs="?", default=os.path.join(os.path.dirname(__file__),
                        "../../../shared/gltf-samples/Avocado/glTF/Avocado.gltf"))
    parser.add_argument("--size", default="640x360")
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--cli", default="build/src/app/flythrough")
    parser.add_argument("--engine", default="")
    parser.add_argument("--out", default="/tmp/bench-python-cli")
    args = parser.parse_args()
    args.scene = os.path.abspath(args.scene)
    args.width, args.height = map(int, args.size.split("x"))
    ks, c2w, fov = poses(args.scene, args.width, args.height, args.frames)
    if args.engine == "flythrough":
        print(json.dumps(run_flythrough(args, ks, c2w, fov)))
        return 0
    if args.engine == "pyrender":
        print(json.dumps(run_pyrender(args, c2w, fov)))
        return 0
    results = {"flythrough": [], "pyrender": [], "cli": []}
    for _ in range(args.rounds):
        for engine in ("flythrough", "pyrender"):
            out = subprocess.run([sys.executable, __file__, args.scene, "--size", args.size, "--frames",
                                  str(args.frames), "--engine", engine], capture_output=True, text=True)
            if out.returncode != 0:
                print(f"{engine} failed:\n{out.stderr[-2000:]}")
                return 1
            results[engine].append(json.loads(out.stdout.strip().splitlines()[-1]))
        results["cli"].append(run_cli(args, ks, args.out))
    device = results["flythrough"][0]["device"]
    med = lambda engine, key: statistics.median(r[key] for r in results[engine])  # noqa: E731
    print(f"{os.path.basename(args.scene)} {args.size}, 4x MSAA, {args.frames} frames, {args.rounds} rounds, "
          f"{device}, load {os.getloadavg()[0]:.1f}")
    for key in ("color", "color+depth", "path frame"):
        runs = ", ".join(f"{r[key]:.1f}" for r in results["flythrough"])
        print(f"  flythrough {key}: {med('flythrough', key):.1f} ms/frame ({runs}); "
              f"{1000 / med('flythrough', key):.1f} fps")
    runs = ", ".join(f"{r['color+depth']:.1f}" for r in results["pyrender"])
    print(f"  pyrender color+depth: {med('pyrender', 'color+depth'):.1f} ms/frame ({runs}); "
          f"{1000 / med('pyrender', 'color+depth'):.1f} fps")
    print(f"  speed-up, color+depth: {med('pyrender', 'color+depth') / med('flythrough', 'color+depth'):.2f}x")
    runs = ", ".join(f"{r['loop']:.1f}" for r in results["cli"])
    print(f"  CLI loop (draw + readback + to RGB): {med('cli', 'loop'):.1f} ms/frame ({runs}); binding overhead "
          f"{100 * (med('flythrough', 'path frame') / med('cli', 'loop') - 1):+.1f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main())
