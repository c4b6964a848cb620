#!/usr/bin/env python3
"""By-hand check (not CI): `flythrough check`'s collision frames against trimesh's own ray casts.

For each glTF sample and a few seeded random paths through and around it, the camera's positions
are sampled 16 times a frame (`flythrough sample --steps`), each step is cast as a segment with
trimesh's pure-numpy triangle intersector (no Embree) against the scene as trimesh loads it (its
own glTF reader and node transforms), and the frames nearest the crossings are compared with
check's `collision` findings. A frame counts as matched within +-1 (check reports the frame
nearest its own sub-frame crossing). Static scenes only (trimesh poses no animation).

  python3 -m venv /tmp/tm && /tmp/tm/bin/pip install trimesh numpy
  /tmp/tm/bin/python bench/check/crosscheck_trimesh.py build/src/app/flythrough ../shared/gltf-samples
"""
import json, os, random, subprocess, sys, tempfile
import numpy as np
import trimesh

MODELS = ["Avocado", "Box", "BoxTextured", "MetalRoughSpheresNoTextures", "OrientationTest", "SimpleMeshes",
          "Duck", "DamagedHelmet", "Lantern", "WaterBottle", "BoomBox", "Fox"]
FPS, DURATION, SUB = 30, 4.0, 16


def frames_of(spec):
    out = set()
    for part in spec.split(","):
        if not part:
            continue
        a, _, b = part.partition("-")
        out.update(range(int(a), int(b or a) + 1))
    return out


def model_file(root, name):
    for sub in ("glTF-Binary", "glTF"):
        d = os.path.join(root, name, sub)
        if os.path.isdir(d):
            for f in sorted(os.listdir(d)):
                if f.endswith((".glb", ".gltf")):
                    return os.path.join(d, f)
    return None


def main(exe, root):
    rng = random.Random(7)
    total = agree = 0
    for name in MODELS:
        scene_file = model_file(root, name)
        if not scene_file:
            continue
        mesh = trimesh.load(scene_file, force="mesh")
        lo, hi = mesh.bounds
        centre, size = (lo + hi) / 2, (hi - lo).max()
        for trial in range(3):
            pts = [list(centre + (np.array([rng.uniform(-1, 1) for _ in range(3)]) * size * (0.8 if k % 2 else 1.6)))
                   for k in range(4)]
            path = {"version": 1, "duration": DURATION, "fps": FPS, "curve": {"points": pts}}
            with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
                json.dump(path, f)
            report = json.loads(subprocess.run([exe, "check", scene_file, f.name, "--format", "json"],
                                               capture_output=True, text=True).stdout)
            ours = set()
            for finding in report["findings"]:
                if finding["kind"] == "collision":
                    ours |= frames_of(finding["frames"])
            steps = int(DURATION * FPS * SUB)
            rows = list(csv_rows(subprocess.run([exe, "sample", f.name, "--steps", str(steps)],
                                                capture_output=True, text=True).stdout))
            theirs = set()
            ray = trimesh.ray.ray_triangle.RayMeshIntersector(mesh)
            p = np.array([r[1] for r in rows])
            t = np.array([r[0] for r in rows])
            d = p[1:] - p[:-1]
            length = np.linalg.norm(d, axis=1)
            ok = length > 0
            idx = np.nonzero(ok)[0]
            locs, ray_ids, _ = ray.intersects_location(p[idx], d[idx] / length[idx, None], multiple_hits=False)
            for loc, r in zip(locs, ray_ids):
                i = idx[r]
                along = np.linalg.norm(loc - p[i])
                if along <= length[i]:
                    theirs.add(int(round((t[i] + (t[i + 1] - t[i]) * along / length[i]) * FPS)))
            matched = all(any(abs(a - b) <= 1 for b in ours) for a in theirs) and \
                all(any(abs(a - b) <= 1 for b in theirs) for a in ours)
            total += 1
            agree += matched
            print(f"{name} path {trial}: check {sorted(ours)} trimesh {sorted(theirs)} {'ok' if matched else 'DIFFER'}")
            os.unlink(f.name)
    print(f"{agree} of {total} paths agree")
    return 0 if agree == total else 1


def csv_rows(text):
    lines = text.strip().splitlines()
    head = lines[0].split(",")
    ti, xi = head.index("time"), head.index("px")
    for line in lines[1:]:
        v = line.split(",")
        yield float(v[ti]), [float(v[xi]), float(v[xi + 1]), float(v[xi + 2])]


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
