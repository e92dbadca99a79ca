"""Scenes built in code are the documents their YAML reads as: equal, and rendered identically."""

import subprocess

import numpy as np
import pytest

import blobtex

FIG7C_LIKE = """
camera: {eye: [0, -0.4, 8.5], target: [0, -0.4, 0], fov: 40}
image: {width: 48, height: 64, spp: 2}
lights: [{position: [6, 8, 10], color: [1, 1, 1]}, {type: sun, direction: [-0.5, -1, -0.4], intensity: 0.3}]
textures:
  fig7: {file: "builtin:fig7.png"}
  grid: {procedural: checker, cells: [8, 4], colors: ["#202020", [0.9, 0.9, 0.9]]}
model:
  blend:
    - line: {name: arm, from: [0, -2.4, 0], to: [0, -0.2, 0], radius: 1.4, texture: fig7}
    - point: {name: ball, center: [0, 1.2, 0], radius: 2.0, color: {linear: [0.2, 0.4, 0.9]}, texture: {name: grid, scale: [2, 1]}}
    - transform:
        translate: [1.2, 0, 0]
        scale: [1, 0.5, 1]
        child: {twist: {rate: 30, child: {cone: {from: [0, -1, 0], to: [0, 1, 0], radius_from: 0.8, radius_to: 0.5}}}}
"""


def built():
    b = blobtex
    return b.Scene(
        b.blend([
            b.line([0, -2.4, 0], [0, -0.2, 0], 1.4, name="arm", texture="fig7"),
            b.point((0, 1.2, 0), 2.0, name="ball", color=b.linear(0.2, 0.4, 0.9),
                    texture=b.texture_ref("grid", scale=[2, 1])),
            b.transform(b.twist(30, b.cone([0, -1, 0], [0, 1, 0], 0.8, 0.5)),
                        translate=[1.2, 0, 0], scale=np.array([1, 0.5, 1])),
        ]),
        camera=b.camera(eye=[0, -0.4, 8.5], target=[0, -0.4, 0], fov=40),
        image={"width": 48, "height": 64, "spp": 2},
        lights=[b.point_light([6, 8, 10], color=[1, 1, 1]),
                b.sun([-0.5, -1, -0.4], intensity=0.3)],
        textures={"fig7": b.image_texture("builtin:fig7.png"),
                  "grid": b.checker(cells=[8, 4], colors=["#202020", [0.9, 0.9, 0.9]])})


def test_built_scene_equals_the_yaml():
    from_yaml = blobtex.Scene.from_yaml(FIG7C_LIKE)
    assert built() == from_yaml
    assert built().primitive_names == from_yaml.primitive_names == ["arm", "ball", "cone#1"]


def test_built_scene_renders_the_same_image_as_the_yaml():
    a = built().render(threads=2).image
    b = blobtex.Scene.from_yaml(FIG7C_LIKE).render(threads=1).image
    assert a.shape == (64, 48, 3) and a.dtype == np.float32
    np.testing.assert_array_equal(a, b)
    assert np.isfinite(a).all() and a.max() > 0.1


def test_yaml_round_trip_and_dict():
    scene = built()
    again = blobtex.Scene.from_yaml(scene.to_yaml())
    assert again == scene
    assert blobtex.Scene.from_dict(scene.to_dict()) == scene
    np.testing.assert_array_equal(again.render(width=16, height=16, spp=1).image,
                                  scene.render(width=16, height=16, spp=1).image)


def test_example_round_trips(tmp_path):
    for name in blobtex.Scene.examples():
        scene = blobtex.Scene.example(name)
        path = tmp_path / f"{name}.yaml"
        path.write_text(scene.to_yaml())
        assert blobtex.Scene.load(path) == scene
        assert blobtex.Scene.load(path).primitive_names == scene.primitive_names


def test_list_shorthand_and_numbers_compare_equal():
    a = blobtex.Scene.from_yaml("model: {union: [{point: {center: [0, 0, 0], radius: 1}}]}")
    b = blobtex.Scene.from_dict(
        {"model": {"union": {"children": [{"point": {"center": [0.0, 0.0, 0.0], "radius": 1.0}}]}}})
    assert a == b
    assert a != blobtex.Scene(blobtex.point([0, 0, 0], 2))


