"""Has the robot visited its goal token? Only when it stands on it.

Getting "near" a token is not a visit: the robot has to be on the paper.
Two independent signs count:

- the Pixy (at the front, looking down) sees a token, and the floor point it
  looks at is on the goal token: the block is this token, not a neighbour
  (tokens are at least 20 cm apart, so the match radius stays below that);
- the base (base_footprint) is within the token's extent, i.e. within half
  the token's side (10 cm paper: 5 cm) of its centre. The circle inscribed
  in the square is used because the token's orientation is not recorded.
  That rests on the pose alone, so the scan of its time must fit the map
  seen from it (``min_agreement``): after a kidnap, and with wheels slipping
  30 %, amcl's pose stood on a token the robot was not on for the 1-3 s
  before the inspector's lost check noticed, and counted a visit.

Both use the localized pose in the map frame, as the token positions do,
and only one of the right time: pose_tf has come up to a second late
(amcl's map -> odom lagging on a busy machine), and with the yaw a radian
behind in a turn on the spot the Pixy's view point was put on the goal
while the Pixy saw the neighbouring token the robot was leaving. A Pixy
sighting is judged with the pose stamped nearest the sighting (token_detector's
``PoseHistory``), at most ``max_pose_age`` from it.

Evidence may come late: odometry from a robot whose clock lags the remote
PC's (or from a loaded link) arrives half a second after its stamp, and the
pose of a sighting only then. So evidence up to ``max_evidence_age`` old is
judged, each piece with the pose of its own time: the robot stood on the
token at that time, however late the inspector learns it.
"""

import math
from collections import deque

from grid_navigation.planar import normalize_angle
from token_detector.pixy_detector import PIXY_FORWARD
from token_detector.pose_history import PoseHistory

TOKEN_HALF_SIZE = 0.05   # m, half the side of a 10 x 10 cm token
PIXY_MATCH = 0.10        # m, Pixy view centre to token centre for "this token"
MAX_POSE_AGE = 0.2       # s; at 2.84 rad/s an older pose's Pixy view point is 5 cm off
MAX_EVIDENCE_AGE = 1.0   # s; a pose stamped before this tells nothing new of where the robot is
MIN_AGREEMENT = 0.85     # the inspector's lost_agreement: below it, the pose is taken for wrong
SIGHTINGS_KEPT = 100     # the Pixy's 50 Hz messages over two seconds
LOOK_SPEED = 1.0         # rad/s, turning on the spot over a token reached by the base's pose
# m from the token to the map's nearest wall for that turn: the Burger's body sweeps 11 cm round
# base_footprint, which stands up to token_extent off the token.
LOOK_CLEARANCE = 0.15


def pixy_point(pose, forward=PIXY_FORWARD):
    """Map (x, y) of the centre of the Pixy's view for a robot pose (x, y, yaw)."""
    return (pose[0] + forward * math.cos(pose[2]), pose[1] + forward * math.sin(pose[2]))


def base_on_token(base_xy, token_xy, extent=TOKEN_HALF_SIZE):
    """Is the base within extent (m) of the token centre?"""
    return math.hypot(base_xy[0] - token_xy[0], base_xy[1] - token_xy[1]) <= extent


class VisitCheck(object):
    """Decides whether a pose (and the Pixy's state) means "on the goal token".

    extent: base-to-centre distance that counts as standing on the token.
    pixy_match: Pixy-view-to-centre distance within which a Pixy sighting is
        taken to be the goal token.
    pixy_forward: Pixy view centre ahead of base_footprint (m).
    max_pose_age: a pose further than this (s) from a sighting tells nothing of it.
    max_evidence_age: older evidence (s; poses, sightings) tells nothing.
    min_agreement: the share of the scan's beams on the map's walls, seen
        from the pose, that a base visit needs (0: not checked).
    """

    def __init__(self, extent=TOKEN_HALF_SIZE, pixy_match=PIXY_MATCH, pixy_forward=PIXY_FORWARD,
                 max_pose_age=MAX_POSE_AGE, max_evidence_age=MAX_EVIDENCE_AGE, min_agreement=MIN_AGREEMENT):
        self.extent = float(extent)
        self.pixy_match = float(pixy_match)
        self.pixy_forward = float(pixy_forward)
        self.max_pose_age = float(max_pose_age)
        self.max_evidence_age = float(max_evidence_age)
        self.min_agreement = float(min_agreement)

    def scan_fits(self, agreement):
        """Does a scan agreement (None: unknown) let a base visit count?"""
        return self.min_agreement <= 0.0 or (agreement is not None and agreement >= self.min_agreement)

    def reason(self, pose, token_xy, pixy_on_token, pose_age=0.0):
        """'pixy' or 'base' when the robot stands on the token, else None.

        pose_age: s between the pose's time and the sighting's (pixy_on_token),
        or its age; up to max_pose_age, resp. max_evidence_age, count.
        """
        if pose is None or pose_age > (self.max_pose_age if pixy_on_token else self.max_evidence_age):
            return None
        if pixy_on_token and base_on_token(pixy_point(pose, self.pixy_forward), token_xy,
                                           self.pixy_match):
            return "pixy"
        if base_on_token(pose, token_xy, self.extent):
            return "base"
        return None

    def judge(self, token_xy, now, sightings, history, latest, agreement_at=None):
        """(how, stamp) when the robot stood on the token, as known at time now (s), else None.

        how is 'pixy' or 'base'; stamp (s) is the time of the evidence: the
        sighting's, or the pose's that puts the base on the token.

        sightings: stamps of the Pixy messages that saw a token, oldest first;
            each counts while at most max_evidence_age old, judged with the
            pose history stamped nearest it.
        history: a token_detector.pose_history.PoseHistory.
        latest: (pose, stamp) of each pose source's newest pose, for the base.
        agreement_at(history, stamp): the scan agreement of that time as the
            history places the robot, or None if unknown
            (EstimateJudge.agreement_at); None: the scan is not checked.
        """
        for sighting in reversed(sightings):
            if now - sighting > self.max_evidence_age:
                break
            found = history.near(sighting)
            if found is not None and self.reason(found[1], token_xy, True, abs(found[0] - sighting)):
                return "pixy", sighting
        for pose, stamp in latest:
            if (pose is not None and self.reason(pose, token_xy, False, now - stamp)
                    and (agreement_at is None or self.scan_fits(agreement_at(history, stamp)))):
                return "base", stamp
        return None

    def visited(self, pose, token_xy, pixy_on_token, pose_age=0.0):
        return self.reason(pose, token_xy, pixy_on_token, pose_age) is not None


