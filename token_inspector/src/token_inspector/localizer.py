"""When is the robot localized? The WallLocalizer's gate on amcl's estimate.

At the start of phase 2 the robot stands somewhere in the known labyrinth
(kidnapped). The inspector asks amcl for global localization and then
wall-follows, so the scans keep changing and the particle cloud can
collapse onto the one place that explains them. The estimate is trusted
once all of these hold:

- at least ``min_time`` seconds have passed since global localization
  started: right after the spread the covariance of a few look-alike
  clusters may already be small by chance (the seed waited 3 s);
- the variances of x, y and yaw (the diagonal entries 0, 7 and 35 of
  amcl_pose's row-major 6 x 6 covariance) are all below their thresholds
  (seed: 0.007 for each). z, roll and pitch do not exist for a ground robot
  and the off-diagonal terms say nothing about how sure amcl is;
- beyond the seed: the estimate has come ``confirm_distance`` metres
  (straight line) from where it was first sure, or ``confirm_path``
  metres along its way (measured between points ``PATH_STEP`` apart),
  with the scan of every estimate on the way fitting the map there (a
  share of at least ``min_agreement``, see grid_navigation.scan_agreement). A tight cloud in a look-alike place
  fits its first scans, but not those a few metres on. The path alone is
  not enough: a wall follower circling a small island (lab: 1.3 m by
  0.3 m) goes round a loop that a look-alike loop elsewhere fits for a
  metre or two; the straight line alone never passes there. On the way
  amcl may be unsure for a while (its yaw variance passes 0.007 in every
  turn, for seconds): such estimates neither start nor pass a stretch, but
  they do not end it and their way counts; a scan that does not fit, or a
  jump between two estimates, ends it. (Measured on the lab map 5token_full:
  counting the way of sure estimates only, the jump from the last sure one
  to the next after a long turn ended stretch after stretch of a cloud
  within 3 cm of the truth, and the gate never passed in 300 s.)
  The heading must also have turned by ``confirm_turn`` on the way: a
  straight corridor fits every straight corridor of the map, at any
  heading (measured on phase 1's gmapping map of the lab world: 1.2 m
  straight along a corridor, every scan fitting 98-100 %, passed a place
  1.36 m and 90 degrees off); a corner or a wall end is what tells
  corridors apart. confirm_distance and confirm_turn 0 give the seed's gate.

A cloud that is sure on a look-alike place stays sure: amcl's recovery is
off (as TurtleBot3 runs it), and nothing in the scans pulls it away. Once
amcl has been sure for ``max_misfit_time`` seconds and fewer than
``STUCK_FIT_SHARE`` of its scans in that time fitted the map, the gate calls
the cloud ``stuck`` and the caller spreads it again (measured on phase 1's
gmapping map of the lab world: amcl was sure 3 s after the spread, 62-86 %
of its beams on walls, and stayed there for the 120 s until the next
spread; twice in one phase 2). A look-alike fits now and then: in a square
room with one door, the cloud turned by half a turn about the room's
centre had 80-92 % of its beams on walls (the right one 94-100 %), so
the one scan in ten that fitted kept a "no scan fitted" clock from ever
running out, and the robot waited for the next spread every time (the
world of team_killed_robot.test: 155 s and more).

Only estimates computed after the start count: an amcl_pose from before
global localization describes the old, wrong belief.
"""

import math
from collections import deque, namedtuple
from statistics import median

from grid_navigation.planar import normalize_angle
from token_detector.arbiter import Arbiter
from token_detector.unstick import Unstick
from token_detector.wall_following import left_wall_behaviours
from token_inspector.runners import MotionGuard

