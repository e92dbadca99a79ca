"""Building models in code, in the scene files' vocabulary.

Every builder returns the dict the YAML would read as, so that

    blobtex.blend([blobtex.point([0, 0.9, 0], 1.2, name="ball"),
                   blobtex.line([0, -2, 0], [0, 0, 0], 1.2, name="arm", texture="stars")])

is the document of

    blend:
      - point: {center: [0, 0.9, 0], radius: 1.2, name: ball}
      - line: {from: [0, -2, 0], to: [0, 0, 0], radius: 1.2, name: arm, texture: stars}

The skeleton and node builders (point, line, cone, circle, polyline, blend, ricci, union,
intersection, difference, controlled, transform, twist, taper, bend) are generated from the
C++ type registries: a type's required keys are its positional parameters, in the order the
registry lists them, and every other key of the scene format is a keyword argument (`from` is
spelled `from_`). The scene parser checks them all when a Scene is made from the model.
"""

import keyword

from . import _blobtex
from .document import key_name, plain, set_list_forms

__all__ = []  # filled below with every builder


def _python_name(key):
    return key + "_" if keyword.iskeyword(key) else key


def _make_builder(entry):
    name = entry["name"]
    keys = entry["keys"]
    required = [k["name"] for k in keys if k["required"]]
    children_key = next((k["name"] for k in keys if k["kind"] == "children"), None)
    params = [_python_name(k) for k in required]
    # A node whose last required key is its children takes them as a list or one by one:
    # union(a, b, c) is union([a, b, c]).
    variadic = children_key is not None and required and required[-1] == children_key

    def build(*args, **keys_given):
        body = {}
        given = list(args)
        if variadic and len(given) >= len(required):
            fixed, rest = given[: len(required) - 1], given[len(required) - 1:]
            if len(rest) == 1 and isinstance(rest[0], (list, tuple)):
                rest = list(rest[0])
            given = fixed + [rest]
        if len(given) > len(required):
            raise TypeError(f"{name}() takes {len(required)} positional arguments "
                            f"({', '.join(params)}), {len(given)} were given")
        for key, value in zip(required, given):
            body[key] = value
        for k, v in keys_given.items():
            k = key_name(k)
            if k in body:
                raise TypeError(f"{name}() got '{k}' twice")
            if v is not None:
                body[k] = v
        missing = [_python_name(k) for k in required if k not in body]
        if missing:
            raise TypeError(f"{name}() is missing {', '.join(missing)}")
        if entry["list_form"] and list(body) == [children_key]:
            return {name: plain(body[children_key])}  # the file's shorthand, `blend: [A, B]`
        return {name: plain(body)}

    build.__name__ = build.__qualname__ = name
    lines = [f"{name}({', '.join(params)}, **keys): {entry['summary']}.", ""]
    for k in keys:
        default = f" (default {k['default']})" if k["default"] else ""
        need = "required" if k["required"] else "optional"
        lines.append(f"    {_python_name(k['name'])}: {k['meaning']}; {need}{default}")
    if entry["primitive"]:
        lines.append("    **keys: the primitive keys of the scene format (name, strength, kernel,")
        lines.append("        color, texture, specular, roughness, ...)")
    else:
        lines.append("    **keys: also name, mapping, texture, auxiliary (a mapping region)")
    build.__doc__ = "\n".join(lines)
    return build


_REGISTRY = _blobtex.type_registry()
set_list_forms([t["name"] for t in _REGISTRY if t["list_form"]])
for _entry in _REGISTRY:
    globals()[_entry["name"]] = _make_builder(_entry)
    __all__.append(_entry["name"])


def repeat(count, child, step=None, **step_keys):
    """`repeat`: count copies of child, copy i under step^i.

    The step is a dict of transform keys ({translate, rotate, scale}) or given as keywords:
    repeat(30, cone(...), rotate=rotation([0, 1, 0], 30), scale=1.06).
    """
    if step is not None and step_keys:
        raise TypeError("repeat(): give the step as a dict or as keywords, not both")
    return {"repeat": plain({"count": count, "step": step if step is not None else step_keys,
                             "child": child})}


def points(file, **keys):
    """`points`: one point primitive per row of a data file (.csv, .xyz, .txt, .tsv, .ply)."""
    return {"points": plain({"file": str(file), **{key_name(k): v for k, v in keys.items()}})}


def lines(file, **keys):
    """`lines`: one line primitive per row of a data file (.csv, .xyz, .txt, .tsv)."""
    return {"lines": plain({"file": str(file), **{key_name(k): v for k, v in keys.items()}})}


def rotation(axis, degrees):
    """A `rotate` value: degrees about axis (through the origin)."""
    return {"axis": plain(axis), "degrees": plain(degrees)}


def linear(r, g, b):
    """A colour given in linear RGB, the space blobtex shades in (plain lists are sRGB)."""
    return {"linear": plain([r, g, b])}


def _keys(**keys):
    return plain({key_name(k): v for k, v in keys.items() if v is not None})


# Textures, named in Scene(textures={...}) and referred to by name from primitives.
def image_texture(file):
    """An image texture (PNG or JPEG; `builtin:fig7.png` and `builtin:star.png` are built in)."""
    return {"file": str(file)}


def checker(**keys):
    """A checker texture: cells=[nu, nv], colors=[c0, c1]."""
    return {"procedural": "checker", **_keys(**keys)}


def stripes(**keys):
    """A stripes texture: count, axis ('u' or 'v'), softness, colors."""
    return {"procedural": "stripes", **_keys(**keys)}


def noise(**keys):
    """A fractal noise texture: scale, octaves, contrast, space ('uv' or 'object'), colors."""
    return {"procedural": "noise", **_keys(**keys)}


def uv_texture():
    """The (u, v, 0) colour texture, for looking at mappings."""
    return {"procedural": "uv"}


def texture_ref(name, **keys):
    """A placed texture reference: offset=[du, dv], scale=[su, sv], rotate=degrees, mirror_u."""
    return {"name": name, **_keys(**keys)}


# The camera and lights.
def camera(**keys):
    """The camera: eye, target, up, fov, auto (frame the model)."""
    return _keys(**keys)


def point_light(position, **keys):
    """A point light: color, intensity, radius (soft shadows)."""
    return {"position": plain(position), **_keys(**keys)}  # `type: point` is the default


def sun(direction, **keys):
    """A directional light travelling along direction: color, intensity, angle."""
    return {"type": "directional", "direction": plain(direction), **_keys(**keys)}


def spot_light(position, direction, **keys):
    """A spot light: cone_angle, radius, color, intensity."""
    return {"type": "spot", "position": plain(position), "direction": plain(direction),
            **_keys(**keys)}


def area_light(position, direction, size, **keys):
    """A rectangular light of size [w, h] facing direction: color, intensity."""
    return {"type": "area", "position": plain(position), "direction": plain(direction),
            "size": plain(size), **_keys(**keys)}


def ambient_light(**keys):
    """Light from every direction: color, ground_color, intensity, occlusion, occlusion_distance."""
    return {"type": "ambient", **_keys(**keys)}


__all__ += ["repeat", "points", "lines", "rotation", "linear", "image_texture", "checker",
            "stripes", "noise", "uv_texture", "texture_ref", "camera", "point_light", "sun",
            "spot_light", "area_light", "ambient_light"]
