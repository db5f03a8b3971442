"""The scheduler: tour order, found state on disk, restarts and bad input."""
import functools
import itertools
import math
import os

import pytest

from map_files.map_io import load_map
from map_files.token_file import Token, TokenFileError, read_tokens, write_tokens
from token_inspector.geodesic import GeodesicMap, TokenDistances
from token_inspector.schedule import ScheduleError, Scheduler, handout_order, load_tokens

MAPS = os.path.join(os.path.dirname(__file__), "..", "..", "..", "maps", "lab")


def straight_lines(tokens, rejected=()):
    """A path_length over straight lines, rejecting the named tokens like a wall would."""
    positions = {token.name: (token.x, token.y) for token in tokens}

    def path_length(x, y, name):
        if name not in positions or name in rejected:
            raise ValueError("token %r cannot be reached" % name)
        return math.hypot(positions[name][0] - x, positions[name][1] - y)
    return path_length


def line_tokens():
    # On a line: from 0 the shortest tour goes left to -1.2 first, nearest goes right.
    return [Token(name, x, 0.0, 0.0, False) for name, x in ((5, 1.0), (6, 2.0), (7, 3.0), (8, -1.2))]


def test_shortest_tour_against_nearest():
    tokens = line_tokens()
    assert handout_order(Scheduler(tokens, straight_lines(tokens)), (0.0, 0.0)) == [8, 5, 6, 7]
    assert handout_order(Scheduler(tokens, straight_lines(tokens), "nearest"), (0.0, 0.0)) == [5, 6, 7, 8]


def test_unknown_strategy():
    with pytest.raises(ValueError, match="unknown strategy 'fastest'"):
        Scheduler(line_tokens(), straight_lines(line_tokens()), "fastest")


def test_replans_from_where_the_robot_is():
    tokens = line_tokens()
    scheduler = Scheduler(tokens, straight_lines(tokens))
    assert scheduler.next_goal((0.0, 0.0)).name == 8
    # The robot ended up near the right end instead (kidnapped, detoured): go on from there.
    assert scheduler.next_goal((3.1, 0.0)).name == 7
    assert [t.name for t in scheduler.plan((3.1, 0.0))] == [7, 6, 5, 8]


def test_a_skipped_token_comes_again_after_the_others_and_is_given_up_at_max_skips():
    tokens = line_tokens()
    scheduler = Scheduler(tokens, straight_lines(tokens), max_skips=2)
    assert scheduler.next_goal((0.0, 0.0)).name == 8
    assert not scheduler.skip(8)                        # shut off by a moved wall, say
    assert scheduler.next_goal((-1.0, 0.0)).name == 5   # the others first, though 8 is nearest
    for found, position in ((5, (1.0, 0.0)), (6, (2.0, 0.0))):
        assert scheduler.next_goal(position, found).name == found + 1
    assert scheduler.next_goal((3.0, 0.0), 7).name == 8     # then 8 once more
    assert scheduler.skip(8) and scheduler.given_up(8)
    assert scheduler.next_goal((3.0, 0.0)) is None and scheduler.remaining() == []
    assert not scheduler.tokens[3].found
    with pytest.raises(ScheduleError, match="unknown token id 9"):
        scheduler.skip(9)
    with pytest.raises(ValueError, match="max_skips"):
        Scheduler(tokens, straight_lines(tokens), max_skips=0)


def test_skips_of_an_earlier_scheduler_carry_over():
    tokens = line_tokens()
    first = Scheduler(tokens, straight_lines(tokens), max_skips=2)
    first.skip(8)
    first.skip(5)
    first.skip(5)
    restarted = Scheduler(tokens, straight_lines(tokens), max_skips=2, skips=first.skips)
    assert restarted.given_up(5) and not restarted.given_up(8)
    assert handout_order(restarted, (0.0, 0.0)) == [6, 7, 8]    # 8 after the unskipped ones, 5 never


def test_found_state_survives_a_restart(tmp_path):
    path = str(tmp_path / "tokens.json")
    write_tokens(path, line_tokens())
    first = Scheduler(load_tokens(path), straight_lines(line_tokens()),
                      save=functools.partial(write_tokens, path))
    assert first.next_goal((0.0, 0.0)).name == 8
    assert first.next_goal((-1.2, 0.0), 8).name == 5
    assert first.next_goal((1.0, 0.0), 5).name == 6
    assert [t.name for t in read_tokens(path) if t.found] == [5, 8]
    # A new scheduler on the same file (the old one killed before 6 was reported)
    # resumes: 6 and 7 remain and neither 8 nor 5 comes back.
    second = Scheduler(load_tokens(path), straight_lines(line_tokens()),
                       save=functools.partial(write_tokens, path))
    assert [t.name for t in second.remaining()] == [6, 7]
    assert handout_order(second, (1.0, 0.0)) == [6, 7]
    assert all(t.found for t in read_tokens(path))


