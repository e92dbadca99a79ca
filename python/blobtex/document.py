"""Scene documents: the plain data (dicts, lists, numbers, strings) a scene file holds.

A document is what the YAML reads as, so a scene built in code is the same document as the
file that says the same thing. This module turns values given from Python (tuples, NumPy
arrays and scalars, nested builders' dicts) into that plain data, writes a document as YAML
(remembering which key each line holds, so that a parse error in a scene built in code can
name the key), and gives the canonical form that scene equality compares.
"""

import math
import numbers
import re

# Keys the YAML spells in a way Python cannot: a builder's `from_=` is the file's `from`.
_PYTHON_KEYWORDS = {"from_": "from", "in_": "in", "is_": "is", "not_": "not", "and_": "and"}


def key_name(key):
    """The scene file's key for a builder's keyword argument."""
    return _PYTHON_KEYWORDS.get(key, key)


def plain(value):
    """Value as scene-document data: dicts, lists, bools, ints, floats, strings and None."""
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, dict):
        return {str(key_name(k)): plain(v) for k, v in value.items()}
    if hasattr(value, "tolist") and not isinstance(value, numbers.Number):  # NumPy arrays
        return plain(value.tolist())
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        return float(value)
    if hasattr(value, "item"):  # NumPy scalars (bool_, float64, ...)
        return plain(value.item())
    raise TypeError(f"cannot put {type(value).__name__} {value!r} into a scene")


def canonical(value):
    """The form scene equality compares: `blend: [A, B]` is `blend: {children: [A, B]}`, 1 is 1.0."""
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            if k == "type" and v == "point":  # a light's default type
                continue
            if k == "type" and v == "sun":
                v = "directional"
            if isinstance(v, list) and v and all(isinstance(e, dict) for e in v) and k in _LIST_FORMS:
                v = {"children": v}
            out[k] = canonical(v)
        return out
    if isinstance(value, list):
        return [canonical(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    return float(value)


# The node types whose body may be the list of children itself; filled from the registry.
_LIST_FORMS = set()


def set_list_forms(names):
    _LIST_FORMS.clear()
    _LIST_FORMS.update(names)


_PLAIN_STRING = re.compile(r"[A-Za-z_][A-Za-z0-9_.\-]*\Z")
_YAML_WORDS = {"true", "false", "yes", "no", "on", "off", "null", "y", "n", "~"}


def _scalar(value):
    if value is None:
        return "null"
    if value is True:
        return "true"
    if value is False:
        return "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)  # the shortest text that reads back as the same double
    text = str(value)
    if _PLAIN_STRING.match(text) and text.lower() not in _YAML_WORDS:
        return text
    escaped = text.replace("\\", "\\\\").replace('"', '\\"')
    escaped = "".join(c if c >= " " else f"\\x{ord(c):02x}" for c in escaped)
    return f'"{escaped}"'


def _flat(value):
    """Whether value is written on one line: a scalar, or a list of scalars or short lists."""
    if isinstance(value, dict):
        return not value
    if isinstance(value, list):
        return all(not isinstance(v, (dict, list)) or (isinstance(v, list) and _flat(v)) for v in value)
    return True


def _inline(value):
    if isinstance(value, list):
        return "[" + ", ".join(_inline(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{}"
    return _scalar(value)


def _path_text(path):
    text = ""
    for p in path:
        text += f"[{p}]" if isinstance(p, int) else ("." if text else "") + str(p)
    return text


def to_yaml(document):
    """The document as YAML text, and the key path of each line (line 1 is paths[0])."""
    lines, paths = [], []

    def emit(value, indent, path):
        if isinstance(value, dict):
            for k, v in value.items():
                key = _scalar(str(k))
                if _flat(v):
                    lines.append(f"{' ' * indent}{key}: {_inline(v)}")
                    paths.append(path + [k])
                else:
                    lines.append(f"{' ' * indent}{key}:")
                    paths.append(path + [k])
                    emit(v, indent + 2, path + [k])
        elif isinstance(value, list):
            for i, v in enumerate(value):
                if _flat(v):
                    lines.append(f"{' ' * indent}- {_inline(v)}")
                    paths.append(path + [i])
                elif isinstance(v, dict):
                    # The mapping's first key on the dash's line, the rest below it.
                    start = len(lines)
                    emit(v, indent + 2, path + [i])
                    lines[start] = f"{' ' * indent}- " + lines[start][indent + 2:]
                else:
                    lines.append(f"{' ' * indent}-")
                    paths.append(path + [i])
                    emit(v, indent + 2, path + [i])
        else:
            lines.append(" " * indent + _scalar(value))
            paths.append(path)

    emit(document, 0, [])
    return "\n".join(lines) + "\n", [_path_text(p) for p in paths]


_LOCATION = re.compile(r"^(?P<source>.*?):(?P<line>\d+):(?P<column>\d+): (?P<what>.*)$", re.S)


def locate(message, paths):
    """The parser's message about generated YAML, with the key path of the line it names."""
    m = _LOCATION.match(message)
    if not m:
        return message
    line = int(m["line"])
    if 1 <= line <= len(paths) and paths[line - 1]:
        return f"{message} (at {paths[line - 1]})"
    return message
