"""The module answers exactly as `blobtex probe` does, point by point (to 1e-12)."""

import json
import subprocess

import numpy as np
import pytest

import blobtex


def probe(cli, scene_arg, points, *extra):
    text = "\n".join(f"{x!r} {y!r} {z!r}" for x, y, z in points) + "\n"
    out = subprocess.run([cli, "probe", scene_arg, *extra], input=text, capture_output=True,
                         text=True, check=True).stdout
    return [json.loads(line) for line in out.splitlines()]


def surface_points(scene, n, seed):
    rng = np.random.default_rng(seed)
    lo, hi = np.array(scene.bounds[0]), np.array(scene.bounds[1])
    start = rng.uniform(lo + 0.25 * (hi - lo), hi - 0.25 * (hi - lo), (n, 3))
    q, ok = scene.project_with_status(start)
    return q[ok]


@pytest.mark.parametrize("example", ["fig7c", "fig2", "showcase"])
def test_field_gradient_weights_uv_color_match_probe(cli, example):
    scene = blobtex.Scene.example(example)
    rng = np.random.default_rng(7)
    lo, hi = np.array(scene.bounds[0]), np.array(scene.bounds[1])
    points = np.vstack([rng.uniform(lo, hi, (40, 3)), surface_points(scene, 60, 3)])
    rows = probe(cli, example, points)
    assert len(rows) == len(points)
    field = scene.field(points)
    gradient = scene.gradient(points)
    weights = scene.weights(points)
    color = scene.color(points)
    names = scene.primitive_names
    uvs = {name: scene.uv(points, name) for name in names}
    for i, row in enumerate(rows):
        assert field[i] == pytest.approx(row["field"], abs=1e-12)
        np.testing.assert_allclose(gradient[i], row["gradient"], rtol=0, atol=1e-12)
        expected = np.zeros(len(names))
        for p in row["primitives"]:
            j = names.index(p["name"])
            expected[j] = p["weight"]
            uv = uvs[p["name"]]
            np.testing.assert_allclose(uv.uv[i], p["uv"], rtol=0, atol=1e-12)
            assert uv.method[i] == p["method"]
            assert uv.steps[i] == p["steps"]
            np.testing.assert_allclose(uv.end[i], p["end"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(weights[i], expected, rtol=0, atol=1e-12)
        for name in names:  # primitives the probe does not list have no weight here
            if not any(p["name"] == name for p in row["primitives"]):
                assert uvs[name].method[i] == "outside"
                assert np.isnan(uvs[name].uv[i]).all()
        if row["color"] is None:
            assert np.isnan(color[i]).all()
        else:
            np.testing.assert_allclose(color[i], row["color"], rtol=0, atol=1e-12)


def test_projection_matches_probe_onto_surface(cli):
    scene = blobtex.Scene.example()
    rng = np.random.default_rng(11)
    points = rng.uniform(-1.5, 1.5, (30, 3))
    rows = probe(cli, "fig7c", points, "--onto-surface")
    projected, ok = scene.project_with_status(points)
    for i, row in enumerate(rows):
        assert ok[i] == ("error" not in row)
        if ok[i]:
            np.testing.assert_allclose(projected[i], row["point"], rtol=0, atol=1e-12)
        else:
            assert np.isnan(projected[i]).all()


@pytest.mark.parametrize("mapping", ["direct", "zonenschein-global", "zonenschein-per-primitive"])
def test_other_mappings_match_probe(cli, mapping):
    scene = blobtex.Scene.example()
    points = surface_points(scene, 40, 5)
    rows = probe(cli, "fig7c", points, "--mapping", mapping)
    for name in scene.primitive_names:
        uv = scene.uv(points, name, mapping=mapping)
        for i, row in enumerate(rows):
            listed = [p for p in row["primitives"] if p["name"] == name]
            if listed:
                np.testing.assert_allclose(uv.uv[i], listed[0]["uv"], rtol=0, atol=1e-12)
                assert uv.method[i] == listed[0]["method"]
    color = scene.color(points, mapping=mapping)
    for i, row in enumerate(rows):
        np.testing.assert_allclose(color[i], row["color"], rtol=0, atol=1e-12)


def test_thread_count_does_not_change_results():
    scene = blobtex.Scene.example()
    points = surface_points(scene, 500, 9)
    one = scene.uv(points, "arm", threads=1)
    many = scene.uv(points, "arm", threads=0)
    np.testing.assert_array_equal(one.uv, many.uv)
    np.testing.assert_array_equal(scene.field(points, threads=1), scene.field(points, threads=2))