def test_unknown_id_changes_nothing_and_serving_goes_on(tmp_path):
    path = str(tmp_path / "tokens.json")
    write_tokens(path, line_tokens())
    before = open(path).read()
    scheduler = Scheduler(line_tokens(), straight_lines(line_tokens()),
                          save=functools.partial(write_tokens, path))
    with pytest.raises(ScheduleError, match=r"unknown token id 42 \(known: 5, 6, 7, 8\)"):
        scheduler.next_goal((0.0, 0.0), 42)
    assert open(path).read() == before
    assert scheduler.next_goal((0.0, 0.0), -1).name == 8
    # Reporting a token twice (a retried request) is no error.
    scheduler.next_goal((-1.2, 0.0), 8)
    assert scheduler.next_goal((-1.2, 0.0), 8).name == 5


def test_rejected_token_is_skipped_and_the_rest_served():
    tokens = line_tokens()
    scheduler = Scheduler(tokens, straight_lines(tokens, rejected=(6,)))
    assert scheduler.skipped == {6: "token 6 cannot be reached"}
    assert handout_order(scheduler, (0.0, 0.0)) == [8, 5, 7]


def test_no_reachable_token_is_an_error_not_the_end():
    tokens = line_tokens()
    lengths = straight_lines(tokens)

    def walled_off(x, y, name):
        # The robot stands in a closed room on the far right; the tokens are outside it.
        return math.inf if x > 10.0 else lengths(x, y, name)
    scheduler = Scheduler(tokens, walled_off)
    with pytest.raises(ScheduleError, match=r"no remaining token \(5, 6, 7, 8\) is reachable"):
        scheduler.next_goal((20.0, 0.0))
    assert scheduler.next_goal((0.0, 0.0)).name == 8


def test_robot_off_the_map_is_an_error():
    tokens = line_tokens()
    lengths = straight_lines(tokens)

    def bounded(x, y, name):
        if abs(x) > 10.0:
            raise ValueError("(%.2f, %.2f) has no free space within 0.25 m" % (x, y))
        return lengths(x, y, name)
    with pytest.raises(ScheduleError, match=r"no path from the robot at \(30.00, 0.00\)"):
        Scheduler(tokens, bounded).next_goal((30.0, 0.0))


@pytest.mark.parametrize("content, problem", [
    (None, "cannot read"),
    ("", "the file is empty"),
    ("[]", "lists no tokens"),
    ("{not json", "not valid JSON"),
    ('[{"name": 0}]', "token 0 has no 'map_position'"),
])
def test_bad_token_files_name_the_file(tmp_path, content, problem):
    path = str(tmp_path / "tokens.json")
    if content is not None:
        with open(path, "w") as stream:
            stream.write(content)
    with pytest.raises(TokenFileError) as error:
        load_tokens(path)
    assert str(error.value).startswith(path + ": ")
    assert problem in str(error.value)


def test_lab_map_tour_is_the_brute_force_optimum(tmp_path):
    folder = os.path.join(MAPS, "7token_round")
    grid = load_map(os.path.join(folder, "saved-map.yaml"))
    tokens = read_tokens(os.path.join(folder, "token_positions.json"))
    distances = TokenDistances(GeodesicMap(grid.data, grid.resolution, grid.origin), tokens)
    start = (0.0, -1.0)
    scheduler = Scheduler(tokens, distances.path_length)
    visited = handout_order(scheduler, start)
    by_name = {token.name: token for token in tokens}

    def length(names):
        total, position = 0.0, start
        for name in names:
            total += distances.path_length(position[0], position[1], name)
            position = (by_name[name].x, by_name[name].y)
        return total
    best = min(itertools.permutations(by_name), key=length)
    assert sorted(visited) == sorted(by_name)
    assert length(visited) == pytest.approx(length(best), rel=1e-9)
    # The seed's nearest-token order is longer here.
    assert length(handout_order(Scheduler(tokens, distances.path_length, "nearest"), start)) > length(best) + 0.1
