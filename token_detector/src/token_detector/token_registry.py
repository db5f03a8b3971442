"""Registered tokens and the token file.

The token file is a JSON list, one object a token:
``{"name": 0, "found": false, "map_position": {"x": 1.0, "y": -2.7, "angle": 0.05}}``
(``name`` is the tag number, ``angle`` the robot's yaw at the capture). It is
rewritten after every change, atomically: a crash leaves the old file or
the new one, never half of one.
"""

import json
import math
from collections import namedtuple

from map_files.atomic_file import write_atomically

from token_detector import token_anchor

# The seed's duplicate tolerance: approaching a token from different sides
# puts the robot's pose at its edge in different places, up to ~20 cm apart.
DUPLICATE_DISTANCE = 0.20
# A token the map moved by less than this is not worth rewriting the token file for.
RELOCATION_TO_WRITE = 0.005

Token = namedtuple("Token", "name x y angle found")
Token.__doc__ = """A registered token: tag number, map position (m), capture yaw (rad)."""


class TokenFileError(Exception):
    """A token file is missing, not JSON or not a list of tokens."""

    def __init__(self, path, problem):
        Exception.__init__(self, "%s: %s" % (path, problem))
        self.path = path
        self.problem = problem


def any_registered_token_within_distance(position, tokens, threshold=DUPLICATE_DISTANCE):
    """Whether a token lies closer than threshold to position ((x, y, ...) in the map)."""
    return any(math.hypot(token.x - position[0], token.y - position[1]) < threshold
               for token in tokens)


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


class TokenRegistry(object):
    """The tokens found so far; writes the token file on every change.

    path: token file to (re)write, or None to keep the tokens in memory only.
    threshold: duplicate tolerance (m) of ``is_registered``.

    A token registered with the scan of its capture (token_anchor.Anchor)
    follows the SLAM map's corrections: before a new token is judged a
    duplicate, the registered ones that may be it are relocated on the
    current map, and ``relocate_all`` moves every token onto the map that
    is saved with the token file.
    """

    def __init__(self, path=None, threshold=DUPLICATE_DISTANCE):
        self.path = path
        self.threshold = float(threshold)
        self.tokens = []
        self.captures = []      # per token: (x, y) at the capture and its Anchor, or None
        self._walls = None      # (map, token_anchor.WallDistance) of the last map used

    def __len__(self):
        return len(self.tokens)

    def is_registered(self, position):
        return any_registered_token_within_distance(position, self.tokens, self.threshold)

    def register(self, x, y, angle, anchor=None, grid=None):
        """Add a token with the next tag number; return it, or None for a duplicate.

        anchor: the capture's token_anchor.Anchor; grid: the current SLAM map
        (OccupancyMap). With a grid, the tokens near (x, y) are first moved to
        where it puts them.
        """
        if grid is not None:
            self._relocate(grid, near=(x, y))
        if self.is_registered((x, y)):
            return None
        token = Token(len(self.tokens), float(x), float(y), float(angle), False)
        self._commit(self.tokens + [token])
        self.captures.append(None if anchor is None else ((float(x), float(y)), anchor))
        return token

    def relocate_all(self, grid):
        """Move every token with an anchor to where grid puts it; the file follows.

        Returns the largest move (m).
        """
        before = list(self.tokens)
        self._relocate(grid)
        return max([math.hypot(a.x - b.x, a.y - b.y) for a, b in zip(before, self.tokens)] or [0.0])

    def _relocate(self, grid, near=None):
        if self._walls is None or self._walls[0] is not grid:
            self._walls = (grid, token_anchor.WallDistance(grid))
        walls = self._walls[1]
        # A token can be taken for the new one only if the map moved it less than REACH.
        reach = self.threshold + token_anchor.REACH
        tokens = list(self.tokens)
        for index, capture in enumerate(self.captures):
            token = tokens[index]
            if capture is None or (near is not None and math.hypot(token.x - near[0], token.y - near[1]) > reach):
                continue
            x, y = token_anchor.relocate(walls, capture[1], capture[0])
            tokens[index] = token._replace(x=x, y=y)
        if any(math.hypot(a.x - b.x, a.y - b.y) > RELOCATION_TO_WRITE for a, b in zip(tokens, self.tokens)):
            self._commit(tokens)

    def _commit(self, tokens):
        if self.path is not None:
            write_tokens(self.path, tokens)
        # Only what made it into the file counts as registered.
        self.tokens = tokens
