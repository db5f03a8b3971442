"""The central planner's routes: every token once, fixed goals kept, near the best makespan."""
import itertools
import math

import numpy as np

from token_inspector import team_plan, tour

INF = float("inf")


def points_problem(robots, tokens):
    """Straight-line costs between robot and token points."""
    robots, tokens = np.asarray(robots, float), np.asarray(tokens, float)
    start = np.linalg.norm(robots[:, None, :] - tokens[None, :, :], axis=2)
    costs = np.linalg.norm(tokens[:, None, :] - tokens[None, :, :], axis=2)
    return start, costs


def makespan(routes, start, costs):
    return max(tour.tour_length(route, start[r], costs) for r, route in enumerate(routes))


def best_makespan(start, costs):
    """By brute force: every division of the tokens, each route in its shortest order."""
    robots, n = start.shape
    best = INF
    for owner in itertools.product(range(robots), repeat=n):
        longest = 0.0
        for r in range(robots):
            mine = [k for k in range(n) if owner[k] == r]
            if mine:
                order = tour.held_karp(start[r][mine], costs[np.ix_(mine, mine)])
                longest = max(longest, tour.tour_length([mine[i] for i in order], start[r], costs))
        best = min(best, longest)
    return best


def test_one_robot_gets_the_shortest_tour():
    start, costs = points_problem([(0, 0)], [(3, 0), (1, 0), (2, 1), (5, 5)])
    routes = team_plan.plan_routes(start, costs, [None])
    assert routes == [[1, 2, 0, 3]]   # 9.22 m; the greedy 1, 0, 2, 3 is 9.41 m


def test_two_robots_at_the_ends_of_a_line_take_their_own_halves():
    tokens = [(x, 0) for x in range(1, 9)]
    start, costs = points_problem([(0, 0), (9, 0)], tokens)
    routes = team_plan.plan_routes(start, costs, [None, None])
    assert sorted(routes[0]) == [0, 1, 2, 3] and sorted(routes[1]) == [4, 5, 6, 7]
    assert math.isclose(makespan(routes, start, costs), 4.0)


def test_a_robot_keeps_the_goal_it_drives_to():
    tokens = [(x, 0) for x in range(1, 9)]
    start, costs = points_problem([(0, 0), (9, 0)], tokens)
    routes = team_plan.plan_routes(start, costs, [7, None])   # robot 0 drives to the far end
    assert routes[0][0] == 7
    assert sorted(routes[0] + routes[1]) == list(range(8))


def test_no_robot_is_sent_where_it_cannot_go_and_tokens_none_can_reach_are_left():
    start, costs = points_problem([(0, 0), (10, 0)], [(1, 0), (2, 0), (9, 0), (50, 50)])
    start[0][2] = INF               # robot 0 failed at token 2
    start[:, 3] = INF               # token 3 shut off for everyone
    fixed = [None, None]
    assert team_plan.unassignable(start, fixed) == [3]
    routes = team_plan.plan_routes(start, costs, fixed)
    assert 2 not in routes[0] and 3 not in routes[0] + routes[1]
    assert sorted(routes[0] + routes[1]) == [0, 1, 2]


def test_a_token_a_robot_failed_at_is_nowhere_on_its_route_though_it_lies_on_its_way():
    start, costs = points_problem([(0, 0), (20, 0)], [(1, 0), (2, 0), (3, 0)])
    start[0][1] = INF               # robot 0 failed at token 1, between the other two
    for fixed, exact_limit in (([None, None], tour.EXACT_LIMIT), ([0, None], tour.EXACT_LIMIT),
                               ([None, None], 1)):
        routes = team_plan.plan_routes(start, costs, fixed, exact_limit)
        assert 1 in routes[1] and 1 not in routes[0]
        assert sorted(routes[0] + routes[1]) == [0, 1, 2]


def test_random_labyrinth_sized_problems_get_the_best_makespan():
    rng = np.random.RandomState(3)
    for _ in range(12):
        robots = rng.randint(2, 4)
        start, costs = points_problem(rng.uniform(0, 4, (robots, 2)), rng.uniform(0, 4, (6, 2)))
        routes = team_plan.plan_routes(start, costs, [None] * robots)
        assert sorted(sum(routes, [])) == list(range(6))
        # Within what the total's weight may trade for a shorter total.
        assert makespan(routes, start, costs) <= best_makespan(start, costs) * (1 + 3 * team_plan.TOTAL_WEIGHT)


def test_beyond_the_exact_limit_every_token_is_still_visited_once():
    rng = np.random.RandomState(5)
    start, costs = points_problem(rng.uniform(0, 4, (2, 2)), rng.uniform(0, 4, (8, 2)))
    routes = team_plan.plan_routes(start, costs, [None, None], exact_limit=5)
    assert sorted(sum(routes, [])) == list(range(8))
    assert makespan(routes, start, costs) <= 1.5 * best_makespan(start, costs)
