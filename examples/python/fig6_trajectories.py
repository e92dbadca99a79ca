#!/usr/bin/python3
"""Figure 6 of the paper with matplotlib: the slice z = 0 of three blended points, the surface's
contour, and the eq.-7 trajectories that carry evenly spaced surface points to primitive C's
own L = 0 circle (straight where C acts alone, bent through the blends).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/fig6_trajectories.py -o fig6.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import blobtex  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="fig6.png")
    parser.add_argument("--primitive", default="C")
    parser.add_argument("--trajectories", type=int, default=48)
    args = parser.parse_args()

    scene = blobtex.Scene.example("fig6")
    # The field on the slice z = 0, and its iso contour: the surface's trace in the plane.
    xs, ys = np.linspace(-4.5, 4.5, 361), np.linspace(-3.5, 3.5, 281)
    gx, gy = np.meshgrid(xs, ys)
    grid = np.column_stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)])
    field = scene.field(grid).reshape(gx.shape)

    fig, ax = plt.subplots(figsize=(9, 7))
    ax.contourf(gx, gy, field, levels=[scene.iso, field.max() + 1], colors=["#eef0f8"])
    contour = ax.contour(gx, gy, field, levels=[scene.iso], colors="black", linewidths=1.2)

    # Evenly spaced points along the contour, moved exactly onto the surface.
    outline = max(contour.allsegs[0], key=len)
    steps = np.linalg.norm(np.diff(outline, axis=0), axis=1)
    along = np.concatenate([[0], np.cumsum(steps)])
    at = np.linspace(0, along[-1], args.trajectories, endpoint=False)
    starts = np.column_stack([np.interp(at, along, outline[:, 0]),
                              np.interp(at, along, outline[:, 1]), np.zeros(len(at))])
    surface, ok = scene.project_with_status(starts)
    surface = surface[ok]

    c = scene.primitive_names.index(args.primitive)
    weights = scene.weights(surface)[:, c]
    uv = scene.uv(surface, args.primitive)
    for p, w, method in zip(surface, weights, uv.method):
        if w <= 0:
            continue  # C does not reach this part of the surface
        path = scene.trajectory(p, args.primitive)
        bent = method == "trajectory"
        ax.plot(path[:, 0], path[:, 1], color="#d03030" if bent else "#909090",
                linewidth=1.4 if bent else 0.9)
        ax.plot(*p[:2], "o", color="black", markersize=2.5)

    # The skeletons and C's L = 0 boundary (its support circle, dist = R).
    model = scene.to_dict()["model"]["blend"]
    for node in model:
        point = node["point"]
        ax.plot(*point["center"][:2], "+", color="#2040c0", markersize=10)
        ax.annotate(point["name"], point["center"][:2], textcoords="offset points",
                    xytext=(6, 6), color="#2040c0")
        if point["name"] == args.primitive:
            ax.add_patch(plt.Circle(point["center"][:2], point["radius"], fill=False,
                                    linestyle="--", color="#2040c0"))
    ax.set_aspect("equal")
    ax.set_xlim(xs[0], xs[-1])
    ax.set_ylim(ys[0], ys[-1])
    ax.set_title(f"Eq.-7 trajectories to {args.primitive}'s L = 0 surface "
                 "(red: bent through the blend, grey: straight)")
    fig.savefig(args.output, dpi=110, bbox_inches="tight")
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
