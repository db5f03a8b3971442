"""Several robots on one token file: the seed's three ways of sharing it.

Each robot's scheduler says which token it has visited (token_inspector/
TokenClaim on /team/claims) and, but in ``found``, which token it approaches,
and repeats these while it holds them; a visit counts as found for every
robot. The COORDINATIONS:

- ``found`` (the seed's option 1): each robot plans its own tour and only
  drops the tokens the others have visited;
- ``claims`` (option 2): a robot never targets a token another robot
  approaches. A claim lapses when its robot has not been heard for ``lapse``
  seconds, so a stopped robot's token is taken over. Two robots that claim the
  same token at once both see both claims: the earlier claim keeps it, and of
  two made at the same time the robot whose name sorts first; the other
  chooses again after ``settle`` seconds, the time the claims take to cross.
  When every token left is another robot's, the scheduler waits: that robot
  may stop, and then the token is this one's;
- ``central`` (option 3): the team's planner (central_planner) gives each
  robot its next token; the robot waits while the planner has none for it.
  The planner may take a robot's goal for another (a WITHDRAWN claim in that
  robot's name): the robot's scheduler lets it go and tells its inspector,
  which asks for another.
"""

import threading

from token_inspector.schedule import NOTHING_FOUND, ScheduleError
from token_inspector.teammates import heard_within

APPROACHING, VISITED, RELEASED, WITHDRAWN = 0, 1, 2, 3    # TokenClaim's states
COORDINATIONS = ("found", "claims", "central")
WAIT = "wait"       # the central planner's answer when it has no token for a robot now


def mark_found_by_another(scheduler, token):
    """A visit the team heard of: found in scheduler's tokens too, when it has that token."""
    try:
        scheduler.mark_found(token)
    except ScheduleError:
        pass    # not a token of this file


class TeamClaims(object):
    """What the other robots of the team have said (``hear``), as seen by robot ``me``."""

    def __init__(self, me, lapse):
        self.me = me
        self.lapse = float(lapse)
        self.visited = {}           # token -> the robot that visited it first
        self._approaching = {}      # robot -> (token, time the claim was made)
        self._heard = {}            # robot -> time its latest word (a claim, a request) arrived

    def hear(self, robot, token, state, since, heard_at):
        """One claim; True when it tells of a visit not known before. A robot's own claims are ignored,
        and a WITHDRAWN one (the planner's word) is no sign of its robot's life."""
        if robot == self.me:
            return False
        if state != WITHDRAWN:
            self.heard_from(robot, heard_at)
        if state == APPROACHING:
            self._approaching[robot] = (token, since)
        elif self._approaching.get(robot, (None,))[0] == token:
            del self._approaching[robot]
        if state == VISITED and token not in self.visited:
            self.visited[token] = robot
            return True
        return False

    def heard_from(self, robot, now):
        """A sign of life from robot at time now."""
        self._heard[robot] = now

    def live(self, now):
        """The robots heard from within ``lapse``."""
        return heard_within(self._heard, now, self.lapse)

    def _live_claims(self, now):
        live = set(self.live(now))
        return [(robot, token, since) for robot, (token, since) in self._approaching.items()
                if robot in live and token not in self.visited]

    def taken(self, now):
        """Tokens another robot heard from within ``lapse`` approaches."""
        return set(token for _, token, _ in self._live_claims(now))

    def held(self, now):
        """{robot: the token it approaches} of the robots heard from within ``lapse``."""
        return dict((robot, token) for robot, token, _ in self._live_claims(now))

    def outranked(self, token, since, now):
        """True when a live claim of another robot on token goes before this robot's, made at since."""
        return any(other == token and (other_since, robot) < (since, self.me)
                   for robot, other, other_since in self._live_claims(now))


