"""FLIP error of flythrough and of Blender EEVEE against Blender Cycles, per scene (docs/fidelity.md).

Run by hand, not in CI (minutes per scene on 2 cores), with a Python 3.11 that has
`bpy==5.0.1 flip-evaluator pillow`:

  python scripts/fidelity/compare.py --flythrough build/src/app/flythrough \
      --samples-dir ../shared/gltf-samples --hdr ../shared/environments/qwantani_afternoon_puresky_1k.hdr \
      --out /tmp/fidelity ClearCoatTest SheenCloth ...

For each scene it renders frame --frame of flythrough's automatic orbit at --size (4x MSAA, the
HDR behind the model, Khronos PBR Neutral), once more with a transparent background for the model's
coverage mask, then the same camera (cameras.json) and HDR in Blender with Cycles and EEVEE
(blender_render.py), and writes OUT/results-TAG.json and OUT/table-TAG.md: mean LDR-FLIP over the
whole frame, over the model's pixels (flythrough's alpha > 0) and over the rest (the HDR alone), for
ours vs Cycles and EEVEE vs Cycles.
Renders already in OUT are reused (delete them to redo one).
"""

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import flip_evaluator as flip
import numpy as np
from PIL import Image

HERE = Path(__file__).resolve().parent


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("scenes", nargs="+", help="sample names (SAMPLES/NAME/glTF/*.gltf) or .gltf/.glb files")
    p.add_argument("--flythrough", required=True)
    p.add_argument("--samples-dir", default="../shared/gltf-samples")
    p.add_argument("--hdr", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--size", default="480x270")
    p.add_argument("--frame", type=int, default=0, help="frame of the automatic orbit")
    p.add_argument("--cycles-samples", type=int, default=64)
    p.add_argument("--eevee-samples", type=int, default=32)
    p.add_argument("--engines", default="CYCLES,BLENDER_EEVEE")
    p.add_argument("--flythrough-args", default="",
                   help="extra options for our render, e.g. '--environment-rotation 90'")
    p.add_argument("--tag", default="ours", help="folder name of our render (to keep variants apart)")
    return p.parse_args()


def scene_file(samples_dir, name):
    if name.endswith((".gltf", ".glb")):
        return Path(name)
    found = sorted((Path(samples_dir) / name / "glTF").glob("*.gltf"))
    if not found:
        sys.exit(f"compare.py: {name}: no glTF/*.gltf under {samples_dir}")
    return found[0]


def timed(cmd, log):
    start = time.time()
    with open(log, "w") as f:
        rc = subprocess.call(["nice", *cmd], stdout=f, stderr=subprocess.STDOUT)
    if rc != 0:
        sys.exit(f"compare.py: {' '.join(map(str, cmd))}: exit {rc}, see {log}")
    return time.time() - start


def render_ours(args, gltf, folder, background):
    png = folder / "frame_{:05d}.png".format(args.frame)
    if png.exists():
        return None
    folder.mkdir(parents=True, exist_ok=True)
    cmd = [args.flythrough, "render", str(gltf), "-o", str(folder), "--size", args.size, "--frames",
           str(args.frame), "--environment", args.hdr, "--tone-map", "neutral", "--background", background,
           *args.flythrough_args.split()]
    return timed(cmd, folder / "render.log")


def render_blender(args, gltf, cameras, engine, png):
    if png.exists():
        return None
    samples = args.cycles_samples if engine == "CYCLES" else args.eevee_samples
    cmd = [sys.executable, str(HERE / "blender_render.py"), "--scene", str(gltf), "--cameras", str(cameras),
           "--frame", "0", "--hdr", args.hdr, "--engine", engine, "--samples", str(samples), "-o", str(png)]
    return timed(cmd, png.with_suffix(".log"))


def rgb(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.float32) / 255.0


def flip_means(reference, test, mask):
    # LDR-FLIP on sRGB images in [0, 1]; the default 0.7 m / 0.7 m / 3840 px viewing setup.
    error_map, mean, _ = flip.evaluate(reference, test, "LDR", inputsRGB=True, applyMagma=False)
    error_map = np.asarray(error_map).reshape(mask.shape)
    model = float(error_map[mask].mean()) if mask.any() else float("nan")
    background = float(error_map[~mask].mean()) if (~mask).any() else float("nan")
    return float(mean), model, background


def compare_scene(args, name, out):
    gltf = scene_file(args.samples_dir, name)
    d = out / (Path(name).stem + (f"@{args.frame}" if args.frame else ""))
    times = {}
    times["ours"] = render_ours(args, gltf, d / args.tag, "environment")
    render_ours(args, gltf, d / "mask", "transparent")
    cameras = d / args.tag / "cameras.json"
    engines = args.engines.split(",")
    for engine in engines:
        times[engine] = render_blender(args, gltf, cameras, engine, d / f"{engine.lower()}.png")
    frame = "frame_{:05d}.png".format(args.frame)
    alpha = np.asarray(Image.open(d / "mask" / frame).convert("RGBA"))[..., 3]
    mask = alpha > 0
    cycles = rgb(d / "cycles.png")
    row = {"scene": d.name, "model_fraction": float(mask.mean()), "seconds": times}
    row["ours"] = flip_means(cycles, rgb(d / args.tag / frame), mask)
    if "BLENDER_EEVEE" in engines:
        row["eevee"] = flip_means(cycles, rgb(d / "blender_eevee.png"), mask)
    return row


def cell(frame, model, background):
    return f"**{model:.3f}** / {frame:.3f} / {background:.3f}"


def table(rows):
    lines = ["| scene | model px | ours vs Cycles: model / frame / HDR | EEVEE vs Cycles: model / frame / HDR |",
             "|---|---|---|---|"]
    for r in rows:
        ours = cell(*r["ours"])
        eevee = cell(*r["eevee"]) if "eevee" in r else "-"
        lines.append(f"| {r['scene']} | {100 * r['model_fraction']:.0f}% | {ours} | {eevee} |")
    return "\n".join(lines)


def main():
    args = parse_args()
    args.hdr = os.path.abspath(args.hdr)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for name in args.scenes:
        row = compare_scene(args, name, out)
        rows.append(row)
        print(json.dumps(row), flush=True)
    (out / f"results-{args.tag}.json").write_text(json.dumps(rows, indent=1))
    text = table(rows)
    (out / f"table-{args.tag}.md").write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
