#!/usr/bin/env python3
"""Writes examples/textures/fig7.png, the Figure 7 texture: a grid, a star and letters.

The pattern is chosen to show distortion: grid lines show stretch and shear, the star's
straight edges show bending, and the letters show orientation. The image is mirrored left to
right: blobtex's u = atan2(z, x)/2π runs clockwise seen from +y, i.e. right to left on the side
of a primitive that faces +z, so mirrored letters read correctly on the model.
Standard library only (zlib + struct), so it runs anywhere: python3 scripts/make_fig7_texture.py
"""
import math
import os
import struct
import zlib

W, H = 512, 256
BACKGROUND = (236, 232, 214)
GRID = (70, 70, 80)
STAR = (200, 40, 40)
LETTERS = (30, 60, 150)

# 5x7 bitmap glyphs, top row first.
FONT = {
    "B": ["11110", "10001", "10001", "11110", "10001", "10001", "11110"],
    "L": ["10000", "10000", "10000", "10000", "10000", "10000", "11111"],
    "O": ["01110", "10001", "10001", "10001", "10001", "10001", "01110"],
    "T": ["11111", "00100", "00100", "00100", "00100", "00100", "00100"],
    "E": ["11111", "10000", "10000", "11110", "10000", "10000", "11111"],
    "X": ["10001", "10001", "01010", "00100", "01010", "10001", "10001"],
    "U": ["10001", "10001", "10001", "10001", "10001", "10001", "01110"],
    "V": ["10001", "10001", "10001", "10001", "01010", "01010", "00100"],
}


def inside_star(x, y, cx, cy, outer, inner):
    """Whether (x, y) is inside a five-pointed star (point up) centred at (cx, cy)."""
    angle = math.atan2(cy - y, x - cx)  # image y grows downwards
    r = math.hypot(x - cx, y - cy)
    sector = 2 * math.pi / 10
    a = (angle - math.pi / 2) % (2 * sector)
    # Distance to the star's edge along this angle: interpolate between a tip and a notch
    # along the straight edge joining them.
    t = a / sector if a <= sector else (2 * sector - a) / sector
    tip = (outer, 0.0)
    notch = (inner * math.cos(sector), inner * math.sin(sector))
    # Ray at angle t*sector from the tip direction meets the edge tip-notch.
    theta = t * sector
    dx, dy = math.cos(theta), math.sin(theta)
    ex, ey = notch[0] - tip[0], notch[1] - tip[1]
    denom = dx * ey - dy * ex
    s = (tip[0] * ey - tip[1] * ex) / denom
    return r <= s


def draw_text(pixels, text, x0, y0, scale):
    for k, ch in enumerate(text):
        glyph = FONT[ch]
        for row, bits in enumerate(glyph):
            for col, bit in enumerate(bits):
                if bit != "1":
                    continue
                for yy in range(scale):
                    for xx in range(scale):
                        x = x0 + (k * 6 + col) * scale + xx
                        y = y0 + row * scale + yy
                        if 0 <= x < W and 0 <= y < H:
                            pixels[y][x] = LETTERS


def write_png(path, pixels):
    """Writes rows of (r, g, b) bytes as an 8-bit RGB PNG; returns the file's bytes."""
    raw = b"".join(b"\x00" + bytes(c for p in row for c in p) for row in pixels)

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    height, width = len(pixels), len(pixels[0])
    png = (b"\x89PNG\r\n\x1a\n" +
           chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
           chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)
    return png


def main():
    pixels = [[BACKGROUND] * W for _ in range(H)]
    for y in range(H):
        for x in range(W):
            if x % 32 in (0, 1) or (y + 16) % 32 in (0, 1):  # no line on the top and bottom rows
                pixels[y][x] = GRID
    for y in range(H):
        for x in range(W):
            if inside_star(x + 0.5, y + 0.5, W / 2, H / 2, 92, 38):
                pixels[y][x] = STAR
    draw_text(pixels, "BLOB", 40, 100, 6)
    draw_text(pixels, "TEX", 340, 100, 6)
    draw_text(pixels, "UV", 8, 8, 3)
    pixels = [row[::-1] for row in pixels]  # mirrored: see the docstring
    out = os.path.join(os.path.dirname(__file__), "..", "examples", "textures", "fig7.png")
    png = write_png(out, pixels)
    print(f"wrote {os.path.normpath(out)} ({len(png)} bytes)")


if __name__ == "__main__":
    main()
