"""blobtex.Scene: a scene document, parsed and compiled by the C++ core, and its queries.

A Scene is immutable: it holds the document it was made from (the dict the YAML reads as) and
the compiled scene. Two scenes are equal when their documents are (up to the list shorthand of
a node's children and 1 versus 1.0), whether they were read from a file or built in code.
"""

import collections
import os

import numpy as np

from . import _blobtex
from .document import canonical, locate, plain, to_yaml

Error = _blobtex.Error
Mesh = _blobtex._Mesh

UvResult = collections.namedtuple("UvResult", "uv method steps end")
UvResult.__doc__ = """A primitive's mapping at N points.

uv: (N, 2) float64, NaN where the primitive has no eq.-3 weight; method: (N,) str, one of
closed-form, trajectory, auxiliary, fallback, or outside; steps: (N,) int32, the trajectory's
accepted steps; end: (N, 3) float64, where the path ends on the primitive's L = 0 surface in
its own space (the auxiliary surface, in world space, for the Zonenschein mappings)."""

RenderResult = collections.namedtuple("RenderResult", "image stats")
RenderResult.__doc__ = """image: (H, W, 3) float32 linear RGB, row 0 at the top; stats: dict."""

_METHODS = np.array(list(_blobtex.mapping_methods) + ["outside"])

# The top-level keys in the scene format's order.
_TOP_LEVEL = ("iso", "camera", "image", "lights", "background", "sky", "ground", "textures",
              "mapping", "auxiliary", "model")


def _points(points):
    """points as an array the core takes, and whether it was a single point of shape (3,)."""
    try:
        a = np.asarray(points)
    except ValueError as e:  # ragged lists
        raise ValueError(f"points: expected shape (N, 3): {e}") from None
    if a.shape == (3,):
        return a.reshape(1, 3), True
    return a, False


