"""studies.png: an image of at most 256 colours survives the indexed re-encoding exactly."""
import os
import struct
import tempfile
import unittest
import zlib

from studies import png


def rgb_png(w, h, pixel, filt=0):
    """A truecolour PNG whose pixel (x, y) is pixel(x, y); every row with filter `filt` (0 or 1)."""
    raw = b""
    for y in range(h):
        row = b"".join(bytes(pixel(x, y)) for x in range(w))
        if filt == 1:  # Sub: each byte minus the byte 3 to its left
            row = bytes((row[i] - (row[i - 3] if i >= 3 else 0)) & 255 for i in range(len(row)))
        raw += bytes([filt]) + row
    return (png.SIGNATURE + png._chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
            + png._chunk(b"IDAT", zlib.compress(raw)) + png._chunk(b"IEND", b""))


def indexed_pixels(data):
    """The RGB triples of an indexed PNG (filter 0 rows, as encode_indexed writes)."""
    w = h = None
    pal, idat = None, b""
    for kind, body in png.chunks(data):
        if kind == b"IHDR":
            w, h = struct.unpack(">II", body[:8])
        elif kind == b"PLTE":
            pal = [tuple(body[i:i + 3]) for i in range(0, len(body), 3)]
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    return [[pal[raw[y * (w + 1) + 1 + x]] for x in range(w)] for y in range(h)]


class Png(unittest.TestCase):
    def test_few_colours_round_trip_exactly(self):
        colour = lambda x, y: (255, 0, 0) if (x + y) % 3 == 0 else ((0, 0, 255) if x % 2 else (255, 255, 255))
        for filt in (0, 1):
            data = rgb_png(12, 7, colour, filt)
            w, h, ch, rows = png.decode(data)
            self.assertEqual((w, h, ch), (12, 7, 3))
            out = indexed_pixels(png.shrink_bytes(data))
            self.assertEqual(out, [[colour(x, y) for x in range(12)] for y in range(7)])

    def test_many_colours_map_to_the_nearest_entry(self):
        # 300 grey levels > 256: each pixel moves by at most a few grey steps
        grey = lambda x, y: ((x * 7 + y) % 300 * 255 // 299,) * 3
        data = rgb_png(40, 20, grey)
        out = indexed_pixels(png.shrink_bytes(data))
        worst = max(abs(out[y][x][0] - grey(x, y)[0]) for y in range(20) for x in range(40))
        self.assertLessEqual(worst, 2)

    def test_shrink_rewrites_only_when_smaller(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "a.png")
            open(p, "wb").write(rgb_png(64, 64, lambda x, y: (255, 255, 255) if x != y else (0, 0, 0)))
            before, after = png.shrink(p)
            self.assertLess(after, before)
            self.assertEqual(os.path.getsize(p), after)
            self.assertEqual(png.shrink(p), (after, after))  # already indexed: left alone


if __name__ == "__main__":
    unittest.main()
