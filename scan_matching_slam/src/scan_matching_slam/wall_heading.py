"""Heading from walls that meet at right angles.

The labyrinth is built from lattice pieces: every wall runs along one of two
perpendicular directions. A scan therefore tells the robot's heading modulo
a quarter turn, absolutely, from the directions of the walls it sees. Scan
matching only tells the heading relative to the map built so far, and an
error of a few milliradians made while mapping a new corridor stays in the
map for good: 0.01 rad bends a wall 5 m away by 5 cm. Used as a heading
measurement, the walls' direction keeps the map straight (a Manhattan-world
constraint, as in Coughlan and Yuille's "Manhattan world", 1999).

``wall_direction(points, sigmas, origin)`` estimates the direction phi (rad,
in [-pi/4, pi/4)) of the walls in the frame of the points:

1. local directions: a line through each end point and its neighbours (in
   scan order, while consecutive end points lie close together); their
   directions, taken four times to fold the quarter turns onto each other,
   give a first circular mean;
2. refinement: the end points rotated by that estimate fall into walls
   along x (nearly constant y) and along y; each wall is a run of points
   whose across-wall coordinate stays within ``wall_width``. The remaining
   small rotation is the least-squares slope of the points along their
   walls, each weighed by its noise across the wall (range noise sigmas
   along its beam from origin), and its standard deviation follows from
   the scatter across them.

It returns (phi, sigma) or None when the scan shows too little straight wall.
"""

import math

import numpy as np

QUARTER = 0.5 * math.pi
# m: how far a wall's face departs from a straight line (build, rasterisation), beyond range noise.
WALL_NOISE = 0.005
# Least concentration (mean resultant length) of the local directions, taken
# four times: scans in the labyrinth worlds give 0.66 or more (median 0.88), a round room 0.
MIN_CONCENTRATION = 0.5


def wrap_quarter(angle):
    """angle folded into [-pi/4, pi/4)."""
    return (angle + 0.5 * QUARTER) % QUARTER - 0.5 * QUARTER


def local_directions(points, neighbours, max_gap):
    """Direction (rad) of a line fitted through each point's window, NaN where the window
    breaks (a gap over max_gap) or is not a line."""
    count = len(points)
    half = neighbours
    directions = np.full(count, np.nan)
    if count < 2 * half + 1:
        return directions
    index = np.arange(half, count - half)[:, None] + np.arange(-half, half + 1)[None, :]
    window = points[index]                                    # (M, 2 half + 1, 2)
    gaps = np.hypot(*np.diff(window, axis=1).transpose(2, 0, 1))
    centred = window - window.mean(axis=1, keepdims=True)
    xx = (centred[:, :, 0] ** 2).mean(axis=1)
    yy = (centred[:, :, 1] ** 2).mean(axis=1)
    xy = (centred[:, :, 0] * centred[:, :, 1]).mean(axis=1)
    direction = 0.5 * np.arctan2(2.0 * xy, xx - yy)
    spread = np.hypot(0.5 * (xx - yy), xy)
    across = 0.5 * (xx + yy) - spread                          # small eigenvalue
    along = 0.5 * (xx + yy) + spread
    line = (gaps.max(axis=1) <= max_gap) & (across < 0.05 * along)
    directions[half:count - half] = np.where(line, direction, np.nan)
    return directions


def wall_runs(along, across, width, min_points, min_length):
    """Index arrays of the walls among points: runs of sorted across-coordinates within width."""
    order = np.argsort(across)
    breaks = np.nonzero(np.diff(across[order]) > width)[0] + 1
    runs = []
    for run in np.split(order, breaks):
        if len(run) >= min_points and np.ptp(along[run]) >= min_length:
            runs.append(run)
    return runs


def wall_direction(points, sigmas, origin=(0.0, 0.0), neighbours=3, max_gap=0.1, wall_width=0.08,
                   min_points=8, min_length=0.3, iterations=3):
    """(phi, sigma) of the walls in points (N, 2, in scan order), or None.

    sigmas: each end point's range noise (m); origin: the sensor's position
    in the points' frame. phi in [-pi/4, pi/4): the walls run along phi and
    phi + pi/2. sigma: its standard deviation (rad).
    """
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    beams = points - np.asarray(origin, dtype=float)
    beams /= np.maximum(np.hypot(beams[:, 0], beams[:, 1]), 1e-9)[:, None]
    variances = np.asarray(sigmas, dtype=float) ** 2
    directions = local_directions(points, neighbours, max_gap)
    on_line = ~np.isnan(directions)
    if on_line.sum() < 2 * min_points:
        return None
    folded = 4.0 * directions[on_line]
    sin_sum, cos_sum = np.sin(folded).sum(), np.cos(folded).sum()
    if math.hypot(sin_sum, cos_sum) < MIN_CONCENTRATION * len(folded):
        return None     # the lines point every way: no two perpendicular directions
    phi = 0.25 * math.atan2(sin_sum, cos_sum)
    sigma = None
    for _ in range(iterations):
        c, s = math.cos(phi), math.sin(phi)
        x = c * points[:, 0] + s * points[:, 1]      # the points turned by -phi
        y = -s * points[:, 0] + c * points[:, 1]
        beam_x = c * beams[:, 0] + s * beams[:, 1]
        beam_y = -s * beams[:, 0] + c * beams[:, 1]
        near = on_line & (np.abs(wrap_quarter(directions - phi)) < 0.2)
        along_x = near & (np.abs(np.cos(directions - phi)) > 0.5)
        # Walls along x: y - slope * x is constant on each; along y: x + slope * y is.
        # The LDS-01 errs along its beam, so a point's error across its wall is
        # the range error times the cosine of the incidence angle.
        numerator = denominator = 0.0
        walls = []
        for mask, u, v, across_beam, sign in ((along_x, x, y, beam_y, 1.0),
                                             (near & ~along_x, y, x, beam_x, -1.0)):
            picked = np.nonzero(mask)[0]
            for run in wall_runs(u[picked], v[picked], wall_width, min_points, min_length):
                index = picked[run]
                weight = 1.0 / (variances[index] * across_beam[index] ** 2 + WALL_NOISE ** 2)
                du = u[index] - np.dot(weight, u[index]) / weight.sum()
                dv = v[index] - np.dot(weight, v[index]) / weight.sum()
                numerator += sign * np.dot(weight * du, dv)
                denominator += np.dot(weight * du, du)
                walls.append((du, dv, weight, sign))
        if not walls or denominator <= 0.0:
            return None
        slope = numerator / denominator
        phi = wrap_quarter(phi + slope)
        chi2 = sum(np.dot(weight, (dv - sign * slope * du) ** 2) for du, dv, weight, sign in walls)
        dof = max(sum(len(du) for du, _, _, _ in walls) - len(walls) - 1, 1)
        # Scatter beyond the noise model (a wall not quite straight) widens sigma, never narrows it.
        sigma = math.sqrt(max(chi2 / dof, 1.0) / denominator)
    return phi, sigma
