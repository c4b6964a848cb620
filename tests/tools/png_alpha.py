"""Reads the alpha channel of the 8-bit RGBA PNGs flythrough writes (Python standard library only).

    from png_alpha import read_alpha, alpha_box
    width, height, alpha = read_alpha("out/frame_00000.png")   # alpha: list of bytes rows
    box = alpha_box(width, height, alpha)                        # (x0, y0, x1, y1) or None

Used by tests/app/orbit_coverage.py and tests/defaultscene/check_path_coverage.py to measure how
much of a frame rendered with --background transparent the scene covers.
"""

import struct
import zlib


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def read_alpha(path):
    """(width, height, rows of alpha bytes) of an 8-bit RGBA, non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    offset, idat, header = 8, [], None
    while offset < len(data):
        size, kind = struct.unpack_from(">I4s", data, offset)
        body = data[offset + 8:offset + 8 + size]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        offset += 12 + size
    width, height, depth, color, _, _, interlace = header
    if depth != 8 or color != 6 or interlace != 0:
        raise ValueError(f"{path}: expected 8-bit RGBA, not interlaced (depth {depth}, color type {color})")
    raw = zlib.decompress(b"".join(idat))
    stride, bpp = width * 4, 4
    previous = bytearray(stride)
    rows = []
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            left = line[i - bpp] if i >= bpp else 0
            up, corner = previous[i], (previous[i - bpp] if i >= bpp else 0)
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                line[i] = (line[i] + _paeth(left, up, corner)) & 255
        rows.append(bytes(line[3::4]))
        previous = line
    return width, height, rows


def alpha_box(width, height, rows, threshold=0):
    """Bounding box (x0, y0, x1, y1), inclusive, of pixels with alpha > threshold; None if none."""
    xs, ys = [], []
    for y, row in enumerate(rows):
        hit = [x for x in range(width) if row[x] > threshold]
        if hit:
            ys.append(y)
            xs += (hit[0], hit[-1])
    return (min(xs), min(ys), max(xs), max(ys)) if ys else None


def covered_share(rows, threshold=0):
    """Share of pixels with alpha > threshold."""
    total = sum(len(row) for row in rows)
    return sum(1 for row in rows for a in row if a > threshold) / total
