"""Several robots on one token file: the seed's coordination option 2, claims.

Each robot's scheduler says which token it approaches and which it has
visited (token_inspector/TokenClaim on /team/claims) and repeats its current
claim while it holds it. A robot never targets a token another robot
approaches; a claim lapses when its robot has not been heard for ``lapse``
seconds, so a stopped robot's token is taken over. Two robots that claim the
same token at once both see both claims: the earlier claim keeps it, and of
two made at the same time the robot whose name sorts first; the other
chooses again after ``settle`` seconds, the time the claims take to cross.
A visit never lapses. When every token left is another robot's, the
scheduler waits: that robot may stop, and then the token is this one's.
"""

import threading

from token_inspector.schedule import NOTHING_FOUND, ScheduleError

APPROACHING, VISITED, RELEASED = 0, 1, 2    # TokenClaim's states


class TeamClaims(object):
    """What the other robots of the team have said (``hear``), as seen by robot ``me``."""

    def __init__(self, me, lapse):
        self.me = me
        self.lapse = float(lapse)
        self.visited = {}           # token -> the robot that visited it first
        self._approaching = {}      # robot -> (token, time the claim was made)
        self._heard = {}            # robot -> time its latest claim arrived

    def hear(self, robot, token, state, since, heard_at):
        """One claim; True when it tells of a visit not known before. A robot's own claims are ignored."""
        if robot == self.me:
            return False
        self._heard[robot] = heard_at
        if state == APPROACHING:
            self._approaching[robot] = (token, since)
        elif self._approaching.get(robot, (None,))[0] == token:
            del self._approaching[robot]
        if state == VISITED and token not in self.visited:
            self.visited[token] = robot
            return True
        return False

    def _live_claims(self, now):
        return [(robot, token, since) for robot, (token, since) in self._approaching.items()
                if now - self._heard[robot] <= self.lapse and token not in self.visited]

    def taken(self, now):
        """Tokens another robot heard from within ``lapse`` approaches."""
        return set(token for _, token, _ in self._live_claims(now))

    def outranked(self, token, since, now):
        """True when a live claim of another robot on token goes before this robot's, made at since."""
        return any(other == token and (other_since, robot) < (since, self.me)
                   for robot, other, other_since in self._live_claims(now))


class TeamSchedule(object):
    """A robot's schedule.Scheduler that leaves the tokens its team mates hold.

    claims: TeamClaims; say(token, state, since) publishes this robot's
    claim (it must not call back into this object: a topic, a queue);
    clock() and sleep(s) are the node's time; settle, wait: s to listen
    after a claim, s between looks while every token left is someone
    else's; running() False ends a wait (shutdown). The methods may be
    called from several threads: they take one lock, which next_goal lets
    go of while it listens or waits.
    """

    def __init__(self, scheduler, claims, say, clock, sleep, settle=1.0, wait=1.0, running=lambda: True):
        self.scheduler = scheduler
        self.claims = claims
        self.say = say
        self.clock = clock
        self.settle = float(settle)
        self.wait = float(wait)
        self.running = running
        self.claim = None           # (token, since) this robot holds
        self.visits = []            # the tokens this robot visited
        self._sleep = sleep
        self._lock = threading.Lock()

    def hear(self, robot, token, state, since):
        """A claim from the team (this robot's own ones come back too and are ignored)."""
        with self._lock:
            if self.claims.hear(robot, token, state, since, self.clock()):
                try:
                    self.scheduler.mark_found(token)    # visited by another robot: found here too
                except ScheduleError:
                    pass    # not a token of this robot's file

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
            passed_over = set()
            while self.running():
                if not self.scheduler.remaining():
                    return None
                order = self.scheduler.plan(robot_xy(), leave=self.claims.taken(self.clock()) | passed_over)
                if not order:
                    passed_over.clear()     # held ones may have lapsed or been visited meanwhile
                    self._pause(self.wait)
                    continue
                goal = order[0]
                since = self.clock()
                self.claim = (goal.name, since)
                self.say(goal.name, APPROACHING, since)
                self._pause(self.settle)
                if not self.claims.outranked(goal.name, since, self.clock()):
                    return goal
                self._release()
                passed_over.add(goal.name)
            return None

    def release(self):
        """Give up the token held (the robot could not reach it)."""
        with self._lock:
            self._release()

    def repeat(self):
        """Say the held claim and this robot's visits again: the heartbeat that keeps the claim
        from lapsing, and tells a robot that started late which tokens are done."""
        with self._lock:
            for token in self.visits:
                self.say(token, VISITED, self.clock())
            if self.claim is not None:
                self.say(self.claim[0], APPROACHING, self.claim[1])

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