class LookAround(object):
    """A visit by the base's pose alone, made sure of by one turn on the spot with the Pixy watching.

    The base check rests on two estimates, each a few cm off: the localized
    pose and where phase 1 put the token. On phase 1's gmapping maps the two
    together put the true base 5-7 cm from the token's centre, beside the
    paper, while the pose put it within token_extent of it (bench_phase2 on
    random:6, 2 of 4 base visits in a run). Turning on the spot, the Pixy's
    view sweeps a ring round the base (its near edge PIXY_FORWARD less 2 cm
    out): a token centred 2-16 cm from the base passes under it, one nearer
    is under the base. So the turn ends at the first sighting that makes the
    visit (VisitCheck's Pixy test, which looks at the goal alone), and after
    a whole turn without one the base's evidence stands (the token is under
    the base, or the Pixy is not there). Where the map has a wall nearer the
    token than clearance there is no room to turn: the base's evidence
    stands at once.

    speed: rad/s of the turn (0: no turn); clearance: m, see LOOK_CLEARANCE.
    """

    def __init__(self, speed=LOOK_SPEED, clearance=LOOK_CLEARANCE):
        self.speed, self.clearance = float(speed), float(clearance)
        self.base = None        # the base's evidence while turning
        self.turned = 0.0
        self.last_yaw = self.until = None

    @property
    def turning(self):
        return self.base is not None

    def begin(self, evidence, room, pose, now):
        """Turn from time now (s) on a base visit's evidence, the token room (m) from the map's walls:
        False when there is no room (or no turn is wanted); the evidence stands then."""
        if self.speed <= 0.0 or room < self.clearance:
            return False
        # Time for two turns: wheels that slip or stall must not keep the robot turning for ever.
        self.base, self.turned, self.until = evidence, 0.0, now + 4.0 * math.pi / self.speed
        self.last_yaw = None if pose is None else pose[2]
        return True

    def step(self, evidence, pose, now):
        """The visit's evidence once the turn is done, else None (turn on at speed).

        evidence: the visit check's verdict now, of which a Pixy sighting ends the turn;
        pose: the robot's (x, y, yaw), None while unknown.
        """
        if evidence is None or evidence[0] != "pixy":
            if pose is not None:
                if self.last_yaw is not None:
                    self.turned += abs(normalize_angle(pose[2] - self.last_yaw))
                self.last_yaw = pose[2]
            if self.turned < 2.0 * math.pi and now < self.until:
                return None
            evidence = self.base
        self.stop()
        return evidence

    def stop(self):
        self.base = None


class Evidence(object):
    """What a visit is judged on, as the node's callbacks bring it in.

    Each pose source (the inspector's: pose_tf and move_base's feedback)
    keeps its newest (pose, stamp) for the base check, and every pose goes
    into one PoseHistory for the Pixy's sightings and the scans; sightings
    holds the stamps of the latest Pixy messages that saw a token
    (``add_sighting``); agreement_at as VisitCheck.judge takes it.
    """

    def __init__(self, sources, agreement_at=None):
        self.agreement_at = agreement_at
        self.history = PoseHistory()
        self.latest = dict((source, (None, None)) for source in sources)
        self.sightings = deque(maxlen=SIGHTINGS_KEPT)

    def add_sighting(self, stamp):
        self.sightings.append(float(stamp))

    def add_pose(self, source, stamp, pose):
        self.latest[source] = (pose, float(stamp))
        self.history.add(stamp, pose)

    def forget(self, source):
        """source's newest pose tells nothing any more (a new move_base goal: no feedback yet)."""
        self.latest[source] = (None, None)

    def pose(self, source):
        return self.latest[source][0]

    def judge(self, check, token_xy, now):
        """check.judge (a VisitCheck) on this evidence: (how, stamp) or None."""
        # A copy: the Pixy's callback appends from its own thread, and a deque changed while the
        # loop walks it raises.
        return check.judge(token_xy, now, list(self.sightings), self.history, list(self.latest.values()),
                           self.agreement_at)
