"""The scheduler: which token to drive to next, and which are found.

Each request reports the token just reached (or -1) and asks for the next
goal. The scheduler marks the reported token found, plans the visiting order
of the remaining tokens from the robot's current pose, and answers with the
first of them: replanning every time keeps the order right whatever the
robot did in between (a detour, a kidnapping, a restart of the scheduler).

Strategies:

- ``shortest_tour``: the order of the shortest open tour over path lengths
  (tour.shortest_tour: exact up to 13 tokens);
- ``nearest``: the seed's choice, the remaining token closest to the robot
  (then greedily on from there, which only matters for ``plan``).

A token the robot could not reach is reported skipped (``skip``): it is
handed out again only when no token skipped fewer times is left, and after
``max_skips`` reports it is given up, so that a token a moved wall has shut
off is reported rather than driven at forever.

The found state lives in the token file's own ``found`` field, written
atomically (token_registry.write_tokens) every time a token is found:
the file the contract already defines carries it, so there is no second file
to keep in step with the first, and a restarted scheduler that reads the
file resumes where the old one stopped. ``save`` is the hook that writes it.
"""

import math
import os

import numpy as np

from map_files.token_file import TokenFileError, read_tokens
from token_inspector import tour

STRATEGIES = ("shortest_tour", "nearest")
NOTHING_FOUND = -1   # id_found of a request that reports no token


class ScheduleError(Exception):
    """A request the scheduler cannot serve; the scheduler itself carries on."""


def load_tokens(path):
    """Tokens of a token file; TokenFileError names the file and the problem.

    Beyond token_registry's checks, a file with no tokens is an error too:
    phase 1 found something, or the wrong file was given.
    """
    if os.path.isfile(path) and os.path.getsize(path) == 0:
        raise TokenFileError(path, "the file is empty")
    tokens = read_tokens(path)
    if not tokens:
        raise TokenFileError(path, "the file lists no tokens")
    return tokens


class Scheduler(object):
    """Tokens, their found flags and the choice of the next goal.

    tokens: token_registry.Token list (found flags as read from the file).
    path_length(x, y, name): path length (m) from (x, y) to token name, inf
        when unreachable; raises ValueError for a token that cannot be a goal
        or a point off the map.
    save(tokens): called with the updated token list after every change of
        the found flags (None: keep them in memory only).
    max_skips: reports of a token as unreachable before it is given up.
    skips: {token name: reports} of an earlier scheduler of this tour, so
        that a restarted one does not hand out a given-up token again.
    """

    def __init__(self, tokens, path_length, strategy="shortest_tour", save=None, max_skips=2, skips=None):
        if strategy not in STRATEGIES:
            raise ValueError("unknown strategy %r (use one of %s)" % (strategy, ", ".join(STRATEGIES)))
        if max_skips < 1:
            raise ValueError("max_skips must be at least 1, got %r" % max_skips)
        self.tokens = list(tokens)
        self.path_length = path_length
        self.strategy = strategy
        self.save = save
        self.max_skips = int(max_skips)
        self.skips = dict(skips or {})     # token name -> times reported unreachable
        # Ask for each token's length to itself: the path-length source
        # rejects the tokens it can never lead to (in a wall, off the map).
        self.skipped = {}
        valid = []
        for token in self.tokens:
            try:
                path_length(token.x, token.y, token.name)
            except ValueError as error:
                self.skipped[token.name] = str(error)
                continue
            valid.append(token)
        self._valid = valid
        self._index = {token.name: i for i, token in enumerate(valid)}
        lengths = np.array([[path_length(a.x, a.y, b.name) for b in valid] for a in valid])
        # Grid geodesics are symmetric up to rounding; the local search needs them exactly so.
        self._costs = 0.5 * (lengths + lengths.T) if len(valid) else lengths.reshape(0, 0)

    def remaining(self):
        """The valid tokens neither found nor given up yet, in file order."""
        return [token for token in self._valid if not token.found and not self.given_up(token.name)]

    def given_up(self, name):
        return self.skips.get(name, 0) >= self.max_skips

    def _position(self, name):
        """Index of token name in tokens; ScheduleError for an unknown name."""
        for i, token in enumerate(self.tokens):
            if token.name == name:
                return i
        raise ScheduleError("unknown token id %d (known: %s)"
                            % (name, ", ".join(str(n) for n in sorted(t.name for t in self.tokens))))

    def token(self, name):
        """The token called name; ScheduleError for an unknown name."""
        return self.tokens[self._position(name)]

    def costs_between(self, tokens):
        """Path lengths between the given valid tokens, a matrix in their order."""
        columns = [self._index[token.name] for token in tokens]
        return self._costs[np.ix_(columns, columns)]

    def skip(self, name):
        """Token name could not be reached; True when that gives it up. ScheduleError for an unknown name."""
        self._position(name)
        self.skips[name] = self.skips.get(name, 0) + 1
        return self.given_up(name)

    def mark_found(self, name):
        """Mark token name found (again is harmless); ScheduleError for an unknown name."""
        i = self._position(name)
        token = self.tokens[i]
        if token.found:
            return
        self.tokens[i] = token._replace(found=True)
        if name in self._index:
            self._valid[self._index[name]] = self.tokens[i]
        if self.save is not None:
            self.save(self.tokens)

    def plan(self, robot_xy, leave=()):
        """Remaining tokens in visiting order from robot_xy, under the strategy.

        Tokens named in leave (other robots hold them) and tokens the robot
        cannot reach from where it stands are left out; ScheduleError when
        the latter leaves none.
        """
        remaining = [token for token in self.remaining() if token.name not in leave]
        if not remaining:
            return []
        fewest = min(self.skips.get(token.name, 0) for token in remaining)
        remaining = [token for token in remaining if self.skips.get(token.name, 0) == fewest]
        try:
            start = np.array([self.path_length(robot_xy[0], robot_xy[1], token.name)
                              for token in remaining])
        except ValueError as error:
            raise ScheduleError("no path from the robot at (%.2f, %.2f): %s"
                                % (robot_xy[0], robot_xy[1], error))
        reachable = [i for i, length in enumerate(start) if math.isfinite(length)]
        if not reachable:
            raise ScheduleError("no remaining token (%s) is reachable from the robot at (%.2f, %.2f)"
                                % (", ".join(str(t.name) for t in remaining), robot_xy[0], robot_xy[1]))
        tokens = [remaining[i] for i in reachable]
        start = start[reachable]
        costs = self.costs_between(tokens)
        if self.strategy == "nearest":
            order = tour.nearest_neighbour(start, costs)
        else:
            order = tour.shortest_tour(start, costs)
        return [tokens[i] for i in order]

    def next_goal(self, robot_xy, id_found=NOTHING_FOUND):
        """Mark id_found (unless -1) and return the next token to visit, None when none is left
        (all found or given up).

        An unknown id_found raises ScheduleError before anything changes.
        """
        if id_found != NOTHING_FOUND:
            self.mark_found(id_found)
        order = self.plan(robot_xy)
        return order[0] if order else None


def handout_order(scheduler, start):
    """Token names in the order the scheduler hands them to a robot that reaches each one.

    Tour benchmarks and tests replay a whole tour with it, without a robot.
    """
    order, position, found = [], start, -1
    while True:
        goal = scheduler.next_goal(position, found)
        if goal is None:
            return order
        order.append(goal.name)
        position, found = (goal.x, goal.y), goal.name
