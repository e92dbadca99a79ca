"""blobtex: skeletal implicit surfaces with field-interpolated texture mapping, from Python.

    import blobtex
    scene = blobtex.Scene.example()            # or Scene.load("scene.yaml"), or built in code
    f = scene.field(points)                    # (N, 3) float64 in, NumPy arrays out
    image, stats = scene.render(width=320, height=240)

Every query releases the GIL and spreads the points over all cores (threads= to limit it).
See docs/python.md for every function and its shapes.
"""

from . import _blobtex
from .builders import *  # noqa: F401,F403 (the scene vocabulary's builders)
from .builders import __all__ as _builders
from .scene import Error, Mesh, RenderResult, Scene, UvResult, write_image

__all__ = ["Scene", "Error", "Mesh", "RenderResult", "UvResult", "write_image"] + _builders