class TeamSchedule(object):
    """A robot's schedule.Scheduler in a team sharing the tokens by coordination.

    claims: TeamClaims; say(token, state, since) publishes this robot's
    claim (it must not call back into this object: a topic, a queue);
    clock() and sleep(s) are the node's time; settle, wait: s to listen
    after a claim, s between looks while there is no token for this robot;
    running() False ends a wait (shutdown); assign(id_found), for
    ``central``: the planner's next token for this robot (a name, WAIT, or
    None when the team is done); inspector_alive(): is this robot's inspector
    running (``repeat`` says nothing while not); withdrawn(token): the planner has
    taken token, this robot's goal, for another (it must not call back into this
    object). The methods may be called from several threads: they take one lock,
    which next_goal lets go of while it listens or waits.
    """

    def __init__(self, scheduler, claims, say, clock, sleep, settle=1.0, wait=1.0, running=lambda: True,
                 coordination="claims", assign=None, inspector_alive=lambda: True, withdrawn=lambda token: None):
        if coordination not in COORDINATIONS:
            raise ValueError("unknown coordination %r (use one of %s)" % (coordination, ", ".join(COORDINATIONS)))
        if coordination == "central" and assign is None:
            raise ValueError("the central coordination needs the planner (assign)")
        self.scheduler = scheduler
        self.claims = claims
        self.say = say
        self.clock = clock
        self.settle = float(settle)
        self.wait = float(wait)
        self.running = running
        self.assign = assign
        self.inspector_alive = inspector_alive
        self.withdrawn = withdrawn
        self._choose = {"found": self._own_choice, "claims": self._claimed_choice,
                        "central": self._assigned}[coordination]
        self.claim = None           # (token, since) this robot holds
        self.visits = []            # the tokens this robot visited
        self._sleep = sleep
        self._lock = threading.Lock()

    def hear(self, robot, token, state, since):
        """A claim from the team (this robot's own ones come back too and are ignored)."""
        with self._lock:
            if self.claims.hear(robot, token, state, since, self.clock()):
                mark_found_by_another(self.scheduler, token)
            if state == WITHDRAWN and robot == self.claims.me and self.claim is not None and self.claim[0] == token:
                self.claim = None   # the planner's word: no release to say
                self.withdrawn(token)

    def next_goal(self, robot_xy, id_found):
        """Mark id_found visited and return the next token this robot may have, claimed; None
        when the team has visited (or given up) every token. Blocks while every token left is held.

        robot_xy() is the robot's position when a plan is made.
        """
        with self._lock:
            if id_found != NOTHING_FOUND:
                self.scheduler.mark_found(id_found)
                self.visits.append(id_found)
                self.say(id_found, VISITED, self.clock())
                self.claim = None
            self._release()
            return self._choose(robot_xy, id_found)

    def _own_choice(self, robot_xy, id_found):
        order = self.scheduler.plan(robot_xy())
        return order[0] if order else None

    def _claimed_choice(self, robot_xy, id_found):
        passed_over = set()
        while self.running():
            if not self.scheduler.remaining():
                return None
            if not self.inspector_alive():
                self._pause(self.wait)      # claim nothing for an inspector that has gone
                continue
            order = self.scheduler.plan(robot_xy(), leave=self.claims.taken(self.clock()) | passed_over)
            if not order:
                passed_over.clear()     # held ones may have lapsed or been visited meanwhile
                self._pause(self.wait)
                continue
            goal = order[0]
            self._hold(goal.name)
            self._pause(self.settle)
            if self.claim is None:
                continue        # repeat() released it meanwhile: the inspector has gone
            if not self.claims.outranked(goal.name, self.claim[1], self.clock()):
                return goal
            self._release()
            passed_over.add(goal.name)
        return None

    def _assigned(self, robot_xy, id_found):
        while self.running():
            name = self.assign(id_found)
            id_found = NOTHING_FOUND    # told once
            if name is None:
                return None
            if name == WAIT:
                self._pause(self.wait)
                continue
            goal = self.scheduler.token(name)
            self._hold(name)
            return goal
        return None

    def release(self):
        """Give up the token held (the robot could not reach it)."""
        with self._lock:
            self._release()

    def repeat(self):
        """Say the held claim and this robot's visits again: the heartbeat that keeps the claim
        from lapsing, and tells a robot that started late which tokens are done.

        Not while this robot's inspector is gone (it died and was not started again): the claim
        is released, and the silence after it makes the team take this robot for stopped (the
        claims' lapse, the planner's lost robot). A heartbeat for a dead inspector held its token
        for ever. A restarted inspector asks for its next token anew.
        """
        with self._lock:
            if not self.inspector_alive():
                self._release()
                return
            for token in self.visits:
                self.say(token, VISITED, self.clock())
            if self.claim is not None:
                self.say(self.claim[0], APPROACHING, self.claim[1])

    def _hold(self, name):
        self.claim = (name, self.clock())
        self.say(name, APPROACHING, self.claim[1])

    def _release(self):
        if self.claim is not None:
            self.say(self.claim[0], RELEASED, self.clock())
            self.claim = None

    def _pause(self, seconds):
        self._lock.release()
        try:
            self._sleep(seconds)
        finally:
            self._lock.acquire()
