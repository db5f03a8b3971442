"""The team mates a robot's LiDAR cannot see, put into its scan for its costmaps.

A Burger's body stays below the LDS-01's scan plane, so one robot's scan
passes over another. Each robot shares its pose (pose_tf, in the map frame);
``cut_at_bodies`` shortens every beam that would meet a team mate's body, a
disc round its body centre, so move_base's costmaps mark the team mate as an
obstacle where it stands and clear it by ray tracing once it has moved on,
as they do with walls.
"""
import math

import numpy as np

from grid_navigation.planar import compose, inverse

DONE = "done"                   # the inspector's phase once its tour is over
PLACED = ("touring", DONE)      # the inspector's phases with a localized pose: a team mate counts from then


def robot_names(team):
    """The names of a team given as names or as the simulator's robots list ({name: ..., x: ...})."""
    return [entry["name"] if isinstance(entry, dict) else str(entry) for entry in team]


def heard_within(heard, now, window):
    """The robots of heard (name -> time of its latest sign of life) heard within window s of now."""
    return [name for name, at in heard.items() if now - at <= window]


def still_on_the_way(names, phases, heard, now, silence):
    """The team mates of names whose tour is not over (phases: name -> the inspector's phase) and
    that were heard (heard: name -> time of the last pose) within silence s of now. A robot that
    has finished gives way while one is: it may stand where the others still have to pass. A
    silent one has stopped (for good, or until its nodes come back)."""
    live = set(heard_within(heard, now, silence))
    return [name for name in names if phases.get(name) != DONE and name in live]


def body_centres(teammates, scan_pose, body_offset):
    """(x, y) in the scan's frame of each team mate's body centre.

    teammates: their base_footprint poses (x, y, yaw) in the map; scan_pose: the
    LiDAR's pose in the map; body_offset: m from base_footprint to the body centre,
    forward (the Burger's centre is behind its axle: negative).
    """
    to_scan = inverse(scan_pose)
    return [compose(to_scan, compose(pose, (body_offset, 0.0, 0.0)))[:2] for pose in teammates]


def possible_bodies(centres, own_centre, radius):
    """(kept, left_out): the indices of centres (x, y) farther than radius from own_centre, this
    robot's body centre in the same frame, and of the others. No team mate's centre can be that
    near (a Burger is 138 mm wide, its disc 105 mm in radius), so such a shared pose means that
    one of the two robots' estimates is wrong, most often both amcl clouds sure on one look-alike
    place; cut into the scan it would wall this robot in on every side, and a robot that stands
    still gives its amcl nothing to correct the estimate with.
    """
    ox, oy = own_centre
    near = [math.hypot(x - ox, y - oy) <= radius for x, y in centres]
    return ([i for i, n in enumerate(near) if not n], [i for i, n in enumerate(near) if n])


def cut_at_bodies(ranges, angle_min, angle_increment, range_min, centres, radius):
    """ranges (a LaserScan's) with each beam ended where it enters a disc of radius round one of
    centres (x, y in the scan's frame), if that is nearer than its own return; a beam without a
    return (0, inf or nan, as the LDS-01 reports none) that meets a disc gets that range. A body
    nearer than range_min ends the beam at range_min, where the costmaps still mark it.
    """
    ranges = np.asarray(ranges, dtype=float)
    cut = np.where(np.isfinite(ranges) & (ranges > 0.0), ranges, np.inf)
    angles = angle_min + angle_increment * np.arange(len(ranges))
    directions = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    for cx, cy in centres:
        along = directions @ np.array([cx, cy])
        across_sq = cx * cx + cy * cy - along * along
        meets = (along > 0.0) & (across_sq <= radius * radius)
        entry = along - np.sqrt(np.maximum(0.0, radius * radius - across_sq))
        cut = np.where(meets, np.minimum(cut, np.maximum(entry, range_min)), cut)
    return np.where(np.isinf(cut), ranges, cut)

