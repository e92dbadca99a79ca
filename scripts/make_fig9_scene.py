#!/usr/bin/env python3
"""Prints the model of Figure 9's Murex seashell: the `fig9` built-in example's `model:` section.

The shell is self-similar: one group of three tube segments with its spikes and bumps, repeated
15 times under a similarity `step` (turn 120° about the y axis and grow by g³). The group's
points lie on the logarithmic (conical) helix p(k) = g^k · (r0 cos 40k°, -h r0, -r0 sin 40k°),
k = 0 … 3, so that copy i continues copy i - 1 exactly; this script only computes that group's
coordinates and the canal's (placed at the body whorl, k = 45). Run it and paste the output
under the scene's header in src/io/examples.cpp:  python3 scripts/make_fig9_scene.py
"""
import math

R0 = 0.1  # the first segment's distance from the axis
HEIGHT = 2.1  # drop per unit distance from the axis: a tall spire
TURN = 40.0  # degrees per segment: 9 segments a whorl, 3 varices (copies) a whorl
COPIES = 15  # 5 whorls
G = math.exp(math.log(16) / (3 * COPIES))  # growth per segment: 16 times over the shell
TUBE = 1.1  # support radius of the tube per unit distance from the axis (surface at ~0.55)


def p(k):
    a, s = math.radians(TURN * k), G**k
    return (R0 * s * math.cos(a), -HEIGHT * R0 * s, -R0 * s * math.sin(a))


def scale(k):
    return R0 * G**k


def vec(v):
    return "[%s]" % ", ".join("%.4g" % (0.0 if abs(x) < 1e-12 else x) for x in v)


def add(a, b, t=1.0):
    return tuple(x + t * y for x, y in zip(a, b))


def unit(v):
    n = math.sqrt(sum(x * x for x in v))
    return tuple(x / n for x in v)


def radial(q):  # away from the shell's axis
    return unit((q[0], 0.0, q[2]))


def main():
    print("model:")
    print("  controlled:")
    print("    neighbours: chain")
    print("    children:")
    print("      - repeat:")
    print("          count: %d" % COPIES)
    print("          step: {rotate: {axis: [0, 1, 0], degrees: %g}, scale: %.6g}" %
          (3 * TURN, G**3))
    print("          child:")
    print("            blend:")
    print("              width: 0.5")
    print("              children:")
    print("                - blend:")
    print("                    name: whorl")
    print("                    mapping: zonenschein-global")
    print("                    texture: shell")
    print("                    children:")
    for k in range(3):
        print("                      - line: {name: tube%d, from: %s, to: %s, radius: %.4g}" %
              (k, vec(p(k)), vec(p(k + 1)), TUBE * scale(k + 0.5)))
    # A varix: three spikes at the group's start, up, out and down from the tube.
    q, r = p(0.15), scale(0.15)
    for name, up, length, base in (("shoulder", 0.45, 2.1, 0.40), ("spike", -0.1, 1.6, 0.34),
                                   ("keel", -0.7, 1.2, 0.30)):
        d = unit(add(radial(q), (0, 1, 0), up))
        start = add(add(q, (0, up * 0.3 * r, 0)), d, 0.25 * r)
        print("                - cone: {name: %s, from: %s, to: %s, radius_from: %.4g, "
              "radius_to: %.4g, texture: horn}" %
              (name, vec(start), vec(add(q, d, length * r)), base * r, 0.07 * r))
    # Bumps between the varices, above and below the tube's equator.
    for k in (1.5, 2.3):
        q, r = p(k), scale(k)
        for up, side in ((0.35, "u"), (-0.3, "d")):
            d = unit(add(radial(q), (0, 1, 0), up))
            print("                - point: {name: knob%d%s, center: %s, radius: %.4g, "
                  "texture: horn}" % (int(k * 10), side, vec(add(q, d, 0.6 * r)), 0.3 * r))
    # The siphonal canal, below the body whorl's last segment: the chain's last child, so it
    # blends with the last copy only.
    k = 3 * COPIES
    q, r = p(k), scale(k)
    start = add((0, q[1], 0), radial(q), 0.35 * r)
    end = add(add(start, (0, -1, 0), 2.3 * r), radial(q), 0.25 * r)
    print("      - cone: {name: canal, from: %s, to: %s, radius_from: %.4g, radius_to: %.4g, "
          "texture: horn}" % (vec(start), vec(end), 0.62 * r, 0.16 * r))


if __name__ == "__main__":
    main()
