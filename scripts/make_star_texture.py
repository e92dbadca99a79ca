#!/usr/bin/env python3
"""Writes examples/textures/star.png, the coffee cup's texture (Figure 8): a band of stars.

Five-pointed red stars on cream, five around (u) alternating large and small in two rows, between
a navy band at the rim (v = 1, the image's top) and one at the foot. 3:1, as the cup's body is
about three times as far around as it is tall. Edges are anti-aliased by 4 × 4 supersampling.
Standard library only: python3 scripts/make_star_texture.py
"""
import os

from make_fig7_texture import inside_star, write_png

W, H = 768, 256
CREAM = (240, 230, 204)
STAR = (186, 34, 40)
BAND = (28, 42, 92)
AROUND = 5  # large stars around the cup, with as many small ones between them


def colour_at(x, y):
    if y < 22 or y > H - 22:
        return BAND
    if y < 30 or y > H - 30:
        return CREAM
    cell = W / AROUND
    for k in range(AROUND + 1):  # k = AROUND repeats the first at the right edge: u wraps
        if inside_star(x, y, (k + 0.5) * cell, H / 2 + 10, 72, 29):
            return STAR
        if inside_star(x, y, k * cell, H / 2 - 46, 30, 12):
            return STAR
    return CREAM


def main():
    samples = 4
    pixels = []
    for y in range(H):
        row = []
        for x in range(W):
            acc = [0, 0, 0]
            for sy in range(samples):
                for sx in range(samples):
                    c = colour_at(x + (sx + 0.5) / samples, y + (sy + 0.5) / samples)
                    for i in range(3):
                        acc[i] += c[i]
            row.append(tuple(round(a / samples**2) for a in acc))
        pixels.append(row)
    out = os.path.join(os.path.dirname(__file__), "..", "examples", "textures", "star.png")
    png = write_png(out, pixels)
    print(f"wrote {os.path.normpath(out)} ({len(png)} bytes)")


if __name__ == "__main__":
    main()
