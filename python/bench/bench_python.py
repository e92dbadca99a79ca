#!/usr/bin/python3
"""The Python module's benchmark: is `import blobtex` as fast as the C++ core?

The default scene (Figure 7(c): a line blended with a point) is written to a file; 10^6 points
uniform in its supports' box and 10^5 points on its surface are written to float64 files. On
exactly those points, in one run:
  - `blobtex bench queries FILE` (a separate process) times the C++ core's field and (u, v);
  - the module times scene.field and scene.uv on the same scene file and points;
  - eq. 2 written in vectorised NumPy over both primitives times the field (and is checked
    against scene.field to 1e-12).
Reported: the best of --rounds for each, and the ratios the targets are stated in.

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench/bench_python.py \
        --cli build/release/blobtex --json docs/bench-python.json
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

import blobtex


def best_seconds(rounds, run):
    best = float("inf")
    for _ in range(rounds):
        start = time.perf_counter()
        run()
        best = min(best, time.perf_counter() - start)
    return best


def soft(s):
    """Eq. 2 at s = r^2/R^2, (1 - 4s/9)(1 - s)^2 inside the support."""
    return np.where(s < 1, (1 - 4 * s / 9) * (1 - s) ** 2, 0.0)


def numpy_field(points, line, point):
    """Eq. 1 over the default scene's two primitives, in NumPy: the reference a user would write."""
    a, b = np.array(line["from"], float), np.array(line["to"], float)
    ab = b - a
    t = np.clip((points - a) @ ab / (ab @ ab), 0, 1)
    d2_line = np.sum((points - a - t[:, None] * ab) ** 2, axis=1)
    d2_point = np.sum((points - np.array(point["center"], float)) ** 2, axis=1)
    return soft(d2_line / line["radius"] ** 2) + soft(d2_point / point["radius"] ** 2)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", default="build/release/blobtex")
    parser.add_argument("--points", type=int, default=10**6)
    parser.add_argument("--surface-points", type=int, default=10**5)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 0],
                        help="thread counts to run both at (0: all cores)")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--json", help="write the results here too")
    args = parser.parse_args()

    work = pathlib.Path(tempfile.mkdtemp(prefix="blobtex-bench-python-"))
    scene_file = work / "default.yaml"
    scene_file.write_text(blobtex.Scene.example().to_yaml())
    scene = blobtex.Scene.load(scene_file)
    rng = np.random.default_rng(2026)
    lo, hi = np.array(scene.bounds[0]), np.array(scene.bounds[1])
    points = rng.uniform(lo, hi, (args.points, 3))
    starts = rng.uniform(lo + 0.2 * (hi - lo), hi - 0.2 * (hi - lo), (2 * args.surface_points, 3))
    surface, ok = scene.project_with_status(starts)
    surface = np.ascontiguousarray(surface[ok][: args.surface_points])
    points.tofile(work / "points.f64")
    surface.tofile(work / "surface.f64")

    model = scene.to_dict()["model"]["blend"]
    line = next(p["line"] for p in model if "line" in p)
    point = next(p["point"] for p in model if "point" in p)
    reference = numpy_field(points, line, point)
    np.testing.assert_allclose(scene.field(points), reference, rtol=0, atol=1e-12)
    t_numpy = best_seconds(args.rounds, lambda: numpy_field(points, line, point))

    results = {"date": time.strftime("%Y-%m-%d"), "cores": os.cpu_count(),
               "field_points": len(points), "uv_points": len(surface),
               "numpy_field_seconds": t_numpy, "runs": []}
    print(f"field, {len(points)} points: NumPy eq. 2 {t_numpy:.4f} s (one thread)")
    for threads in args.threads:
        cpp_json = work / f"cpp-{threads}.json"
        subprocess.run([args.cli, "bench", "queries", str(scene_file), "--points",
                        str(work / "points.f64"), "--surface-points", str(work / "surface.f64"),
                        "--threads", str(threads), "--rounds", str(args.rounds), "--json",
                        str(cpp_json)], check=True, stderr=subprocess.DEVNULL)
        cpp = json.loads(cpp_json.read_text())
        t_field = best_seconds(args.rounds, lambda: scene.field(points, threads=threads))
        run = {"threads": threads, "python_field_seconds": t_field,
               "cpp_field_seconds": len(points) / cpp["field_points_per_second"], "uv": {}}
        run["field_speedup_over_numpy"] = t_numpy / t_field
        run["field_python_over_cpp"] = t_field / run["cpp_field_seconds"]
        for name in scene.primitive_names:
            t_uv = best_seconds(args.rounds, lambda: scene.uv(surface, name, threads=threads))
            t_cpp = len(surface) / cpp["uv_points_per_second"][name]
            run["uv"][name] = {"python_seconds": t_uv, "cpp_seconds": t_cpp,
                               "python_over_cpp": t_uv / t_cpp}
        results["runs"].append(run)
        label = "all cores" if threads == 0 else f"{threads} thread(s)"
        print(f"{label}:")
        print(f"  scene.field  {t_field:.4f} s  {t_numpy / t_field:6.1f}x NumPy (target >= 30); "
              f"C++ core {run['cpp_field_seconds']:.4f} s, python/C++ "
              f"{run['field_python_over_cpp']:.3f} (target <= 1.5)")
        for name, r in run["uv"].items():
            print(f"  uv of {name:6s} python {r['python_seconds']:.4f} s, C++ "
                  f"{r['cpp_seconds']:.4f} s, python/C++ {r['python_over_cpp']:.3f} "
                  "(target <= 1.2)")
    trajectories = {name: int(np.sum(scene.uv(surface, name).method == "trajectory"))
                    for name in scene.primitive_names}
    results["uv_trajectories"] = trajectories
    print(f"uv points that follow a trajectory: {trajectories}")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(results, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
