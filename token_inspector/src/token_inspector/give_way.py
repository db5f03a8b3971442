"""Two robots of a team that meet where neither can pass the other: the rule both know.

Each touring robot shares its pose (pose_tf) and its move_base plan. A robot
stands in a team mate's way when it is within ``clearance`` of the first
``horizon`` m of the mate's plan; two robots meet when they are within
``meet_distance`` of each other. Of two that meet, a robot gives way when it
stands in the other's way and the other does not stand in its own (the other
has somewhere to go that this one blocks), or when each stands in the other's
way and its name sorts after the other's. Both robots judge the same shared
poses and plans, so one of them gives way and the other drives on. A robot
that drives ahead of the other, its plan leaving the way the other's plan
goes on there, does not give way: the other follows it (measured on the lab
world: three robots in one corridor gave way to each other in turn, the first
of a convoy to the one behind it, for minutes). Two robots that touch
(``touch_distance``) with neither in the other's way, as when both lost their
plans to each other's bodies in their costmaps, are a meeting too: the later
name backs off (measured on the lab world: two robots stood touching for 300 s,
neither with a plan, so neither in the other's way).

Each robot also shares whom it gives way to and since when. A robot never gives
way to a mate that gives way to it, and of two that each gave way to the other
(one's drive to its refuge put the other in its way, or each judged before it
heard the other) the later to begin drives on, of two at one time the earlier
name (measured on the lab world: two robots in one room both stood at refuges
for the whole ``max_wait``, then did it again).

Giving way (``GiveWay``): the robot drives to a refuge, the nearest point it
reaches without passing the other robot that lies ``clearance`` from the
other's place and whole plan (``refuge``), and stands there until the other no
longer has this robot in its way and is ``meet_distance`` away or stands (it
has no plan: arrived) out of touch, or for ``max_wait`` s at most; then it
carries on to its own goal.
"""
import math

import numpy as np

from grid_navigation.geodesic import geodesic_distances

GO_ON, DRIVE, STAND = "go_on", "drive", "stand"     # GiveWay.step's answers


def path_distances(xs, ys, path):
    """Distance of each point (arrays xs, ys) to a polyline path (N x 2; inf when empty)."""
    path = np.asarray(path, dtype=float).reshape(-1, 2)
    xs, ys = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
    nearest = np.full(np.broadcast(xs, ys).shape, np.inf)
    for a, b in zip(path, path[1:]) if len(path) > 1 else ((p, p) for p in path):
        ab = b - a
        t = np.clip(((xs - a[0]) * ab[0] + (ys - a[1]) * ab[1]) / max(ab.dot(ab), 1e-12), 0.0, 1.0)
        nearest = np.minimum(nearest, np.hypot(xs - a[0] - t * ab[0], ys - a[1] - t * ab[1]))
    return nearest


def near_path(point, path, clearance):
    """True when (x, y) point is within clearance of a polyline path (an N x 2 array)."""
    return bool(path_distances(point[0], point[1], path) <= clearance)


def path_ahead(path, horizon):
    """The first horizon m of a polyline path."""
    path = np.asarray(path, dtype=float).reshape(-1, 2)
    if len(path) < 2:
        return path
    run = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
    return path[run <= horizon]


class Mate(object):
    """A team mate as a robot sees it: name, (x, y) on the map, plan (N x 2, empty without a goal),
    giving_way: (the name of the robot it gives way to, the time it began) or None."""

    def __init__(self, name, position, plan, giving_way=None):
        self.name, self.position, self.plan = name, tuple(position), np.asarray(plan, dtype=float).reshape(-1, 2)
        self.giving_way = giving_way

    def yields_to(self, robot):
        return self.giving_way is not None and self.giving_way[0] == robot


def leaving_direction(path, index, run):
    """The unit direction from path[index] to its first point run m farther along, None when
    the path ends first or has no length there."""
    for point in path[index + 1:]:
        step = point - path[index]
        length = math.hypot(*step)
        if length >= run:
            return step / length
    return None


def drives_ahead(position, plan, mate_plan, run):
    """Does a robot at position with plan leave the way mate_plan goes on from there (both
    headed within 90 degrees of each other over their next run m)?"""
    plan, mate_plan = np.asarray(plan, dtype=float).reshape(-1, 2), np.asarray(mate_plan, dtype=float).reshape(-1, 2)
    if not len(plan) or not len(mate_plan):
        return False
    nearest = int(np.argmin(np.hypot(mate_plan[:, 0] - position[0], mate_plan[:, 1] - position[1])))
    mine, its = leaving_direction(plan, 0, run), leaving_direction(mate_plan, nearest, run)
    return mine is not None and its is not None and float(mine.dot(its)) > 0.0


