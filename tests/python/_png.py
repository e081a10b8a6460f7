"""A minimal PNG reader (8-bit gray or RGB, not interlaced) for the vision tests: the
standard library has no image decoder, and the tests must run without numpy too."""

import struct
import zlib


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def read_png(path):
    """(width, height, channels, bytearray of rows) of an 8-bit gray or RGB PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("%s: not a PNG file" % path)
    pos, idat = 8, []
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat.append(chunk)
        pos += 12 + length
    if depth != 8 or color not in (0, 2) or interlace:
        raise ValueError("%s: only 8-bit gray or RGB, non-interlaced PNGs are read" % path)
    channels = 1 if color == 0 else 3
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    out = bytearray(stride * height)
    prev = bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        row = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if kind == 2:
            row = bytearray((r + p) & 255 for r, p in zip(row, prev))
        elif kind in (1, 3, 4):
            for x in range(stride):
                a = row[x - channels] if x >= channels else 0
                if kind == 1:
                    row[x] = (row[x] + a) & 255
                elif kind == 3:
                    row[x] = (row[x] + ((a + prev[x]) >> 1)) & 255
                else:
                    c = prev[x - channels] if x >= channels else 0
                    row[x] = (row[x] + _paeth(a, prev[x], c)) & 255
        out[y * stride:(y + 1) * stride] = row
        prev = row
    return width, height, channels, out
