"""Minimal OpenEXR reading and writing with numpy, for the tools and tests that compare images
(there is no OpenEXR or OpenImageIO binding for the Python here). Scanline files only: NONE, ZIPS
and ZIP compression, HALF and FLOAT channels, which is what glint and POV-Ray write."""
import struct
import zlib
from pathlib import Path

import numpy as np

EXR_PIXEL_TYPES = {1: np.float16, 2: np.float32}  # HALF, FLOAT


def read_exr(path):
    """A scanline OpenEXR file's R, G and B as a float32 array (height, width, 3)."""
    data = Path(path).read_bytes()
    if data[:4] != b"\x76\x2f\x31\x01" or struct.unpack_from("<I", data, 4)[0] & 0x200:
        raise ValueError(f"{path}: not a scanline OpenEXR file")
    pos, attrs = 8, {}
    while data[pos] != 0:
        name_end = data.index(b"\0", pos)
        type_end = data.index(b"\0", name_end + 1)
        size = struct.unpack_from("<i", data, type_end + 1)[0]
        attrs[data[pos:name_end].decode()] = data[type_end + 5:type_end + 5 + size]
        pos = type_end + 5 + size
    pos += 1
    channels, raw, p = [], attrs["channels"], 0
    while raw[p] != 0:
        end = raw.index(b"\0", p)
        pixel_type = struct.unpack_from("<i", raw, end + 1)[0]
        if pixel_type not in EXR_PIXEL_TYPES:
            raise ValueError(f"{path}: EXR pixel type {pixel_type} is not read here")
        channels.append((raw[p:end].decode(), EXR_PIXEL_TYPES[pixel_type]))
        p = end + 17
    compression = attrs["compression"][0]
    lines_per_chunk = {0: 1, 2: 1, 3: 16}.get(compression)
    if lines_per_chunk is None:
        raise ValueError(f"{path}: EXR compression {compression} is not read here")
    x0, y0, x1, y1 = struct.unpack("<4i", attrs["dataWindow"])
    w, h = x1 - x0 + 1, y1 - y0 + 1
    out = {name: np.zeros((h, w), np.float32) for name, _ in channels}
    row_bytes = w * sum(np.dtype(t).itemsize for _, t in channels)
    for offset in struct.unpack_from(f"<{(h + lines_per_chunk - 1) // lines_per_chunk}Q", data, pos):
        y, size = struct.unpack_from("<ii", data, offset)
        n = min(lines_per_chunk, y1 + 1 - y)
        block = data[offset + 8:offset + 8 + size]
        if compression != 0 and size < n * row_bytes:
            block = unzip_exr(block)
        q = 0
        for line in range(n):
            for name, dtype in channels:
                values = np.frombuffer(block, dtype, w, q)
                out[name][y - y0 + line] = values
                q += values.nbytes
    return np.dstack([out[c] for c in ("R", "G", "B")])


def unzip_exr(block):
    """Undoes EXR's ZIP coding: inflate, undo the byte predictor, re-interleave the two halves."""
    t = np.frombuffer(zlib.decompress(block), np.uint8).astype(np.int64)
    t[1:] -= 128
    t = (np.cumsum(t) & 0xFF).astype(np.uint8)
    half = (len(t) + 1) // 2
    b = np.empty_like(t)
    b[0::2], b[1::2] = t[:half], t[half:]
    return b.tobytes()


def write_exr(path, rgb):
    """rgb (height, width, 3) as an uncompressed float OpenEXR file."""
    h, w, _ = rgb.shape
    def attr(name, kind, value):
        return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value
    chlist = b"".join(c.encode() + b"\0" + struct.pack("<iB3xii", 2, 0, 1, 1) for c in "BGR") + b"\0"
    window = struct.pack("<4i", 0, 0, w - 1, h - 1)
    header = b"".join([b"\x76\x2f\x31\x01", struct.pack("<I", 2),
                       attr("channels", "chlist", chlist),
                       attr("compression", "compression", b"\0"),
                       attr("dataWindow", "box2i", window),
                       attr("displayWindow", "box2i", window),
                       attr("lineOrder", "lineOrder", b"\0"),
                       attr("pixelAspectRatio", "float", struct.pack("<f", 1)),
                       attr("screenWindowCenter", "v2f", struct.pack("<2f", 0, 0)),
                       attr("screenWindowWidth", "float", struct.pack("<f", 1)), b"\0"])
    line_bytes = 8 + 3 * 4 * w
    start = len(header) + 8 * h
    offsets = struct.pack(f"<{h}Q", *(start + y * line_bytes for y in range(h)))
    planar = np.ascontiguousarray(rgb[:, :, ::-1].astype("<f4").transpose(0, 2, 1))  # per line: B, G, R
    lines = b"".join(struct.pack("<ii", y, line_bytes - 8) + planar[y].tobytes() for y in range(h))
    Path(path).write_bytes(header + offsets + lines)
