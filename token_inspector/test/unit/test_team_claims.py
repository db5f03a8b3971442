"""Claims between robots' schedulers: no token twice, a tie decided the same way by both, lapses."""
import math
import queue
import threading
import time

from map_files.token_file import Token
from token_inspector.schedule import Scheduler
from token_inspector.team_claims import APPROACHING, RELEASED, VISITED, WAIT, WITHDRAWN, TeamClaims, TeamSchedule

LAPSE = 10.0


def line_tokens():
    return [Token(name, float(name), 0.0, 0.0, False) for name in range(1, 7)]


def straight(tokens):
    positions = {token.name: (token.x, token.y) for token in tokens}
    return lambda x, y, name: math.hypot(positions[name][0] - x, positions[name][1] - y)


class Team(object):
    """Robots on one fake clock whose claims reach the others at once."""

    def __init__(self, names, tokens=line_tokens, coordination="claims", assign=None):
        self.time = 0.0
        self.said = []
        self.muted = set()
        self.in_flight = []     # claims of robots outside the team that arrive at the next sleep
        self.schedules = dict((name, TeamSchedule(Scheduler(tokens(), straight(tokens())), TeamClaims(name, LAPSE),
                                                  self.sayer(name), self.clock, self.sleep,
                                                  coordination=coordination, assign=assign)) for name in names)

    def clock(self):
        return self.time

    def sleep(self, seconds):
        for claim in self.in_flight:
            for name, schedule in self.schedules.items():
                if name != claim[0]:
                    schedule.hear(*claim)
        self.in_flight = []
        self.time += seconds

    def sayer(self, robot):
        def say(token, state, since):
            if robot in self.muted:
                return
            self.said.append((robot, token, state))
            for name, schedule in self.schedules.items():
                if name != robot:
                    schedule.hear(robot, token, state, since)
        return say


def test_robots_on_their_own_threads_visit_every_token_once():
    # Real time and threads, as in the nodes: claims cross (through a queue, as over a topic)
    # while the others plan, a robot waits while every token left is held, heartbeats keep
    # the claims alive.
    names = ['tb3_0', 'tb3_1', 'tb3_2']
    bus = queue.Queue()
    schedules = dict((name, TeamSchedule(Scheduler(line_tokens(), straight(line_tokens())), TeamClaims(name, 0.5),
                                         lambda token, state, since, name=name: bus.put((name, token, state, since)),
                                         time.time, time.sleep, settle=0.02, wait=0.01)) for name in names)

    def deliver():
        while True:
            claim = bus.get()
            for schedule in schedules.values():
                schedule.hear(*claim)
    threading.Thread(target=deliver, daemon=True).start()
    visits = dict((name, []) for name in names)
    starts = {'tb3_0': (0.0, 0.0), 'tb3_1': (7.0, 0.0), 'tb3_2': (3.5, 0.0)}

    def robot(name):
        position, found = starts[name], -1
        while True:
            schedules[name].repeat()
            goal = schedules[name].next_goal(lambda: position, found)
            if goal is None:
                return
            time.sleep(0.03)        # driving there
            visits[name].append(goal.name)
            position, found = (goal.x, goal.y), goal.name
    threads = [threading.Thread(target=robot, args=(name,)) for name in names]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(10.0)
    assert not any(thread.is_alive() for thread in threads)
    assert sorted(sum(visits.values(), [])) == [1, 2, 3, 4, 5, 6]
    assert all(visits.values()), visits     # each had a token of its own at the start


def test_a_tie_goes_to_the_earlier_claim_then_the_first_name():
    team = Team(['tb3_1'])
    # tb3_0 claimed token 1 at t=0 as well; its claim arrives while tb3_1 listens.
    team.in_flight.append(('tb3_0', 1, APPROACHING, 0.0))
    assert team.schedules['tb3_1'].next_goal(lambda: (0.0, 0.0), -1).name == 2
    assert ('tb3_1', 1, RELEASED) in team.said
    claims = TeamClaims('tb3_0', LAPSE)
    claims.hear('tb3_1', 3, APPROACHING, 5.0, 5.0)
    assert not claims.outranked(3, 5.0, 6.0)     # made at the same time: tb3_0 sorts first, keeps it
    assert claims.outranked(3, 5.5, 6.0)         # tb3_1 claimed it first


def test_a_silent_robots_token_is_taken_over_after_the_lapse():
    team = Team(['tb3_0', 'tb3_1'], tokens=lambda: [Token(1, 1.0, 0.0, 0.0, False), Token(2, 2.0, 0.0, 0.0, False)])
    assert team.schedules['tb3_1'].next_goal(lambda: (2.0, 0.0), -1).name == 2
    assert team.schedules['tb3_0'].next_goal(lambda: (0.0, 0.0), -1).name == 1
    team.muted.add('tb3_1')     # tb3_1 stops on its way to 2
    goal = team.schedules['tb3_0'].next_goal(lambda: (1.0, 0.0), 1)   # waits until tb3_1's claim lapses
    assert goal.name == 2 and team.time > LAPSE
    assert team.schedules['tb3_0'].next_goal(lambda: (2.0, 0.0), 2) is None