# Index of the x, y and yaw variances in a row-major 6 x 6 covariance.
COVARIANCE_X, COVARIANCE_Y, COVARIANCE_YAW = 0, 7, 35
# m between two estimates of a confirming stretch beyond which the cloud, not the robot,
# moved: amcl updates every 0.2 m or so (turtlebot3's update_min_d) and a recovery or a
# re-converged cloud moves the mean farther.
MAX_STEP = 0.5
# m between the points the way is measured over. amcl's mean jitters by a cm or two at every
# update, five a second while the robot turns in place, and summed step by step that jitter
# alone made 3 m of way in 36 s in a dead end (lab mission, phase 1's gmapping map: the gate
# passed a look-alike place 2.3 m off).
PATH_STEP = 0.1
# Share of a sure cloud's scans that must fit the map over max_misfit_time for it not to be
# stuck: a right cloud fits nearly all of them, one on a look-alike place a few.
STUCK_FIT_SHARE = 0.5

Estimate = namedtuple("Estimate", "stamp x y yaw var_x var_y var_yaw")
Estimate.__doc__ = """One amcl_pose: stamp (s), pose in the map frame, variances of x, y (m^2), yaw (rad^2)."""


def describe(estimate):
    """The estimate for the log: its pose, its stamp (its scan's) and its variances."""
    return ("(%.3f, %.3f, %.3f) at t=%.3f s (variances x %.4f, y %.4f, yaw %.4f)"
            % (estimate.x, estimate.y, estimate.yaw, estimate.stamp, estimate.var_x, estimate.var_y,
               estimate.var_yaw))


def estimate_from_covariance(stamp, pose, covariance):
    """Estimate from a planar pose (x, y, yaw) and a 36-entry row-major covariance."""
    if len(covariance) != 36:
        raise ValueError("a pose covariance has 36 entries, got %d" % len(covariance))
    return Estimate(float(stamp), pose[0], pose[1], pose[2], float(covariance[COVARIANCE_X]),
                    float(covariance[COVARIANCE_Y]), float(covariance[COVARIANCE_YAW]))


class Stretch(object):
    """The confirming stretch: from the first sure estimate to the latest one.

    along: m of way, measured between points PATH_STEP apart. turned: rad between the
    headings farthest apart on the way (unwrapped), which jitter barely widens.
    """

    def __init__(self, estimate):
        self.first = self.latest = self.waypoint = estimate
        self.along = 0.0
        self.heading = self.heading_low = self.heading_high = estimate.yaw

    def extend(self, estimate):
        step = math.hypot(estimate.x - self.waypoint.x, estimate.y - self.waypoint.y)
        if step >= PATH_STEP:
            self.waypoint, self.along = estimate, self.along + step
        self.heading += normalize_angle(estimate.yaw - self.latest.yaw)
        self.heading_low = min(self.heading_low, self.heading)
        self.heading_high = max(self.heading_high, self.heading)
        self.latest = estimate

    @property
    def straight(self):
        return math.hypot(self.latest.x - self.first.x, self.latest.y - self.first.y)

    @property
    def turned(self):
        return self.heading_high - self.heading_low


