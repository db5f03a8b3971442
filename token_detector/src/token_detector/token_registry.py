"""Registered tokens, written to the token file (map_files.token_file) after every change."""

import math

from map_files.token_file import Token, read_tokens, write_tokens

from token_detector import token_anchor

# The seed's duplicate tolerance: approaching a token from different sides
# puts the robot's pose at its edge in different places, up to ~20 cm apart.
DUPLICATE_DISTANCE = 0.20
# A token the map moved by less than this is not worth rewriting the token file for.
RELOCATION_TO_WRITE = 0.005


def any_registered_token_within_distance(position, tokens, threshold=DUPLICATE_DISTANCE):
    """Whether a token lies closer than threshold to position ((x, y, ...) in the map)."""
    return any(math.hypot(token.x - position[0], token.y - position[1]) < threshold
               for token in tokens)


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

    def take_over(self):
        """Start from the tokens in the token file (a restart within the mission); TokenFileError if unreadable."""
        self.tokens = read_tokens(self.path)
        self.captures = [None] * len(self.tokens)   # their scans went with the detector that took them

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
