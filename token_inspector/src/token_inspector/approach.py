"""Onto one token: move_base with wall-following recoveries, then the wall follower alone.

The inspector's drive to a token as plain Python. Each control step,
``step`` reads the MoveBaseRunner's decision and the visit check and
returns the orders the node carries out, in order:

- ``(VISITED, evidence)``: the robot stands on the token (stop, end the goal); on
  the base's pose alone it first turns once on the spot (visit.LookAround);
- ``(UNREACHED,)``: ``give_up_time`` has passed since ``start`` without a
  visit (a moved wall may have shut the token off): report it and go on;
- ``(RELOCALIZE,)``: the scans stopped fitting the map, localize again and
  ``restart``;
- while the robot is blind (an input it drives on is missing): ``(END_GOAL,)``
  once and a standstill; move_base gets the goal again when it sees again;
- while it gives way to a team mate (give_way): move_base drives it to the
  refuge, where it stands; then on to the token, its failures as they were;
- ``(SEND_GOAL, target)``, ``(END_GOAL,)``: the move_base action;
- ``(COMMAND, linear, angular)``: cmd_vel from the wall follower;
- ``(INFO, text)``, ``(WARN, text)``, ``(DEBUG, text)``: log lines (the first
  step's begin with what ``start`` has to say of the token's approach point).
"""

from token_inspector import runners
from token_inspector.give_way import GO_ON, STAND
from token_inspector.visit import LookAround

VISITED, UNREACHED, RELOCALIZE, SEND_GOAL, END_GOAL, COMMAND, INFO, WARN, DEBUG = (
    "visited", "unreached", "relocalize", "send_goal", "end_goal", "command", "info", "warn", "debug")


def approach_target(free_space, goal):
    """(target, note): move_base's target for the token at goal (x, y), and what to log about it.

    free_space: the map's geodesic.GeodesicMap, None without a usable map.
    The target is the token itself, or the nearest point the robot's centre
    can reach when the token lies closer to a wall than the robot's radius
    (move_base rejects a goal there, though the robot stands on the token
    from a few cm away). note is None when the target is the token as it is
    expected to be; otherwise it says why the target differs, or why the
    token goes to move_base as it is (a warning then: move_base will likely
    fail it).
    """
    if free_space is None:
        return goal, None
    try:
        point = free_space.approach_point(*goal)
    except ValueError as error:
        return goal, "%s; sending it to move_base as it is" % error
    if point == goal:
        return goal, None
    return point, ("lies closer to a wall than the robot's radius; move_base goes to (%.2f, %.2f) beside it"
                   % point)


