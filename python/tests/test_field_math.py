"""The queries against the maths: eq. 2's closed form, finite differences of the field, eq. 3's
weights summing to one, projections onto the iso-surface, and the eq.-7 paths' ends."""

import numpy as np
import pytest

import blobtex


def soft(r, radius):
    """Eq. 2, the soft-object kernel: (1 - 4s/9)(1 - s)^2 for s = r^2/R^2 < 1, else 0."""
    s = (r / radius) ** 2
    return np.where(s < 1, (1 - 4 * s / 9) * (1 - s) ** 2, 0.0)


def test_lone_point_is_eq2():
    scene = blobtex.Scene(blobtex.point([0.5, -1, 2], 1.5))
    rng = np.random.default_rng(1)
    p = rng.uniform(-2, 3, (2000, 3))
    r = np.linalg.norm(p - [0.5, -1, 2], axis=1)
    np.testing.assert_allclose(scene.field(p), soft(r, 1.5), rtol=0, atol=1e-14)


def test_blend_of_point_and_line_is_the_sum_of_eq2():
    a, b, c = np.array([0, -2.4, 0]), np.array([0, -0.2, 0]), np.array([0, 1.2, 0])
    scene = blobtex.Scene(blobtex.blend([blobtex.line(a, b, 1.4), blobtex.point(c, 2.0)]))
    p = np.random.default_rng(2).uniform(-3, 3, (2000, 3))
    t = np.clip((p - a) @ (b - a) / np.dot(b - a, b - a), 0, 1)
    d_line = np.linalg.norm(p - (a + t[:, None] * (b - a)), axis=1)
    d_point = np.linalg.norm(p - c, axis=1)
    expected = soft(d_line, 1.4) + soft(d_point, 2.0)
    np.testing.assert_allclose(scene.field(p), expected, rtol=0, atol=1e-14)


@pytest.mark.parametrize("example", ["fig7c", "showcase"])
def test_gradient_agrees_with_central_differences(example):
    scene = blobtex.Scene.example(example)
    lo, hi = np.array(scene.bounds[0]), np.array(scene.bounds[1])
    p = np.random.default_rng(3).uniform(lo, hi, (3000, 3))
    p = p[scene.field(p) > 0.05]  # inside some support, away from its edge
    h = 1e-6
    fd = np.stack([(scene.field(p + h * e) - scene.field(p - h * e)) / (2 * h)
                   for e in np.eye(3)], axis=1)
    g = scene.gradient(p)
    scale = np.maximum(1, np.linalg.norm(g, axis=1))[:, None]
    # CSG creases and warps' kinks break differentiability on a set of measure zero only.
    close = np.all(np.abs(g - fd) <= 1e-5 * scale, axis=1)
    assert close.mean() > 0.97
    assert len(p) > 50


def test_weights_sum_to_one_where_the_field_is_positive():
    scene = blobtex.Scene.example("showcase")
    lo, hi = np.array(scene.bounds[0]), np.array(scene.bounds[1])
    p = np.random.default_rng(4).uniform(lo, hi, (4000, 3))
    w = scene.weights(p)
    assert w.shape == (len(p), len(scene.primitive_names))
    inside = scene.field(p) > 0
    assert inside.sum() > 100
    np.testing.assert_allclose(w[inside].sum(axis=1), 1, rtol=0, atol=1e-12)
    assert (w >= 0).all()
    np.testing.assert_array_equal(w[scene.field(p) == 0], 0)  # outside every support


def test_projection_lands_on_the_iso_surface():
    scene = blobtex.Scene.example()
    p = np.random.default_rng(5).uniform(-1.5, 1.5, (500, 3))
    q, ok = scene.project_with_status(p)
    # Every point inside a support reaches the surface; outside all of them, nothing leads there.
    np.testing.assert_array_equal(ok, scene.field(p) > 0)
    assert np.isnan(q[~ok]).all()
    np.testing.assert_allclose(scene.field(q[ok]), scene.iso, rtol=0, atol=1e-9)


def test_lone_point_uv_is_closed_form_and_its_path_radial():
    scene = blobtex.Scene(blobtex.point([0, 0, 0], 2.0, name="ball"))
    d = np.random.default_rng(6).normal(size=(50, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    surface = scene.project(d * 0.7)
    result = scene.uv(surface, "ball")
    assert (result.method == "closed-form").all()
    # u = atan2(z, x)/2π, v = acos(-y/|d|)/π, the point's own parametrization.
    n = surface / np.linalg.norm(surface, axis=1)[:, None]
    u = np.mod(np.arctan2(n[:, 2], n[:, 0]) / (2 * np.pi), 1)
    np.testing.assert_allclose(result.uv[:, 0], u, atol=1e-12)
    np.testing.assert_allclose(result.uv[:, 1], np.arccos(-n[:, 1]) / np.pi, atol=1e-12)
    path = scene.trajectory(surface[0], "ball")
    np.testing.assert_array_equal(path[0], surface[0])
    assert np.linalg.norm(path[-1]) == pytest.approx(2.0, abs=1e-12)  # on L = 0: r = R
    np.testing.assert_allclose(path[-1] / 2.0, n[0], atol=1e-12)


def test_trajectory_ends_where_the_mapping_ends():
    scene = blobtex.Scene.example()  # no transforms: the primitives' space is the world's
    p = scene.project(np.array([[0.9, -0.3, 0.4], [-0.8, -0.1, 0.6], [0.2, 0.0, -1.1]]))
    for name in scene.primitive_names:
        uv = scene.uv(p, name)
        for i in range(len(p)):
            path = scene.trajectory(p[i], name)
            np.testing.assert_array_equal(path[0], p[i])
            np.testing.assert_allclose(path[-1], uv.end[i], rtol=0, atol=1e-9)
            if uv.method[i] == "trajectory":
                assert len(path) >= 3  # it bends through the blend


def rotation_y(degrees):
    a = np.radians(degrees)
    return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])


@pytest.mark.parametrize("warped", [False, True])
def test_trajectory_is_in_world_space_under_transforms_and_warps(warped):
    b = blobtex
    model = b.blend([b.line([0, -1.5, 0], [0, 0, 0], 1.2, name="arm"),
                     b.point([0, 0.9, 0], 1.6, name="ball")])
    if warped:
        model = b.twist(25, model)
    scene = b.Scene(b.transform(model, translate=[0.5, -0.25, 1], scale=1.5))
    surface = scene.project(np.array([[0.5 + 0.9 * 1.5, -0.25, 1.2], [0.1, 0.2, 2.2],
                                      [1.6, -0.6, 1.4]]))
    uv = scene.uv(surface, "arm")
    assert (uv.method == "trajectory").any()
    for i in range(len(surface)):
        path = scene.trajectory(surface[i], "arm")
        np.testing.assert_array_equal(path[0], surface[i])
        local = uv.end[i]  # the arm's own space: untransformed, unwarped
        if warped:  # the twist turns the slice at height y by 25°·y about y (z towards x)
            local = rotation_y(-25 * local[1]) @ local
        world = 1.5 * local + [0.5, -0.25, 1]
        np.testing.assert_allclose(path[-1], world, rtol=0, atol=1e-9)
