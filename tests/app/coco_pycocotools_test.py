#!/usr/bin/env python3
"""--annotations coco read by pycocotools itself (issue 26's done-when): COCO() loads the file, each
annotation's annToMask equals the id pass's pixels of its node, mask.toBbox and mask.area equal the
file's bbox and area. Exits 77 (skipped) when pycocotools, numpy or Pillow cannot be imported: run
it with a venv's python (python3 -m venv /tmp/coco && /tmp/coco/bin/pip install pycocotools).

usage: coco_pycocotools_test.py FLYTHROUGH WORKDIR"""
import shutil
import subprocess
import sys
from pathlib import Path

try:
    import numpy as np
    from PIL import Image
    from pycocotools import mask as mask_util
    from pycocotools.coco import COCO
except ImportError as e:
    print(f"skipped: {e} (install pycocotools in a venv, see the docstring)")
    sys.exit(77)


def main():
    exe, work = sys.argv[1], Path(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    out = work / "out"
    subprocess.run([exe, "render", "-o", str(out), "--size", "80x45", "--fps", "1", "--samples", "2", "--quiet",
                    "--frames", "1-3", "--passes", "color,id", "--annotations", "coco"], check=True)
    coco = COCO(str(out / "coco_instances.json"))
    checked = 0
    for image in coco.loadImgs(coco.getImgIds()):
        ids = np.array(Image.open(out / image["file_name"].replace(".png", ".id.png"))).astype(np.int64)
        assert ids.shape == (image["height"], image["width"]), ids.shape
        anns = coco.loadAnns(coco.getAnnIds(imgIds=image["id"]))
        present = set(np.unique(ids)) - {0}
        assert {a["category_id"] for a in anns} == present, (image, present)
        for a in anns:
            m = coco.annToMask(a)
            expected = (ids == a["category_id"]).astype(np.uint8)
            assert np.array_equal(m, expected), (image["file_name"], a["category_id"])
            rle = a["segmentation"]
            assert list(mask_util.toBbox(rle)) == a["bbox"], (a["bbox"], mask_util.toBbox(rle))
            assert int(mask_util.area(rle)) == a["area"]
            # The same string pycocotools writes for this mask.
            again = mask_util.encode(np.asfortranarray(expected))
            assert again["counts"].decode() == rle["counts"], a["id"]
            checked += 1
    assert checked >= 3, checked
    print(f"ok: {checked} annotations equal the id pass")


if __name__ == "__main__":
    main()