def test_the_heartbeat_keeps_a_claim_and_tells_visits_again():
    team = Team(['tb3_0', 'tb3_1', 'tb3_2'])
    team.muted.add('tb3_0')
    team.schedules['tb3_0'].next_goal(lambda: (0.0, 0.0), -1)
    team.schedules['tb3_0'].next_goal(lambda: (1.0, 0.0), 1)     # visited 1, now holds 2: nobody heard
    assert team.schedules['tb3_2'].claims.visited == {}
    team.muted.clear()
    team.time += 2 * LAPSE
    team.schedules['tb3_0'].repeat()
    for late in ('tb3_1', 'tb3_2'):
        claims = team.schedules[late].claims
        assert claims.visited == {1: 'tb3_0'} and claims.taken(team.time) == {2}
        # The visit counts as found there: 1 is not left for the others.
        assert [t.name for t in team.schedules[late].scheduler.remaining()] == [2, 3, 4, 5, 6]
    assert ('tb3_0', 1, VISITED) in team.said


def test_found_leaves_only_the_visited_tokens_and_claims_nothing():
    team = Team(['tb3_0', 'tb3_1'], coordination="found")
    assert team.schedules['tb3_0'].next_goal(lambda: (0.0, 0.0), -1).name == 1
    assert team.schedules['tb3_1'].next_goal(lambda: (0.0, 0.0), -1).name == 1     # both chase it
    assert team.schedules['tb3_0'].next_goal(lambda: (1.0, 0.0), 1).name == 2
    assert team.schedules['tb3_1'].next_goal(lambda: (0.5, 0.0), -1).name == 2     # 1 is gone for it too
    assert team.said == [('tb3_0', 1, VISITED)] and team.time == 0.0


def test_central_takes_the_planners_token_and_waits_while_it_has_none():
    answers = [WAIT, WAIT, 4, None]
    asked = []

    def assign(id_found):
        asked.append(id_found)
        return answers.pop(0)
    team = Team(['tb3_0'], coordination="central", assign=assign)
    schedule = team.schedules['tb3_0']
    assert schedule.next_goal(lambda: (0.0, 0.0), 3).name == 4
    assert asked == [3, -1, -1]             # the visit is told once
    assert team.time == 2 * schedule.wait
    assert team.said == [('tb3_0', 3, VISITED), ('tb3_0', 4, APPROACHING)] and schedule.claim[0] == 4
    assert schedule.next_goal(lambda: (4.0, 0.0), 4) is None


def test_central_lets_a_goal_the_planner_withdrew_go_and_tells_its_inspector():
    team = Team(['tb3_0', 'tb3_1'], coordination="central", assign=lambda id_found: 4)
    withdrawn = []
    schedule = team.schedules['tb3_0']
    schedule.withdrawn = withdrawn.append
    assert schedule.next_goal(lambda: (0.0, 0.0), -1).name == 4
    schedule.hear('tb3_0', 5, WITHDRAWN, 1.0)           # not its goal
    team.schedules['tb3_1'].hear('tb3_0', 4, WITHDRAWN, 1.0)    # another robot's goal: nothing to do there
    assert withdrawn == [] and schedule.claim[0] == 4
    schedule.hear('tb3_0', 4, WITHDRAWN, 1.0)
    assert withdrawn == [4] and schedule.claim is None
    team.said = []
    schedule.repeat()
    assert team.said == [], "nothing to repeat, and no release: the planner knows"
    assert 4 not in team.schedules['tb3_1'].claims.taken(team.time)


def test_without_its_inspector_a_robot_releases_its_claim_and_falls_silent():
    team = Team(['tb3_0', 'tb3_1'])
    alive = [True]
    team.schedules['tb3_0'].inspector_alive = lambda: alive[0]
    team.schedules['tb3_0'].next_goal(lambda: (0.0, 0.0), -1)
    team.schedules['tb3_0'].next_goal(lambda: (1.0, 0.0), 1)     # visited 1, holds 2
    alive[0] = False            # its inspector dies; the scheduler lives on
    said = len(team.said)
    team.schedules['tb3_0'].repeat()
    team.schedules['tb3_0'].repeat()
    assert team.said[said:] == [('tb3_0', 2, RELEASED)]
    assert team.schedules['tb3_1'].next_goal(lambda: (2.0, 0.0), -1).name == 2     # at once, no lapse
    team.time += LAPSE + 1.0
    assert 'tb3_0' not in team.schedules['tb3_1'].claims.live(team.time)


def test_a_robot_whose_inspector_has_gone_claims_nothing_until_it_is_back():
    team = Team(['tb3_0', 'tb3_1'])
    alive = [False]
    schedule = team.schedules['tb3_0']
    schedule.inspector_alive = lambda: alive[0]
    real_sleep = team.sleep

    def sleep(seconds):         # the inspector is back after 3 s
        real_sleep(seconds)
        alive[0] = team.time >= 3.0
    schedule._sleep = sleep
    assert schedule.next_goal(lambda: (0.0, 0.0), -1).name == 1 and team.time >= 3.0
    assert [said for said in team.said if said[2] != RELEASED] == [('tb3_0', 1, APPROACHING)]


def test_a_claim_released_while_it_settles_is_not_handed_out():
    team = Team(['tb3_0'])
    alive = [True]
    schedule = team.schedules['tb3_0']
    schedule.inspector_alive = lambda: alive[0]
    real_sleep = team.sleep

    def sleep(seconds):         # the inspector goes during the first settle, and is back at t = 5
        if team.time == 0.0:
            alive[0] = False
            schedule.repeat()
        real_sleep(seconds)
        alive[0] = alive[0] or team.time >= 5.0
    schedule._sleep = sleep
    assert schedule.next_goal(lambda: (0.0, 0.0), -1).name == 1 and team.time >= 5.0
    assert team.said == [('tb3_0', 1, APPROACHING), ('tb3_0', 1, RELEASED), ('tb3_0', 1, APPROACHING)]