class Scene:
    """A scene: a model (a BlobTree), camera, image settings, lights and textures.

    Scene(model, camera=..., lights=[...], textures={...}, image=..., iso=..., background=...,
    sky=..., ground=..., mapping=..., auxiliary=..., base_dir=".") builds one in code (texture
    and data file paths are relative to base_dir); Scene.load, Scene.from_yaml and
    Scene.from_dict read one. Bad input raises blobtex.Error with the command line's message.
    """

    def __init__(self, model=None, *, iso=None, camera=None, image=None, lights=None,
                 background=None, sky=None, ground=None, textures=None, mapping=None,
                 auxiliary=None, base_dir="."):
        given = dict(iso=iso, camera=camera, image=image, lights=lights, background=background,
                     sky=sky, ground=ground, textures=textures, mapping=mapping,
                     auxiliary=auxiliary, model=model)
        document = {k: plain(given[k]) for k in _TOP_LEVEL if given[k] is not None}
        self._compile_document(document, "<python>", base_dir)

    # Reading scenes.
    @classmethod
    def load(cls, path):
        """Reads a scene file (YAML or JSON); relative paths in it start at its folder."""
        path = os.fspath(path)
        text = _blobtex.read_scene_text(path)
        return cls._from_text(text, path, _blobtex.scene_base_dir(path))

    @classmethod
    def from_yaml(cls, text, base_dir=".", source="<yaml>"):
        """Parses scene text; errors name `source` and the text's line and column."""
        return cls._from_text(text, source, os.fspath(base_dir))

    @classmethod
    def from_dict(cls, document, base_dir="."):
        """A scene from its document, the dict its YAML would read as."""
        if not isinstance(document, dict):
            raise TypeError("from_dict: expected a dict (the scene's top-level mapping)")
        scene = cls.__new__(cls)
        scene._compile_document(plain(document), "<python>", os.fspath(base_dir))
        return scene

    @classmethod
    def example(cls, name=None):
        """A built-in example scene (`blobtex examples`), the default one without a name."""
        name = name or _blobtex.default_example
        for example_name, _, text in _blobtex.examples():
            if example_name == name:
                return cls._from_text(text, f"<builtin:{name}>", ".")
        names = ", ".join(e[0] for e in _blobtex.examples())
        raise KeyError(f"no example named '{name}'; the examples are {names}")

    @staticmethod
    def examples():
        """The built-in examples' names and descriptions."""
        return {name: description for name, description, _ in _blobtex.examples()}

    @classmethod
    def _from_text(cls, text, source, base_dir):
        scene = cls.__new__(cls)
        scene._core = _blobtex._CompiledScene(text, source, base_dir)
        scene._text = text  # read into a document when first asked for (a large scene's costs)
        scene._document = None
        scene._base_dir = base_dir
        return scene

    def _compile_document(self, document, source, base_dir):
        text, paths = to_yaml(document)
        try:
            self._core = _blobtex._CompiledScene(text, source, base_dir)
        except Error as e:
            # The line of generated text means little to the caller: name the key as well.
            raise Error(locate(str(e), paths)) from None
        self._document = document
        self._base_dir = base_dir

    def _doc(self):
        if self._document is None:
            self._document = _blobtex.yaml_to_python(self._text)
            del self._text
        return self._document

    # The document.
    def to_dict(self):
        """The scene's document (a copy): the dict its YAML reads as."""
        return plain(self._doc())

    def to_yaml(self):
        """The scene as YAML text, which Scene.from_yaml reads back to an equal scene."""
        return to_yaml(self._doc())[0]

    def __eq__(self, other):
        if not isinstance(other, Scene):
            return NotImplemented
        return canonical(self._doc()) == canonical(other._doc())

    def __repr__(self):
        return f"<blobtex.Scene {self.source} with {len(self.primitive_names)} primitives>"

    @property
    def primitive_names(self):
        """The primitives' names in file order: the columns of weights(), uv()'s choices."""
        return self._core.primitive_names

    @property
    def iso(self):
        return self._core.iso

    @property
    def source(self):
        return self._core.source

    @property
    def base_dir(self):
        return self._base_dir

    @property
    def bounds(self):
        """The box ((x0, y0, z0), (x1, y1, z1)) that holds every primitive's support."""
        return self._core.bounds

    # Queries on (N, 3) arrays of points; a single point (3,) gives results without the N axis.
    def field(self, points, threads=0):
        """F at each point: (N,) float64 (eqs. 1-2 through the BlobTree)."""
        p, single = _points(points)
        out = self._core.field(p, threads)
        return out[0] if single else out

    def gradient(self, points, threads=0):
        """The field's gradient at each point: (N, 3) float64."""
        p, single = _points(points)
        out = self._core.gradient(p, threads)
        return out[0] if single else out

    def weights(self, points, threads=0):
        """Each primitive's eq.-3 weight: (N, P) float64, columns as primitive_names."""
        p, single = _points(points)
        out = self._core.weights(p, threads)
        return out[0] if single else out

    def project(self, points, threads=0):
        """The points moved onto the surface F = iso along the gradient: (N, 3) float64.

        Points from which no surface is reached are NaN rows (see project_with_status)."""
        return self.project_with_status(points, threads)[0]

    def project_with_status(self, points, threads=0):
        """project() and an (N,) bool array, True where the projection reached the surface."""
        p, single = _points(points)
        out, ok = self._core.project(p, threads)
        return (out[0], ok[0]) if single else (out, ok)

    def uv(self, points, primitive, mapping="field", threads=0):
        """primitive's (u, v) at surface points under a mapping: a UvResult.

        primitive: a name or an index into primitive_names. mapping: field (the paper's
        eq. 7 in blends), direct, zonenschein-global or zonenschein-per-primitive."""
        p, single = _points(points)
        uv, method, steps, end = self._core.uv(p, primitive, mapping, threads)
        method = _METHODS[method]
        if single:
            return UvResult(uv[0], str(method[0]), int(steps[0]), end[0])
        return UvResult(uv, method, steps, end)

    def color(self, points, mapping=None, threads=0):
        """The eq.-3 colour of the mapped textures: (N, 3) float64 linear RGB.

        NaN rows where no primitive has weight. mapping: the scene's, or field, by default."""
        p, single = _points(points)
        out = self._core.color(p, mapping or self._core.mapping, threads)
        return out[0] if single else out

    def trajectory(self, point, primitive):
        """primitive's eq.-7 path from one surface point to its L = 0 surface: (K, 3) float64.

        World space, from the point itself to the end (a straight finish included); just the
        point where the primitive has no weight there."""
        p = np.asarray(point)
        if p.shape != (3,) and p.shape != (1, 3):
            raise ValueError(f"point: expected shape (3,), got {p.shape}")
        return self._core.trajectory(p.reshape(1, 3), primitive)

    # Outputs.
    def render(self, width=None, height=None, spp=None, threads=0, seed=0, mapping=None,
               aov="none", intersector="polynomial", filter="box"):
        """Ray-traces the scene: a RenderResult (image (H, W, 3) float32 linear, stats dict).

        Sizes default to the scene's `image`; mapping to the scene's, else field; aov is one of
        none, normal, depth, weights, primitive, steps, uv, trajectory-steps."""
        image, stats = self._core.render(width, height, spp, threads, seed, mapping, aov,
                                         intersector, filter)
        return RenderResult(image, stats)

    def mesh(self, resolution=None, cell=None, texture_size=0, sharp=False, mapping=None,
             threads=0):
        """The surface as a triangle mesh with eq.-3 vertex colours: a blobtex.Mesh.

        resolution: cells across the surface (default 256), or cell: the lattice spacing.
        texture_size: 0 (vertex colours only, the default here), -1 (an automatic atlas) or
        the atlas's side. Mesh has vertices, normals, colors, triangles, atlas, corner_uv,
        stats and save(path) (.glb, .gltf, .ply, .obj)."""
        return self._core.mesh(resolution, cell, texture_size, sharp, mapping, threads)


def write_image(path, image):
    """Writes a linear (H, W, 3) image as PNG (sRGB, 8 bits) or OpenEXR, atomically."""
    _blobtex.write_image(os.fspath(path), image)