def yields_to(me, position, plan, mates, meet_distance, clearance, horizon, touch_distance):
    """The mate robot me gives way to (its name sorts first among several), None to drive on."""
    ahead = path_ahead(plan, horizon)
    for mate in sorted(mates, key=lambda mate: mate.name):
        apart = math.hypot(mate.position[0] - position[0], mate.position[1] - position[1])
        if apart > meet_distance or mate.yields_to(me):
            continue
        its_way = path_ahead(mate.plan, horizon)
        in_its_way = near_path(position, its_way, clearance)
        in_my_way = near_path(mate.position, ahead, clearance)
        if in_its_way and not in_my_way and drives_ahead(position, ahead, its_way, clearance):
            continue
        if in_its_way and (not in_my_way or me > mate.name):
            return mate
        if apart < touch_distance and not in_its_way and not in_my_way and me > mate.name:
            return mate
    return None


def refuge(free, resolution, origin, position, mate, clearance):
    """The nearest point (x, y) on the free grid that position reaches without passing mate and
    that lies clearance from mate's place and plan; None when there is none.

    free: boolean grid of the cells the robot's centre may occupy, row 0 at the bottom, cell
    (0, 0)'s corner at origin (x, y) (grid_navigation.geodesic.FreeSpace's); position: a point
    in a free cell.
    """
    rows, cols = np.indices(free.shape)
    xs = origin[0] + (cols + 0.5) * resolution
    ys = origin[1] + (rows + 0.5) * resolution
    # The mate's side only of the disc round it: two robots may stand nearer than clearance.
    to_mate = np.hypot(xs - mate.position[0], ys - mate.position[1])
    body = (to_mate < clearance) & (to_mate < np.hypot(xs - position[0], ys - position[1]))
    distances = geodesic_distances(free & ~body, resolution, origin, position)
    occupied = np.vstack([[mate.position], _thinned(mate.plan, clearance / 4.0)])
    off_path = ~body & (path_distances(xs, ys, occupied) >= clearance)
    candidates = np.where(off_path & np.isfinite(distances), distances, np.inf)
    best = np.unravel_index(np.argmin(candidates), candidates.shape)
    if not np.isfinite(candidates[best]):
        return None
    return (float(xs[best]), float(ys[best]))


def _thinned(path, spacing):
    """The points of path (N x 2) at least spacing apart, both ends kept: the same clearance test
    on a fraction of the segments (a planner's path has a point every cell)."""
    if len(path) < 3:
        return path
    keep = [0]
    for i in range(1, len(path) - 1):
        if math.hypot(*(path[i] - path[keep[-1]])) >= spacing:
            keep.append(i)
    return path[keep + [len(path) - 1]]


class GiveWay(object):
    """One robot's side of the rule, over time.

    step(now, position, plan, mates, find_refuge) answers GO_ON (drive to the goal), DRIVE (to
    ``self.refuge``) or STAND (at the refuge, or where the robot is when it found none);
    find_refuge(mate) is refuge() on the robot's map. ``mate`` is the name given way to and
    ``since`` the time it began, what the robot shares with its mates (their Mate.giving_way);
    ``ended`` says how the latest giving way ended.
    """

    def __init__(self, me, meet_distance=1.0, clearance=0.3, horizon=2.0, max_wait=30.0, touch_distance=0.25):
        self.me = me
        self.meet_distance = float(meet_distance)
        self.clearance = float(clearance)
        self.touch_distance = float(touch_distance)
        self.horizon = float(horizon)
        self.max_wait = float(max_wait)
        self.mate = self.refuge = self.since = self.ended = None

    def step(self, now, position, plan, mates, find_refuge):
        if self.mate is None:
            mate = yields_to(self.me, position, plan, mates, self.meet_distance, self.clearance, self.horizon,
                             self.touch_distance)
            if mate is None:
                return GO_ON
            self.mate, self.since, self.refuge = mate.name, now, find_refuge(mate)
            return DRIVE if self.refuge is not None else STAND
        mate = next((mate for mate in mates if mate.name == self.mate), None)
        self.ended = self._ended(now, mate, position)
        if self.ended is not None:
            self.mate = self.refuge = self.since = None
            return GO_ON
        return DRIVE if self.refuge is not None else STAND

    def _ended(self, now, mate, position):
        """Why giving way to mate (None: it is no longer placed) is over, None while it is not."""
        if mate is None:
            return "%s is out of sight" % self.mate
        if now - self.since >= self.max_wait:
            return "waited %.0f s for %s" % (self.max_wait, mate.name)
        if self._passed(mate, position):
            return "%s has passed" % mate.name
        if mate.yields_to(self.me) and (mate.giving_way[1], self.me) < (self.since, mate.name):
            return "%s gives way to this robot" % mate.name
        return None

    def _passed(self, mate, position):
        """The mate no longer has position in its way, and it is far or it stands out of touch."""
        apart = math.hypot(mate.position[0] - position[0], mate.position[1] - position[1])
        stands = not len(mate.plan) and apart >= self.touch_distance
        return (apart > self.meet_distance or stands) and not near_path(position, path_ahead(mate.plan, self.horizon),
                                                                        self.clearance)