class LocalizationGate(object):
    """Decides from amcl estimates when the localization can be trusted.

    min_time: s after start() before any estimate may pass.
    max_var_x, max_var_y, max_var_yaw: variance thresholds (seed: 0.007 each).
    min_agreement: share of each confirming estimate's scan that must fit the map.
    confirm_distance, confirm_path: m the estimate must come in a straight
    line, or along its way, while confirming.
    confirm_turn: rad the heading must also have turned on that way.
    max_misfit_time: s of sure estimates, fewer than STUCK_FIT_SHARE of their scans
    fitting, before the cloud is stuck (0: never).
    relocalize_time: s after start() before a try that has not passed is given up
    (0: never).
    """

    def __init__(self, min_time=3.0, max_var_x=0.007, max_var_y=0.007, max_var_yaw=0.007,
                 min_agreement=0.9, confirm_distance=2.0, confirm_path=3.0, confirm_turn=1.5,
                 max_misfit_time=8.0, relocalize_time=120.0):
        if min_time < 0.0:
            raise ValueError("min_time must not be negative, got %r" % min_time)
        if min(max_var_x, max_var_y, max_var_yaw) <= 0.0:
            raise ValueError("variance thresholds must be positive")
        if not 0.0 <= min_agreement <= 1.0:
            raise ValueError("min_agreement is a share in [0, 1], got %r" % min_agreement)
        if min(confirm_distance, confirm_path, confirm_turn) < 0.0:
            raise ValueError("confirm distances and turn must not be negative, got %r, %r and %r"
                             % (confirm_distance, confirm_path, confirm_turn))
        if min(max_misfit_time, relocalize_time) < 0.0:
            raise ValueError("max_misfit_time and relocalize_time must not be negative, got %r and %r"
                             % (max_misfit_time, relocalize_time))
        self.min_time = float(min_time)
        self.max_var = (float(max_var_x), float(max_var_y), float(max_var_yaw))
        self.min_agreement = float(min_agreement)
        self.confirm_distance = float(confirm_distance)
        self.confirm_path = float(confirm_path)
        self.confirm_turn = float(confirm_turn)
        self.max_misfit_time = float(max_misfit_time)
        self.relocalize_time = float(relocalize_time)
        self.started = None
        self.confirming = None  # the Stretch being confirmed
        self.localized = None   # the Estimate that passed the gate
        # (estimate, fits) of the sure estimates with a measured scan, the first one at or before
        # max_misfit_time before the latest
        self.verdicts = deque()

    def start(self, now):
        """Global localization was triggered at time now (s): forget any earlier result."""
        self.started = float(now)
        self.confirming = None
        self.localized = None
        self.verdicts.clear()

    @property
    def stuck(self):
        """Has amcl been sure for max_misfit_time with most of its scans not fitting the map?"""
        if self.max_misfit_time == 0.0 or len(self.verdicts) < 2:
            return False
        return (self.verdicts[-1][0].stamp - self.verdicts[0][0].stamp >= self.max_misfit_time
                and self._fitted() < STUCK_FIT_SHARE * len(self.verdicts))

    def _fitted(self):
        return sum(fits for _, fits in self.verdicts)

    def respread_reason(self, now):
        """Why the particles must be spread again at time now (s); None while this try goes on."""
        if self.localized is not None or self.started is None:
            return None
        if self.stuck:
            sure = self.verdicts[-1][0]
            return ("amcl has been sure for %.0f s, last at (%.2f, %.2f, %.2f), and %d of its %d scans fitted the "
                    "map there: a look-alike place" % (self.max_misfit_time, sure.x, sure.y, sure.yaw,
                                                      self._fitted(), len(self.verdicts)))
        if 0.0 < self.relocalize_time < now - self.started:
            # A cloud that never settles where the scans fit, sure or not.
            return "not localized %.0f s after global localization" % self.relocalize_time
        return None

    def confident(self, estimate):
        """Are all three variances of estimate below their thresholds?"""
        variances = (estimate.var_x, estimate.var_y, estimate.var_yaw)
        return all(var < limit for var, limit in zip(variances, self.max_var))

    def fits(self, agreement):
        """Does a scan with this share of beams on the map's walls fit? (None: not measured.)"""
        if self.min_agreement == 0.0:
            return True
        return agreement is not None and agreement >= self.min_agreement

    def update(self, estimate, agreement=None):
        """Take one estimate and the share of its scan on the map's walls there.

        True once the robot counts as localized (it stays so).
        """
        if self.localized is not None:
            return True
        if self.started is None or estimate.stamp <= self.started:
            return False
        if estimate.stamp - self.started < self.min_time:
            return False
        if agreement is not None and self.confident(estimate):
            self.verdicts.append((estimate, self.fits(agreement)))
            while len(self.verdicts) > 1 and self.verdicts[1][0].stamp <= estimate.stamp - self.max_misfit_time:
                self.verdicts.popleft()
        if not self.fits(agreement):
            self.confirming = None
            return False
        stretch = self.confirming
        if stretch is not None and math.hypot(estimate.x - stretch.latest.x,
                                              estimate.y - stretch.latest.y) > MAX_STEP:
            stretch = None   # the cloud jumped
        if stretch is None:
            if not self.confident(estimate):
                self.confirming = None
                return False
            stretch = Stretch(estimate)
        else:
            stretch.extend(estimate)   # unsure for a moment: the way still counts
        self.confirming = stretch
        far = stretch.straight >= self.confirm_distance or stretch.along >= self.confirm_path
        if self.confident(estimate) and far and stretch.turned >= self.confirm_turn:
            self.localized = estimate
        return self.localized is not None