class TokenApproach(object):
    """Drives to token ``name`` at ``goal`` through ``target`` (its approach point, approach_target).

    move_base_runner: a runners.MoveBaseRunner; wall_runner: a runners.WallFollowerRunner;
    give_up_time: s from start to UNREACHED, localizing again included (0: never);
    look_around: the visit.LookAround that makes sure of a visit by the base's pose.
    """

    def __init__(self, move_base_runner, wall_runner, give_up_time=0.0, look_around=None):
        self.move_base_runner = move_base_runner
        self.wall_runner = wall_runner
        self.give_up_time = float(give_up_time)
        self.look = LookAround() if look_around is None else look_around
        self.name = self.goal = self.target = self.started = None
        self.room = 0.0         # m from the token to the map's walls (0: unknown)
        self.notes = []         # log orders for the next step
        self.backup = False     # the wall follower drives from now on
        self.last = None        # the runner's previous decision
        self.blind = False      # standing still until the inputs are back
        self.giving_way = None  # (backup, failures) as they were before giving way
        self.at_refuge = False

    def start(self, name, goal, free_space, now):
        """Token name at goal (x, y) from time now (s); free_space as approach_target takes it."""
        self.target, note = approach_target(free_space, goal)
        self.name, self.goal, self.started = name, goal, now
        self.room = 0.0 if free_space is None else free_space.clearance(*goal)
        self.notes = [] if note is None else [(INFO if self.target != goal else WARN, "token %d %s" % (name, note))]
        self.restart()

    def restart(self):
        """Begin again with move_base (after localizing again)."""
        self.move_base_runner.start(self.target)
        self.backup, self.last = False, None
        self.giving_way, self.at_refuge = None, False
        self.look.stop()

    def step(self, now, on_token, lost, percepts, blind=False, way=None):
        """The orders of this control step.

        on_token(): (how, stamp) when the robot stands on the token, else
        None; asked after the runner's step, so that a REACHED from feedback
        finds that feedback's pose already stored. lost: the lost check's
        verdict. percepts(): the wall follower's Percepts. blind: an input
        the robot drives on is missing. way(now): give_way.GiveWay's (answer,
        refuge, team mate, how giving way ended) or None; way None for a robot alone.
        """
        notes, self.notes = self.notes, []
        return notes + self._step(now, on_token, lost, percepts, blind, way)

    def _step(self, now, on_token, lost, percepts, blind, way):
        if blind or self.blind:
            orders = [] if self.blind else [(END_GOAL,)]
            self.blind = blind
            if blind:
                return orders + [(COMMAND, 0.0, 0.0)]
            if not self.backup:
                self.restart()
        if self.look.turning:
            return self._look_step(now, on_token, lost, percepts)
        runner = self.move_base_runner
        action = runner.step(now)
        evidence = on_token()
        if evidence is not None:
            runner.visited()
            if evidence[0] == "base" and self.look.begin(evidence, self.room, percepts().pose, now):
                return [(END_GOAL,), (INFO, "token %d: on it by the pose alone; one turn on the spot for "
                                            "the Pixy" % self.name), (COMMAND, 0.0, self.look.speed)]
            return [(END_GOAL,), (VISITED, evidence)]
        if lost:
            return [(END_GOAL,), (RELOCALIZE,)]
        if 0.0 < self.give_up_time < now - self.started:
            return [(END_GOAL,), (UNREACHED,)]
        way = None if way is None else way(now)
        if way is not None and (way[0] != GO_ON or self.giving_way is not None):
            return self._give_way(action, *way)
        if self.backup:
            return self._wall_step(percepts())
        orders = [] if action == self.last else [(DEBUG, "token %d: %s" % (self.name, action))]
        if action == runners.SEND_GOAL:
            orders.append((SEND_GOAL, self.target))
        elif action == runners.RECOVER:
            if self.last != runners.RECOVER:
                why = "made no progress" if runner.stalled else "failed"
                orders += [(WARN, "move_base %s on token %d (%d in a row); wall following for a while"
                            % (why, self.name, runner.failures)), (END_GOAL,)]
                self.wall_runner.start(self.goal)
            orders += self._wall_step(percepts())
        elif action == runners.REACHED:
            # move_base is done but neither pose shows the robot on the token.
            runner.fail(now)
            orders += [(END_GOAL,), (WARN, "move_base stopped short of token %d" % self.name)]
        elif action == runners.GAVE_UP:
            orders += [(WARN, "move_base failed %d times in a row on token %d; wall follower runner "
                              "from now on" % (runner.failures, self.name)), (END_GOAL,)]
            self.wall_runner.start(self.goal)
            self.backup = True
        self.last = action
        return orders

    def _look_step(self, now, on_token, lost, percepts):
        if lost:
            self.look.stop()
            return [(COMMAND, 0.0, 0.0), (RELOCALIZE,)]
        evidence = self.look.step(on_token(), percepts().pose, now)
        if evidence is None:
            return [(COMMAND, 0.0, self.look.speed)]
        return [(COMMAND, 0.0, 0.0), (VISITED, evidence)]

    def _give_way(self, action, answer, refuge, mate, ended):
        runner = self.move_base_runner
        if answer == GO_ON:
            backup, runner.failures = self.giving_way
            self.restart()
            self.backup = backup
            if backup:
                self.wall_runner.start(self.goal)
            return [(END_GOAL,), (INFO, "token %d: %s; on to the token" % (self.name, ended))]
        orders = []
        if self.giving_way is None:
            self.giving_way = (self.backup, runner.failures)
            orders += [(END_GOAL,), (INFO, "token %d: giving way to %s, %s" % (
                self.name, mate, "standing" if refuge is None else "at (%.2f, %.2f)" % refuge))]
            if refuge is not None:
                runner.start(refuge)
                action = runners.SEND_GOAL
        if refuge is None or self.at_refuge:
            return orders + [(COMMAND, 0.0, 0.0)]
        if action == runners.SEND_GOAL:
            return orders + [(SEND_GOAL, refuge)]
        if action != runners.WAIT:      # there, or move_base cannot get there: stand
            self.at_refuge = True
            orders += [(END_GOAL,), (COMMAND, 0.0, 0.0)]
        return orders

    def _wall_step(self, percepts):
        backoffs = self.wall_runner.unstick.backoffs
        orders = [(COMMAND,) + tuple(self.wall_runner.step(percepts))]
        if self.wall_runner.unstick.backoffs > backoffs:
            orders.append((WARN, "token %d: the robot was told to move and did not; backing off" % self.name))
        return orders


class Standby(object):
    """Giving way while the robot waits for its next token (the scheduler's answer pending: the
    team holds every token left). The same rule as on the way (give_way); move_base takes the
    robot to the refuge, and there is no goal of its own to go back to afterwards.

    step(way) takes give_way.GiveWay's (answer, refuge, team mate, how giving way ended) or None
    and returns orders.
    """

    def __init__(self):
        self.refuge = None

    def step(self, way):
        if way is None or way[0] == GO_ON:
            if self.refuge is None:
                return []
            self.refuge = None
            return [(END_GOAL,), (INFO, "waiting for the next token; %s" % way[3] if way else
                                  "the wait for a token is over, and with it giving way")]
        answer, refuge, mate, _ = way
        if answer == STAND or refuge == self.refuge:
            return []       # it stands anyway, or move_base is on it
        self.refuge = refuge
        return [(INFO, "waiting for the next token; giving way to %s at (%.2f, %.2f)" % ((mate,) + refuge)),
                (SEND_GOAL, refuge)]
