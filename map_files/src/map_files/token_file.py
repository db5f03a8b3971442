"""The token file: a JSON list, one object a token.

``{"name": 0, "found": false, "map_position": {"x": 1.0, "y": -2.7, "angle": 0.05}}``
(``name`` is the tag number, ``angle`` the robot's yaw at the capture). Phase 1
writes it, phase 2's scheduler reads it and marks the found flags, the
simulator can take its tokens from one. It is rewritten atomically: a crash
leaves the old file or the new one, never half of one.
"""

import json
import math
from collections import namedtuple

from map_files.atomic_file import write_atomically

Token = namedtuple("Token", "name x y angle found")
Token.__doc__ = """A registered token: tag number, map position (m), capture yaw (rad)."""


class TokenFileError(Exception):
    """A token file is missing, not JSON or not a list of tokens."""

    def __init__(self, path, problem):
        Exception.__init__(self, "%s: %s" % (path, problem))
        self.path = path
        self.problem = problem


def token_to_json(token):
    return {"name": token.name, "found": token.found,
            "map_position": {"x": token.x, "y": token.y, "angle": token.angle}}


def _number(value, what, index):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError("token %d: %s must be a finite number, got %r" % (index, what, value))
    return float(value)


def token_from_json(item, index):
    if not isinstance(item, dict):
        raise ValueError("token %d is not an object" % index)
    for key in ("name", "map_position"):
        if key not in item:
            raise ValueError("token %d has no %r" % (index, key))
    name = item["name"]
    if isinstance(name, bool) or not isinstance(name, int):
        raise ValueError("token %d: name must be an integer tag, got %r" % (index, name))
    found = item.get("found", False)
    if not isinstance(found, bool):
        raise ValueError("token %d: found must be true or false, got %r" % (index, found))
    position = item["map_position"]
    if not isinstance(position, dict) or "x" not in position or "y" not in position:
        raise ValueError("token %d: map_position needs x and y" % index)
    return Token(name, _number(position["x"], "x", index), _number(position["y"], "y", index),
                 _number(position.get("angle", 0.0), "angle", index), found)


def read_tokens(path):
    """Tokens of a token file; TokenFileError names the file and the problem."""
    try:
        with open(path) as stream:
            data = json.load(stream)
    except (IOError, OSError) as error:
        raise TokenFileError(path, "cannot read: %s" % (error.strerror or error))
    except ValueError as error:
        raise TokenFileError(path, "not valid JSON: %s" % error)
    if not isinstance(data, list):
        raise TokenFileError(path, "expected a JSON list of tokens, got %s" % type(data).__name__)
    try:
        tokens = [token_from_json(item, index) for index, item in enumerate(data)]
    except ValueError as error:
        raise TokenFileError(path, str(error))
    names = [token.name for token in tokens]
    if len(set(names)) != len(names):
        raise TokenFileError(path, "duplicate token names")
    return tokens


def write_tokens(path, tokens):
    """Write the token file atomically: a crash leaves the old file or the new one."""
    text = json.dumps([token_to_json(token) for token in tokens], indent=2) + "\n"
    write_atomically(path, text.encode("utf-8"))
