"""Bad input raises the documented exceptions, with the command line's messages; nothing
crashes the interpreter."""

import subprocess
import sys

import numpy as np
import pytest

import blobtex


@pytest.fixture(scope="module")
def scene():
    return blobtex.Scene.example()


@pytest.mark.parametrize("points, expected", [
    (np.zeros((4, 2)), r"points: expected shape \(N, 3\), got \(4, 2\)"),
    (np.zeros((2, 3, 1)), r"expected shape \(N, 3\), got \(2, 3, 1\)"),
    (np.zeros(5), r"expected shape \(N, 3\), got \(5,\)"),
    (np.array([["a", "b", "c"]]), r"expected real numbers of shape \(N, 3\), got dtype <U1"),
    (np.zeros((2, 3), dtype=complex), "got dtype complex128"),
    ([[0, 0], [1, 2, 3]], r"expected shape \(N, 3\)"),
    (np.array([[0, 0, np.nan]]), "point 0 is not finite"),
    (np.array([[0, 0, 0], [np.inf, 0, 0]]), "point 1 is not finite"),
])
def test_bad_points_are_value_errors(scene, points, expected):
    for query in (scene.field, scene.gradient, scene.weights, scene.project, scene.color,
                  lambda p: scene.uv(p, "arm")):
        with pytest.raises(ValueError, match=expected):
            query(points)


def test_other_real_dtypes_are_converted(scene):
    p64 = np.array([[0.25, 0.5, 0.0], [1, 2, 0]])
    np.testing.assert_array_equal(scene.field(p64.astype(np.float32)),
                                  scene.field(p64.astype(np.float32).astype(np.float64)))
    np.testing.assert_array_equal(scene.field(np.array([[1, 2, 0]])), scene.field([[1.0, 2.0, 0.0]]))
    assert scene.field(np.zeros((0, 3))).shape == (0,)
    assert scene.field(p64[::-1].T.T).shape == (2,)  # not C-contiguous


def test_unknown_primitives(scene):
    with pytest.raises(KeyError, match="no primitive named 'leg'; the scene's primitives are arm, ball"):
        scene.uv(np.zeros((1, 3)), "leg")
    with pytest.raises(IndexError, match=r"primitive index 2 is not in \[0, 2\)"):
        scene.trajectory([0, 0, 0], 2)
    with pytest.raises(TypeError):
        scene.uv(np.zeros((1, 3)), 1.5)
    np.testing.assert_array_equal(scene.uv(np.zeros((1, 3)), np.int64(1)).uv,
                                  scene.uv(np.zeros((1, 3)), "ball").uv)


def test_bad_names_of_choices(scene):
    with pytest.raises(ValueError, match="mapping='fields' is not one of field, direct"):
        scene.uv(np.zeros((1, 3)), "arm", mapping="fields")
    with pytest.raises(ValueError, match="aov='normals' is not one of"):
        scene.render(width=4, height=4, aov="normals")
    with pytest.raises(ValueError, match="width and height"):
        scene.render(width=0, height=4)
    with pytest.raises(ValueError, match="spp"):
        scene.render(width=4, height=4, spp=10**6)


def test_malformed_yaml_names_line_and_column():
    with pytest.raises(blobtex.Error, match=r"^<yaml>:3:"):
        blobtex.Scene.from_yaml("model:\n  point: {center: [0, 0, 0],\n    radius: [1, 2]}\n")
    with pytest.raises(blobtex.Error, match=r"^scene.yaml:1:\d+: "):
        blobtex.Scene.from_yaml("model: {point: {center: [0, 0], radius: 1}}", source="scene.yaml")
    with pytest.raises(ValueError):  # blobtex.Error is a ValueError
        blobtex.Scene.from_yaml("model: [")
    with pytest.raises(blobtex.Error, match="expected a mapping with a 'model' key"):
        blobtex.Scene()


def test_same_message_as_the_command_line(cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("model:\n  point: {center: [0, 0, 0], radius: -1}\n")
    run = subprocess.run([cli, "check", str(bad)], capture_output=True, text=True)
    assert run.returncode == 2
    with pytest.raises(blobtex.Error) as e:
        blobtex.Scene.load(bad)
    assert run.stderr.strip() == "blobtex: " + str(e.value)


def test_errors_in_a_built_scene_name_the_key():
    with pytest.raises(blobtex.Error, match=r"<python>:\d+:\d+: .*\(at model\.blend\[1\]\.point\.radius\)"):
        blobtex.Scene(blobtex.blend([blobtex.point([0, 0, 0], 1), blobtex.point([1, 0, 0], -2)]))
    with pytest.raises(blobtex.Error, match="unknown key|not a key"):
        blobtex.Scene(blobtex.point([0, 0, 0], 1, colour=[1, 0, 0]))
    with pytest.raises(TypeError, match="cannot put"):
        blobtex.Scene(blobtex.point([0, 0, 0], object()))


def test_outputs_that_cannot_be_written(tmp_path):
    scene = blobtex.Scene.example()
    image = np.zeros((2, 2, 3))
    with pytest.raises(blobtex.Error, match="does not exist"):
        blobtex.write_image(tmp_path / "missing" / "x.png", image)
    with pytest.raises(blobtex.Error, match="unsupported image type '.bmp'"):
        blobtex.write_image(tmp_path / "x.bmp", image)
    with pytest.raises(ValueError, match=r"shape \(H, W, 3\)"):
        blobtex.write_image(tmp_path / "x.png", np.zeros((2, 2)))
    mesh = scene.mesh(resolution=8)
    with pytest.raises(blobtex.Error, match="unsupported mesh type '.stl'"):
        mesh.save(tmp_path / "x.stl")
    with pytest.raises(blobtex.Error, match="does not exist"):
        mesh.save(tmp_path / "missing" / "x.glb")
    with pytest.raises(blobtex.Error, match="no surface"):
        blobtex.Scene(blobtex.point([0, 0, 0], 1, strength=-1)).mesh(resolution=8)
    assert list(tmp_path.iterdir()) == []  # nothing half-written


def test_files_that_are_not_scenes(tmp_path):
    with pytest.raises(blobtex.Error, match="cannot open scene file"):
        blobtex.Scene.load(tmp_path / "missing.yaml")
    with pytest.raises(blobtex.Error, match="is a directory"):
        blobtex.Scene.load(tmp_path)
    with pytest.raises(KeyError, match="no example named"):
        blobtex.Scene.example("fig99")


def test_imports_in_a_fresh_interpreter(python_dir):
    # Debian's python3 without user site-packages: only what the install script installs.
    run = subprocess.run(["/usr/bin/python3", "-s", "-c",
                          "import blobtex, sys; s = blobtex.Scene.example();"
                          "print(len(s.field([[0, 0, 0]])), sys.version_info[:2])"],
                         env={"PYTHONPATH": str(python_dir)}, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("1 ")
