"""One PNG per scene: flythrough | EEVEE | Cycles, and under them the FLIP maps of ours and of EEVEE.

Run by hand after compare.py, with the same Python:

  python scripts/fidelity/side_by_side.py /tmp/fidelity/ClearCoatTest docs/fidelity/ClearCoatTest.png
"""

import sys
from pathlib import Path

import flip_evaluator as flip
import numpy as np
from PIL import Image


def rgb(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.float32) / 255.0


def flip_map(reference, test):
    error_map, _, _ = flip.evaluate(reference, test, "LDR", applyMagma=True)
    return (np.clip(np.asarray(error_map), 0, 1) * 255).astype(np.uint8)


def main(folder, out, tag="ours"):
    folder = Path(folder)
    ours = rgb(next((folder / tag).glob("frame_*.png")))
    eevee, cycles = rgb(folder / "blender_eevee.png"), rgb(folder / "cycles.png")
    h, w, _ = ours.shape
    top = [(x * 255).astype(np.uint8) for x in (ours, eevee, cycles)]
    bottom = [flip_map(cycles, ours), flip_map(cycles, eevee), np.full((h, w, 3), 255, np.uint8)]
    sheet = np.concatenate([np.concatenate(top, 1), np.concatenate(bottom, 1)], 0)
    # 256 colors keep a sheet near 200 KB, small enough to commit (docs/fidelity/).
    Image.fromarray(sheet).quantize(256, dither=Image.Dither.NONE).save(out, optimize=True)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit("usage: side_by_side.py SCENE_FOLDER OUT.png [TAG]")
    main(*sys.argv[1:])
