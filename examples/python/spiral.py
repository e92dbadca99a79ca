#!/usr/bin/python3
"""A procedural model built in a loop: a spiral of blended points, growing along the turns,
textured with stripes that follow each point's own parametrization, rendered and written as a
PNG (and as a scene file that `blobtex render` renders the same).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/spiral.py -o spiral.png
"""

import argparse

import numpy as np

import blobtex as bt


def spiral(turns=3.0, count=70):
    points = []
    for i, t in enumerate(np.linspace(0, 2 * np.pi * turns, count)):
        grow = 1 + t / (2 * np.pi)
        center = [0.55 * grow * np.cos(t), 0.25 * t - 2.2, 0.55 * grow * np.sin(t)]
        points.append(bt.point(center, 0.35 + 0.06 * grow, name=f"bead{i}",
                               texture="bands" if i % 2 else "dots"))
    return bt.blend(points)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="spiral.png")
    parser.add_argument("--scene", help="also write the scene as YAML here")
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=480)
    parser.add_argument("--spp", type=int, default=4)
    args = parser.parse_args()

    scene = bt.Scene(
        spiral(),
        camera=bt.camera(auto=True, fov=35),
        lights=[bt.sun([-0.4, -1, -0.5], intensity=0.9, angle=3),
                bt.ambient_light(color=[0.6, 0.7, 0.85], intensity=0.35, occlusion=True)],
        ground=dict(height=-2.9, color="#c8c0b4"),
        textures={"bands": bt.stripes(count=6, axis="v", colors=["#e8c050", "#8a3020"]),
                  "dots": bt.checker(cells=[8, 4], colors=["#2a5a8a", "#e0e8f0"])})
    image, stats = scene.render(width=args.width, height=args.height, spp=args.spp)
    bt.write_image(args.output, image)
    if args.scene:
        with open(args.scene, "w") as f:
            f.write(scene.to_yaml())
    print(f"wrote {args.output}: {len(scene.primitive_names)} primitives, "
          f"{stats['seconds_total']:.2f} s, {stats['field_evaluations_per_ray']:.1f} "
          "field evaluations per ray")


if __name__ == "__main__":
    main()