def test_builders_follow_the_registry():
    assert blobtex.point([1, 2, 3], 0.5, name="p") == {
        "point": {"center": [1, 2, 3], "radius": 0.5, "name": "p"}}
    assert blobtex.line([0, 0, 0], [1, 0, 0], 1) == {
        "line": {"from": [0, 0, 0], "to": [1, 0, 0], "radius": 1}}
    a, b = blobtex.point([0, 0, 0], 1), blobtex.point([1, 0, 0], 1)
    assert blobtex.union(a, b) == blobtex.union([a, b]) == {"union": [a, b]}
    assert blobtex.ricci(2, a, b) == {"ricci": {"n": 2, "children": [a, b]}}
    assert blobtex.difference(a, b) == {"difference": [a, b]}
    assert blobtex.taper(-1, 1, 1, 0.5, a) == {
        "taper": {"from": -1, "to": 1, "scale_from": 1, "scale_to": 0.5, "child": a}}
    assert blobtex.blend([a, b], width=0.5) == {"blend": {"children": [a, b], "width": 0.5}}
    assert "support radius" in blobtex.point.__doc__
    with pytest.raises(TypeError, match="missing radius"):
        blobtex.point([0, 0, 0])


def test_spiral_built_in_a_loop():
    b = blobtex
    steps = [b.point([np.cos(t) * (1 + t / 4), t / 3, np.sin(t) * (1 + t / 4)], 0.6)
             for t in np.linspace(0, 6 * np.pi, 60)]
    scene = b.Scene(b.blend(steps), camera=b.camera(auto=True))
    assert len(scene.primitive_names) == 60
    image, stats = scene.render(width=40, height=30, spp=1)
    assert stats["camera_rays"] == 40 * 30
    assert (image.reshape(-1, 3).std(axis=0) > 0.01).any()  # the model is in view


def test_repeat_is_the_files_repeat():
    b = blobtex
    code = b.Scene(b.controlled(b.repeat(5, b.point([1, 0, 0], 0.8, name="s"),
                                         rotate=b.rotation([0, 1, 0], 30), scale=1.1),
                                neighbours="chain"))
    text = blobtex.Scene.from_yaml("""
model:
  controlled:
    children:
      - repeat: {count: 5, step: {rotate: {axis: [0, 1, 0], degrees: 30}, scale: 1.1},
                 child: {point: {center: [1, 0, 0], radius: 0.8, name: s}}}
    neighbours: chain
""")
    assert code == text
    assert code.primitive_names == ["s.0", "s.1", "s.2", "s.3", "s.4"]


def test_mesh_arrays_and_files(tmp_path):
    scene = blobtex.Scene.example()
    mesh = scene.mesh(resolution=40)
    v, t = mesh.vertices, mesh.triangles
    assert v.shape[1] == 3 and t.shape[1] == 3 and t.max() < len(v)
    np.testing.assert_allclose(scene.field(v), scene.iso, atol=1e-6)
    assert mesh.normals.shape == v.shape and mesh.colors.shape == v.shape
    np.testing.assert_allclose(np.linalg.norm(mesh.normals, axis=1), 1, atol=1e-5)
    np.testing.assert_allclose(mesh.colors, scene.color(v), atol=1e-6)
    assert mesh.atlas is None
    atlas = scene.mesh(resolution=24, texture_size=-1)
    assert atlas.atlas.shape[2] == 3 and atlas.corner_uv.shape == (len(atlas.triangles), 3, 2)
    atlas.save(tmp_path / "m.glb")
    mesh.save(str(tmp_path / "m.ply"))
    assert (tmp_path / "m.glb").stat().st_size > 1000
    assert (tmp_path / "m.ply").read_bytes().startswith(b"ply")


def test_write_image(tmp_path):
    image = blobtex.Scene.example().render(width=20, height=10, spp=1).image
    blobtex.write_image(tmp_path / "x.png", image)
    assert (tmp_path / "x.png").read_bytes()[:4] == b"\x89PNG"


def test_examples_run(root, python_dir, tmp_path):
    env = {"PYTHONPATH": str(python_dir), "MPLCONFIGDIR": str(tmp_path)}
    for script, extra in (("fig6_trajectories.py", ["--trajectories", "12"]),
                          ("spiral.py", ["--width", "64", "--height", "48", "--spp", "1",
                                         "--scene", str(tmp_path / "spiral.yaml")])):
        out = tmp_path / (script + ".png")
        run = subprocess.run(["/usr/bin/python3", str(root / "examples/python" / script), "-o",
                              str(out), *extra], env=env, capture_output=True, text=True)
        assert run.returncode == 0, run.stderr
        assert out.read_bytes()[:4] == b"\x89PNG"
    # The spiral's scene file renders as the module rendered it.
    spiral = blobtex.Scene.load(tmp_path / "spiral.yaml")
    assert len(spiral.primitive_names) == 70
