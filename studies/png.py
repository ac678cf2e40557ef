"""Smaller PNG figures: gnuplot's cairo PNGs hold a few thousand colours (anti-aliased
edges) in 24/32-bit pixels; an indexed image of the 256 most frequent colours, every
other colour mapped to its nearest palette entry, draws the same plot in a fraction of
the bytes.  Standard library only (zlib); 8-bit RGB/RGBA, non-interlaced input.

Functions only; run as `python3 -m studies.png FILE...` (rewrites each file in place).
"""
import collections
import struct
import sys
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"
PALETTE_SIZE = 256  # the most an 8-bit indexed PNG holds


def chunks(data):
    """(type, payload) of every chunk of a PNG byte string."""
    if data[:8] != SIGNATURE:
        raise ValueError("not a PNG file")
    i = 8
    while i < len(data):
        (n,) = struct.unpack(">I", data[i:i + 4])
        yield data[i + 4:i + 8], data[i + 8:i + 8 + n]
        i += 12 + n


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def decode(data):
    """(width, height, channels, rows): rows are bytearrays of width × channels bytes."""
    idat = b""
    for kind, body in chunks(data):
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace:
                raise ValueError(f"unsupported PNG (bit depth {depth}, colour type {ctype}, interlace {interlace})")
        elif kind == b"IDAT":
            idat += body
    ch = 3 if ctype == 2 else 4
    raw = zlib.decompress(idat)
    stride = w * ch
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if f == 1:
            for x in range(ch, stride):
                line[x] = (line[x] + line[x - ch]) & 255
        elif f == 2:
            for x in range(stride):
                line[x] = (line[x] + prev[x]) & 255
        elif f == 3:
            for x in range(stride):
                left = line[x - ch] if x >= ch else 0
                line[x] = (line[x] + ((left + prev[x]) >> 1)) & 255
        elif f == 4:
            for x in range(stride):
                left = line[x - ch] if x >= ch else 0
                up_left = prev[x - ch] if x >= ch else 0
                line[x] = (line[x] + _paeth(left, prev[x], up_left)) & 255
        elif f != 0:
            raise ValueError(f"bad PNG filter type {f}")
        rows.append(line)
        prev = line
    return w, h, ch, rows


def _chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)


def encode_indexed(w, h, palette, index_rows, alpha=None):
    """An 8-bit indexed PNG: palette [(r, g, b)], index_rows bytes per row, alpha [a] or None."""
    raw = b"".join(b"\x00" + bytes(r) for r in index_rows)
    out = SIGNATURE + _chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 3, 0, 0, 0))
    out += _chunk(b"PLTE", b"".join(bytes(c) for c in palette))
    if alpha is not None and any(a != 255 for a in alpha):
        out += _chunk(b"tRNS", bytes(alpha))
    return out + _chunk(b"IDAT", zlib.compress(raw, 9)) + _chunk(b"IEND", b"")


def quantize(pixels):
    """Palette (the PALETTE_SIZE most frequent pixel values) and the index of every value."""
    counts = collections.Counter(pixels)
    palette = [p for p, _ in counts.most_common(PALETTE_SIZE)]
    index = {p: k for k, p in enumerate(palette)}
    for p in counts:
        if p not in index:  # nearest palette entry in squared channel distance
            index[p] = min(range(len(palette)), key=lambda k: sum((a - b) ** 2 for a, b in zip(p, palette[k])))
    return palette, index


def shrink_bytes(data):
    """The indexed PNG of a PNG byte string (exact when it has at most 256 colours)."""
    w, h, ch, rows = decode(data)
    pix_rows = [[tuple(r[x:x + ch]) for x in range(0, w * ch, ch)] for r in rows]
    palette, index = quantize([p for r in pix_rows for p in r])
    idx_rows = [bytes(index[p] for p in r) for r in pix_rows]
    rgb = [p[:3] for p in palette]
    alpha = [p[3] for p in palette] if ch == 4 else None
    return encode_indexed(w, h, rgb, idx_rows, alpha)


def shrink(path):
    """Rewrites the PNG at path as an indexed PNG when that is smaller; returns (before, after) bytes."""
    data = open(path, "rb").read()
    if any(kind == b"PLTE" for kind, _ in chunks(data)):
        return len(data), len(data)  # already indexed
    small = shrink_bytes(data)
    if len(small) < len(data):
        open(path, "wb").write(small)
        return len(data), len(small)
    return len(data), len(data)


def main(argv):
    """Shrinks every PNG named in argv[1:]."""
    for p in argv[1:]:
        a, b = shrink(p)
        print(f"{p}: {a} -> {b} bytes")


if __name__ == "__main__":
    main(sys.argv)
