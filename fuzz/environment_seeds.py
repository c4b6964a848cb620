#!/usr/bin/env python3
"""Seed inputs for the environment fuzzers (hdr_fuzzer, exr_fuzzer; docs/robustness.md).

    python3 fuzz/environment_seeds.py fuzz/seeds/environment

Small Radiance .hdr files (flat and run-length encoded) and uncompressed OpenEXR files (half and
float, RGB and Y), written byte by byte so no library is needed, plus the hostile cases of issue 27:
a 56-byte file declaring 16384x8192, a truncated file, RGBE exponent 255, an EXR without R, G, B,
float texels above the half range. good-* must decode, bad-* must be refused, clamp-* decode with a
warning (tests/fuzzregress checks each). Deterministic; standard library only.
"""

import struct
import sys
from pathlib import Path


def hdr_header(width, height):
    return b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (height, width)


def rle_row(texels):
    """One run-length encoded row: texels are (r, g, b, e) tuples; runs of 3+ equal bytes, else literals."""
    width = len(texels)
    out = bytearray([2, 2, width >> 8, width & 0xFF])
    for k in range(4):
        x = 0
        while x < width:
            run = 1
            while x + run < width and run < 127 and texels[x + run][k] == texels[x][k]:
                run += 1
            if run >= 3:
                out += bytes([128 + run, texels[x][k]])
                x += run
            else:
                n = min(width - x, 2)
                out += bytes([n] + [texels[x + i][k] for i in range(n)])
                x += n
    return bytes(out)


def sky_texel(x, y, width, height):
    if abs(x - width // 3) <= 1 and abs(y - height // 4) <= 1:
        return (200, 190, 180, 145)  # a sun: ~1e4
    return (100 + y * 100 // height, 120, 200 - y * 100 // height, 128)


def hdr_flat(width, height):
    body = b"".join(bytes(sky_texel(x, y, width, height)) for y in range(height) for x in range(width))
    return hdr_header(width, height) + body


def hdr_rle(width, height):
    return hdr_header(width, height) + b"".join(
        rle_row([sky_texel(x, y, width, height) for x in range(width)]) for y in range(height))


def attribute(name, kind, value):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value


def exr(width, height, channels, pixel, kind=1):
    """Uncompressed scanline EXR; pixel(x, y, channel) -> float; kind 1 half, 2 float."""
    names = sorted(channels)
    chlist = b"".join(n.encode() + b"\0" + struct.pack("<iB3xii", kind, 0, 1, 1) for n in names) + b"\0"
    box = struct.pack("<iiii", 0, 0, width - 1, height - 1)
    header = b"".join([
        attribute("channels", "chlist", chlist),
        attribute("compression", "compression", b"\0"),
        attribute("dataWindow", "box2i", box),
        attribute("displayWindow", "box2i", box),
        attribute("lineOrder", "lineOrder", b"\0"),
        attribute("pixelAspectRatio", "float", struct.pack("<f", 1.0)),
        attribute("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0)),
        attribute("screenWindowWidth", "float", struct.pack("<f", 1.0)),
    ]) + b"\0"
    fmt = "<e" if kind == 1 else "<f"
    lines = []
    for y in range(height):
        data = b"".join(struct.pack(fmt, pixel(x, y, n)) for n in names for x in range(width))
        lines.append(struct.pack("<ii", y, len(data)) + data)
    start = 8 + len(header) + 8 * height
    offsets, at = [], start
    for line in lines:
        offsets.append(at)
        at += len(line)
    return b"\x76\x2f\x31\x01" + struct.pack("<i", 2) + header + struct.pack("<%dQ" % height, *offsets) + b"".join(lines)


def sky(x, y, c):
    return {"R": 1.0 + y, "G": 0.5 + x * 0.1, "B": 2.0, "Y": 1.5, "A": 1.0, "Z": 3.0}[c]


def seeds():
    bright = lambda x, y, c: 1e5 if (x, y) == (1, 1) else (1e7 if (x, y) == (2, 1) else sky(x, y, c))
    return {
        "good-flat.hdr": hdr_flat(8, 4),
        "good-rle.hdr": hdr_rle(32, 16),
        "good-large.hdr": hdr_rle(130, 65),  # over the fuzzers' 64-wide cap: downsampled
        "bad-declares-16384x8192.hdr": (hdr_header(16384, 8192) + b"\0" * 56)[:56],
        "bad-truncated.hdr": hdr_rle(32, 16)[:-10],  # past the least size: ends inside the last row
        "bad-run-past-row.hdr": hdr_header(16, 1) + bytes([2, 2, 0, 16, 128 + 20, 1]),
        "bad-header.hdr": b"#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n\0\0\0\0",
        "clamp-exponent-255.hdr": hdr_header(8, 4) + b"\xff\xff\xff\xff" * 2 + bytes(sky_texel(0, 0, 8, 4)) * 30,
        "good-half-rgb.exr": exr(8, 4, ["R", "G", "B", "A"], sky),
        "good-float-rgb.exr": exr(8, 4, ["R", "G", "B"], sky, kind=2),
        "good-luminance.exr": exr(8, 4, ["Y"], sky),
        "good-large.exr": exr(130, 65, ["R", "G", "B"], sky),
        "clamp-float-above-half.exr": exr(4, 2, ["R", "G", "B"], bright, kind=2),
        "bad-no-rgb.exr": exr(4, 2, ["A", "Z"], sky),
        "bad-truncated.exr": exr(8, 4, ["R", "G", "B"], sky)[:-40],
    }


def main():
    out = Path(sys.argv[1] if len(sys.argv) > 1 else "fuzz/seeds/environment")
    out.mkdir(parents=True, exist_ok=True)
    for name, data in seeds().items():
        (out / name).write_bytes(data)


if __name__ == "__main__":
    main()