class LostCheck(object):
    """After the gate: does the scan still fit the map where amcl puts the robot?

    A look-alike can fit every scan of a confirming stretch (lab world, gmapping's map: a
    dead end 1.5 m and 90 degrees off fitted 3 m of way, 98 % of the beams), but not
    those of the tour after it. Measured on four recorded runs: where amcl was right, the
    median share of the last 10 estimates never fell below 0.96 while touring; where it
    was wrong, it fell to 0.56-0.87 within 45 s. Lost: that median below ``min_agreement``
    over ``window`` estimates (window 0: never lost), unless the misses are beams cut short
    by something the map lacks: the median unblocked share (scan_agreement) at least
    ``min_unblocked`` (above 1: never so). A 15 x 5 cm box the map lacked took the median
    share at the truth to 0.84-0.85 beside it, and the inspector localized again and
    again there until its 900 s ran out.
    """

    def __init__(self, min_agreement=0.85, window=10, min_unblocked=0.9):
        if not 0.0 <= min_agreement <= 1.0:
            raise ValueError("min_agreement is a share in [0, 1], got %r" % min_agreement)
        if window < 0:
            raise ValueError("window must not be negative, got %r" % window)
        self.min_agreement = float(min_agreement)
        self.min_unblocked = float(min_unblocked)
        self.window = int(window)
        self.shares = deque(maxlen=self.window)
        self.unblocked = deque(maxlen=self.window)

    def reset(self):
        self.shares.clear()
        self.unblocked.clear()

    def update(self, agreement, unblocked=None):
        """Take one estimate's share and unblocked share (None: not measured: the share is
        skipped, the unblocked share explains nothing); True when lost."""
        if self.window == 0 or agreement is None:
            return False
        self.shares.append(agreement)
        self.unblocked.append(0.0 if unblocked is None else unblocked)
        return (len(self.shares) == self.window and median(self.shares) < self.min_agreement
                and median(self.unblocked) < self.min_unblocked)

    @property
    def median(self):
        return median(self.shares) if self.shares else None

    def describe(self):
        """Why the robot is lost, for the log."""
        return ("median %.0f%% of the beams on the map's walls over the last %d estimates, %.0f%% of those not "
                "cut short" % (100.0 * (self.median or 0.0), self.window,
                               100.0 * (median(self.unblocked) if self.unblocked else 0.0)))


class WallLocalizer(object):
    """Left-wall following (phase 1's behaviours, Unstick first) until the gate passes.

    gate: a LocalizationGate, started by the caller when it triggers global
    localization. wall_params: token_detector WallFollowingParams.
    unstick: keyword arguments of token_detector.unstick.Unstick.
    Every command passes the wall-follower runner's MotionGuard: a kidnapped
    robot may start anywhere, in contact with a wall too.
    """

    def __init__(self, gate, wall_params, unstick=None):
        self.gate = gate
        self.unstick = Unstick(**(unstick or {}))
        self.arbiter = Arbiter([self.unstick] + left_wall_behaviours(wall_params))
        self.guard = MotionGuard(wall_params)
        self.command = None     # the last step's, for the percepts of the next

    @property
    def localized(self):
        return self.gate.localized is not None

    def update(self, estimate, agreement=None):
        """Take one amcl estimate and its scan's agreement with the map; True once localized."""
        return self.gate.update(estimate, agreement)

    def step(self, percepts):
        """(linear, angular) while localizing; standing still once localized."""
        if self.localized:
            return 0.0, 0.0
        percepts.command = self.command
        self.command = self.guard.check(self.arbiter.step(percepts), percepts)
        return self.command
