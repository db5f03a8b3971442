"""The central planner: routes for the robots it hears, goals kept, failures and silent robots."""
import math

from map_files.token_file import Token
from token_inspector.central_planner import CentralPlanner
from token_inspector.schedule import Scheduler
from token_inspector.team_claims import APPROACHING, RELEASED, WAIT, TeamClaims

LAPSE = 10.0


class Team(object):
    """Robots on a line of tokens at x = 1..6, straight-line path lengths, a fake clock; the
    planner's withdrawals in ``withdrawn``."""

    def __init__(self, poses, takeover_gain=2.0):
        self.time = 0.0
        self.poses = dict(poses)
        self.withdrawn = []
        tokens = [Token(name, float(name), 0.0, 0.0, False) for name in range(1, 7)]
        self.positions = dict((token.name, token.x) for token in tokens)
        scheduler = Scheduler(tokens, lambda x, y, name: abs(self.positions[name] - x))
        self.planner = CentralPlanner(scheduler, TeamClaims("", LAPSE), self.poses.get, self.length,
                                      lambda: self.time, lambda robot, token: self.withdrawn.append((robot, token)),
                                      takeover_gain)

    def length(self, robot, x, y, name):
        return math.hypot(self.positions[name] - x, y)


def test_two_robots_at_the_ends_share_the_line_and_keep_their_goals():
    team = Team({"tb3_0": (0.0, 0.0), "tb3_1": (7.0, 0.0)})
    assert team.planner.next_goal("tb3_0", -1) == 1        # alone so far: its whole tour
    assert team.planner.routes == {"tb3_0": [1, 2, 3, 4, 5, 6]}
    assert team.planner.next_goal("tb3_1", -1) == 6        # tb3_0 keeps 1, the rest is split
    assert team.planner.routes == {"tb3_0": [1, 2, 3], "tb3_1": [6, 5, 4]}
    team.poses["tb3_0"] = (1.0, 0.0)
    assert team.planner.next_goal("tb3_0", 1) == 2


def test_a_robot_with_nothing_to_gain_waits_and_the_team_ends_with_none():
    team = Team({"tb3_0": (0.0, 0.0), "tb3_1": (0.0, 0.0)})
    for name in (1, 2, 3, 4, 5):
        team.planner.scheduler.mark_found(name)
    assert team.planner.next_goal("tb3_0", -1) == 6
    assert team.planner.next_goal("tb3_1", -1) == WAIT
    team.poses["tb3_0"] = (6.0, 0.0)
    assert team.planner.next_goal("tb3_0", 6) is None
    assert team.planner.next_goal("tb3_1", -1) is None


def test_a_silent_robots_goal_goes_to_another_after_the_lapse():
    team = Team({"tb3_0": (4.5, 0.0), "tb3_1": (7.0, 0.0)})
    for name in (1, 2, 3, 4):
        team.planner.scheduler.mark_found(name)
    assert team.planner.next_goal("tb3_1", -1) == 6
    team.planner.hear("tb3_1", 6, APPROACHING, 0.0)
    assert team.planner.next_goal("tb3_0", -1) == 5
    team.poses["tb3_0"] = (5.0, 0.0)
    team.time = 5.0
    assert team.planner.next_goal("tb3_0", 5) == WAIT       # tb3_1 still drives to 6
    team.time = 5.0 + LAPSE + 1.0                           # tb3_1 has said nothing since 0
    assert team.planner.next_goal("tb3_0", -1) == 6


def test_a_robot_is_not_sent_again_where_it_failed():
    team = Team({"tb3_0": (0.0, 0.0)})
    assert team.planner.next_goal("tb3_0", -1) == 1
    team.planner.hear("tb3_0", 1, RELEASED, 0.0)
    assert team.planner.next_goal("tb3_0", -1) == 2
    assert 1 not in team.planner.routes["tb3_0"]


def test_a_token_one_robot_failed_at_goes_to_its_waiting_mate_at_once():
    team = Team({"tb3_0": (0.0, 0.0), "tb3_1": (4.2, 0.0)})
    for name in (1, 2, 3):
        team.planner.scheduler.mark_found(name)
    assert team.planner.next_goal("tb3_1", -1) == 4
    team.planner.hear("tb3_1", 4, APPROACHING, 0.0)
    assert team.planner.next_goal("tb3_0", -1) == WAIT     # tb3_1 takes 4, 5 and 6
    team.time = 1.0
    team.planner.hear("tb3_1", 4, RELEASED, 1.0)            # tb3_1 could not reach 4
    assert team.planner.next_goal("tb3_1", -1) == 5
    assert 4 not in team.planner.routes["tb3_1"]
    assert team.planner.next_goal("tb3_0", -1) == 4


def two_left_and_a_robot_between():
    """Tokens 1 and 6 left; tb3_0 at x 3.4 drives to 1 (then 6: 7.4 m); tb3_1 turns up at x 0.5."""
    team = Team({"tb3_0": (3.4, 0.0)})
    for name in (2, 3, 4, 5):
        team.planner.scheduler.mark_found(name)
    assert team.planner.next_goal("tb3_0", -1) == 1
    team.planner.hear("tb3_0", 1, APPROACHING, 0.0)
    team.poses["tb3_1"] = (0.5, 0.0)
    return team


def test_a_robot_that_turns_up_beside_a_mates_far_goal_takes_it_and_the_mate_asks_again():
    team = two_left_and_a_robot_between()
    # Kept: tb3_0 to 1 (2.4 m) and tb3_1 to 6 (5.5 m); taken: tb3_1 to 1 (0.5 m), tb3_0 to 6 (2.6 m).
    assert team.planner.next_goal("tb3_1", -1) == 1
    assert team.withdrawn == [("tb3_0", 1)]
    team.planner.hear("tb3_0", 1, APPROACHING, 0.0)     # its heartbeat before it heard: 1 stays tb3_1's
    assert team.planner.next_goal("tb3_0", -1) == 6
    assert team.planner.routes == {"tb3_0": [6], "tb3_1": [1]}


def test_a_goal_changes_hands_only_for_more_than_the_takeover_gain():
    team = two_left_and_a_robot_between()
    team.planner.takeover_gain = 3.0                     # the plan saves 2.9 m
    assert team.planner.next_goal("tb3_1", -1) == 6 and team.withdrawn == []


def test_a_robot_may_be_sent_again_to_the_goal_taken_from_it():
    team = two_left_and_a_robot_between()
    assert team.planner.next_goal("tb3_1", -1) == 1
    team.planner.hear("tb3_0", 1, RELEASED, 1.0)        # letting it go is no failure of its own
    team.planner.hear("tb3_1", 1, RELEASED, 2.0)        # tb3_1 cannot reach it after all
    team.poses["tb3_0"] = (1.5, 0.0)
    assert team.planner.next_goal("tb3_0", -1) == 1
