"""The team's central planner, the seed's coordination option 3, without ROS.

One planner for the whole team answers each robot's request for its next
token (``next_goal``) from routes for all robots (team_plan.plan_routes)
planned at that moment from real path lengths, each robot's own planner's
from its pose. Every request replans, so a visit, a failure, a lost robot or
one that has just localized changes the routes from the next request on. A
robot keeps the goal it drives to, unless the asking robot's route takes it
and that shortens the plan by more than ``takeover_gain`` m: then the planner
says so (``withdraw``, a WITHDRAWN claim) and the robot asks again (measured
on the lab world: a robot kept a goal 20 m away that a team mate localized
4 s later passed 6 m from, and the team's last visit came 60 s late).
The robots that count are the ones heard from (a request, a claim) within
``lapse`` seconds: a silent robot's goal goes to the others. The planner
hears the team's claims (team_claims) to learn visits, goals and failures:
a robot that released a token is not sent there again, but for one taken
from it.
"""
import math
import threading

from token_inspector import team_plan
from token_inspector.schedule import NOTHING_FOUND, ScheduleError
from token_inspector.team_claims import RELEASED, VISITED, WAIT, mark_found_by_another


class CentralPlanner(object):
    """scheduler: schedule.Scheduler over the team's tokens (their path lengths between
    each other and found flags; the robots' schedulers write the token file). claims:
    team_claims.TeamClaims of no robot. pose(robot): its (x, y) on the map or None.
    path_length(robot, x, y, name): length from (x, y) to token name by that robot's
    planner (ValueError when there is none). clock(): the node's time. withdraw(robot,
    token): say that token is no longer robot's goal (it must not call back into this object)."""

    def __init__(self, scheduler, claims, pose, path_length, clock, withdraw=lambda robot, token: None,
                 takeover_gain=2.0):
        self.scheduler = scheduler
        self.claims = claims
        self.pose = pose
        self.path_length = path_length
        self.clock = clock
        self.withdraw = withdraw
        self.takeover_gain = float(takeover_gain)
        self.routes = {}            # robot -> the token names of its route in the latest plan
        self._goals = {}            # robot -> the token it was given and has not reported on
        self._taken = {}            # robot -> the goal taken from it, until it asks again or releases that
        self._failed = set()        # (robot, token) it released
        self._lock = threading.Lock()

    def hear(self, robot, token, state, since):
        """One claim of the team's."""
        with self._lock:
            self.claims.hear(robot, token, state, since, self.clock())
            if state == VISITED:
                mark_found_by_another(self.scheduler, token)
            if state == RELEASED and self._taken.get(robot) == token:
                del self._taken[robot]
            elif state == RELEASED:
                self._failed.add((robot, token))
            if state in (VISITED, RELEASED) and self._goals.get(robot) == token:
                del self._goals[robot]

    def next_goal(self, robot, id_found):
        """The name of robot's next token, WAIT while the others' routes hold every token left,
        None when no token is left that a robot can reach. id_found: the token it has just
        visited (NOTHING_FOUND: none); ScheduleError for an unknown one."""
        with self._lock:
            now = self.clock()
            if self.pose(robot) is None:
                raise ScheduleError("no pose of %s yet" % robot)
            if id_found != NOTHING_FOUND:
                self.scheduler.mark_found(id_found)
                self.claims.hear(robot, id_found, VISITED, now, now)
            self.claims.heard_from(robot, now)
            self._goals.pop(robot, None)
            self._taken.pop(robot, None)
            remaining = self.scheduler.remaining()
            if not remaining:
                return None
            team = [robot] + sorted(other for other in self.claims.live(now)
                                    if other != robot and self.pose(other) is not None)
            index = dict((token.name, k) for k, token in enumerate(remaining))
            held = self.claims.held(now)
            # A robot whose goal was taken drives on to it until it hears: its claim still holds it.
            fixed = [None] + [None if other in self._taken else index.get(self._goals.get(other, held.get(other)))
                              for other in team[1:]]
            start = [[self._length(member, token) for token in remaining] for member in team]
            routes, taken = self._plan(start, self.scheduler.costs_between(remaining), fixed)
            self.routes = dict((member, [remaining[k].name for k in route]) for member, route in zip(team, routes))
            if taken is not None:
                victim, token = team[taken], remaining[fixed[taken]].name
                del self._goals[victim]
                self._taken[victim] = token
                self.withdraw(victim, token)
            if routes[0]:
                self._goals[robot] = remaining[routes[0][0]].name
                return self._goals[robot]
            if any(k is not None for k in fixed) or len(team_plan.unassignable(start, fixed)) < len(remaining):
                return WAIT
            return None

    def _plan(self, start, costs, fixed):
        """(routes, None) with every other robot's goal kept, or (routes, r) with the asking robot
        (index 0) taking robot r's goal into its route, when that plan is shorter by takeover_gain."""
        routes = team_plan.plan_routes(start, costs, fixed)
        best, bar = (routes, None), team_plan.plan_cost(routes, start, costs) - self.takeover_gain
        if not math.isfinite(bar):
            return best
        for r, goal in enumerate(fixed):
            if goal is None:
                continue
            freed = team_plan.plan_routes(start, costs, fixed[:r] + [None] + fixed[r + 1:])
            cost = team_plan.plan_cost(freed, start, costs)
            if goal in freed[0] and cost < bar:
                best, bar = (freed, r), cost
        return best

    def _length(self, robot, token):
        if (robot, token.name) in self._failed:
            return math.inf
        position = self.pose(robot)
        try:
            return self.path_length(robot, position[0], position[1], token.name)
        except ValueError:
            return math.inf
