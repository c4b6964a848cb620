"""Just enough PNG and OpenEXR reading for the Python module's tests, with no package beyond NumPy:
8-bit PNG (gray, RGB, RGBA; the five row filters) and scanline OpenEXR with ZIP or no compression
(what src/image writes: exr_io.cpp).

    rgb = read_png("out/frame_00045.png")             # uint8 (H, W, 3)
    z = read_exr("out/frame_00045.depth.exr")["Z"]    # float32 (H, W)
"""
import struct
import zlib

import numpy as np


def _unfilter(raw: bytes, width: int, height: int, bpp: int) -> np.ndarray:
    stride = width * bpp
    out = np.zeros((height, stride), dtype=np.uint8)
    prior = np.zeros(stride, dtype=np.int32)
    pos = 0
    for y in range(height):
        kind = raw[pos]
        row = np.frombuffer(raw, dtype=np.uint8, count=stride, offset=pos + 1).astype(np.int32)
        pos += 1 + stride
        if kind == 0:
            cur = row
        elif kind == 2:
            cur = (row + prior) & 255
        elif kind == 1:  # Sub: a running sum over pixels, per byte of the pixel
            cur = (np.cumsum(row.reshape(width, bpp), axis=0) & 255).reshape(stride)
        else:
            cur = row.copy()
            for i in range(stride):
                a = int(cur[i - bpp]) if i >= bpp else 0
                b = int(prior[i])
                if kind == 3:
                    cur[i] = (cur[i] + ((a + b) >> 1)) & 255
                else:  # 4: Paeth
                    c = int(prior[i - bpp]) if i >= bpp else 0
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                    cur[i] = (cur[i] + pred) & 255
        out[y] = cur
        prior = cur
    return out


def read_png(file) -> np.ndarray:
    data = open(file, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{file}: not a PNG"
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and interlace == 0, f"{file}: only 8-bit non-interlaced PNGs"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    channels = {0: 1, 2: 3, 6: 4, 4: 2}[color]
    rows = _unfilter(zlib.decompress(idat), width, height, channels)
    return rows.reshape(height, width, channels) if channels > 1 else rows.reshape(height, width)


def _read_header(data: bytes):
    assert struct.unpack("<I", data[:4])[0] == 20000630, "not an OpenEXR file"
    pos, attrs = 8, {}
    while data[pos] != 0:
        name_end = data.index(b"\0", pos)
        type_end = data.index(b"\0", name_end + 1)
        name, kind = data[pos:name_end].decode(), data[name_end + 1:type_end].decode()
        size = struct.unpack("<i", data[type_end + 1:type_end + 5])[0]
        attrs[name] = (kind, data[type_end + 5:type_end + 5 + size])
        pos = type_end + 5 + size
    return attrs, pos + 1


def _channels(value: bytes):
    channels, pos = [], 0
    while value[pos] != 0:
        end = value.index(b"\0", pos)
        kind = struct.unpack("<i", value[end + 1:end + 5])[0]
        channels.append((value[pos:end].decode(), kind))
        pos = end + 17
    return channels


def _unzip(block: bytes, raw_size: int) -> bytes:
    if len(block) == raw_size:  # stored: compression would not have made it smaller
        return block
    d = np.frombuffer(zlib.decompress(block), dtype=np.uint8).astype(np.int64)
    d[1:] -= 128  # undo the predictor: t[i] = t[i-1] + d[i] - 128 (mod 256)
    t = (np.cumsum(d) & 255).astype(np.uint8)
    half = (len(t) + 1) // 2
    out = np.empty_like(t)
    out[0::2], out[1::2] = t[:half], t[half:]
    return out.tobytes()


def read_exr(file) -> dict:
    data = open(file, "rb").read()
    attrs, pos = _read_header(data)
    xmin, ymin, xmax, ymax = struct.unpack("<iiii", attrs["dataWindow"][1])
    width, height = xmax - xmin + 1, ymax - ymin + 1
    compression = attrs["compression"][1][0]
    assert compression in (0, 3), f"{file}: only NO or ZIP compression"
    lines = 16 if compression == 3 else 1
    channels = _channels(attrs["channels"][1])
    sizes = {1: 2, 2: 4, 0: 4}
    dtypes = {1: np.float16, 2: np.float32, 0: np.uint32}
    chunks = (height + lines - 1) // lines
    offsets = struct.unpack(f"<{chunks}Q", data[pos:pos + 8 * chunks])
    planes = {name: np.zeros((height, width), dtype=dtypes[kind]) for name, kind in channels}
    for offset in offsets:
        y, size = struct.unpack("<ii", data[offset:offset + 8])
        rows = min(lines, ymax + 1 - y)
        raw_size = rows * width * sum(sizes[k] for _, k in channels)
        raw = _unzip(data[offset + 8:offset + 8 + size], raw_size) if compression == 3 else \
            data[offset + 8:offset + 8 + size]
        at = 0
        for r in range(rows):
            for name, kind in channels:
                n = width * sizes[kind]
                planes[name][y - ymin + r] = np.frombuffer(raw, dtype=dtypes[kind], count=width, offset=at)
                at += n
    return planes
