"""The team's tokens divided among its robots so that the last one is visited soonest.

The seed's coordination option 3: one planner knows every robot's pose and
gives each robot a route, the tokens it visits in order. The robots drive at
one speed, so the time until the team's last visit is the longest route's
length, the makespan, which ``plan_routes`` minimises (the min-max multiple
travelling salesman problem):

- ``start_costs[r][k]``: path length from robot r to token k (inf where r
  cannot reach k, or must not be sent: it failed there); such a token is on
  none of r's route, not only not first (measured on the lab world: a robot
  that had failed at a token kept it further down its route, so its idle
  team mate was given nothing for 130 s);
- ``costs[j][k]``: path length from token j to token k;
- ``fixed[r]``: the token robot r drives to now (None: it waits for one). A
  robot keeps its goal; the routes are planned on behind it.

Exact up to ``tour.EXACT_LIMIT`` free tokens: Held–Karp gives each robot's
shortest tour over every subset of the tokens (``tour.subset_tour_lengths``),
and a dynamic programme over the robots splits the set, best[U] being the
best split of the token set U among the robots so far. Of two splits with
one makespan the shorter total wins: a metre of total counts as TOTAL_WEIGHT
m of makespan. Beyond the limit the tokens nearest to the team are planned
exactly and the rest added where they lengthen a route least; every visit
replans, so the far ones are planned exactly later.
"""
import functools

import numpy as np

from token_inspector import tour

TOTAL_WEIGHT = 1e-3


@functools.lru_cache(maxsize=None)
def _subset_pairs(n):
    """(U, S) for every set U of n tokens and every subset S of U, as bit masks: 3^n pairs
    (each token out of U, in U but not S, or in S)."""
    code = np.arange(3 ** n)
    union = np.zeros_like(code)
    subset = np.zeros_like(code)
    for k in range(n):
        code, digit = np.divmod(code, 3)
        union |= (digit > 0) << k
        subset |= (digit == 2) << k
    return union, subset


def _split(lengths):
    """Best division of all n tokens among the robots: one bit mask per robot.

    lengths[r][mask]: robot r's route length over the tokens in mask.
    """
    full = len(lengths[0]) - 1
    union, subset = _subset_pairs(full.bit_length())
    span, total = lengths[0].copy(), lengths[0].copy()   # of the best split of U among robots 0..r
    choices = []
    for mine in lengths[1:]:
        rest = union ^ subset
        new_span = np.maximum(mine[subset], span[rest])
        new_total = mine[subset] + total[rest]
        key = new_span + TOTAL_WEIGHT * new_total
        key[~np.isfinite(key)] = np.inf
        order = np.lexsort((key, union))      # by U, the best of each U first
        first = order[np.r_[True, union[order][1:] != union[order][:-1]]]
        choice = np.zeros_like(span, dtype=int)
        choice[union[first]] = subset[first]
        span = np.full_like(span, np.inf)
        total = np.full_like(total, np.inf)
        span[union[first]] = new_span[first]
        total[union[first]] = new_total[first]
        choices.append(choice)
    masks = []
    left = full
    for choice in reversed(choices):
        masks.append(int(choice[left]))
        left ^= masks[-1]
    return [left] + masks[::-1]


def _to_goal(start_costs, goal):
    """A robot's length to its fixed goal: 0 without one, and 0 when unknown (its pose is
    in an obstacle a moment): it drives there anyway."""
    if goal is None or not np.isfinite(start_costs[goal]):
        return 0.0
    return start_costs[goal]


def _first_costs(start_costs, costs, goal, tokens):
    """Lengths from a robot to each of tokens: straight there, or through its fixed goal."""
    if goal is None:
        return start_costs[tokens]
    return _to_goal(start_costs, goal) + costs[goal][tokens]


def unassignable(start_costs, fixed):
    """Token indices that no robot can reach and none drives to."""
    start_costs = np.asarray(start_costs, dtype=float)
    return [k for k in range(start_costs.shape[1])
            if k not in fixed and not np.isfinite(start_costs[:, k]).any()]


def plan_routes(start_costs, costs, fixed, exact_limit=tour.EXACT_LIMIT):
    """Routes, one list of token indices per robot (its fixed goal first), over every token
    some robot can reach, the makespan least."""
    start_costs = np.asarray(start_costs, dtype=float)
    costs = np.asarray(costs, dtype=float)
    left_out = set(unassignable(start_costs, fixed)) | set(k for k in fixed if k is not None)
    free = [k for k in range(costs.shape[0]) if k not in left_out]
    free.sort(key=lambda k: start_costs[:, k].min())
    exact, later = free[:exact_limit], free[exact_limit:]
    sub_costs = costs[np.ix_(exact, exact)]
    firsts = [_first_costs(start_costs[r], costs, goal, exact) for r, goal in enumerate(fixed)]
    lengths = [tour.subset_tour_lengths(first, sub_costs) for first in firsts]
    masks = np.arange(2 ** len(exact))
    for r, goal in enumerate(fixed):
        barred = sum(1 << i for i, k in enumerate(exact) if not np.isfinite(start_costs[r][k]))
        lengths[r][(masks & barred) != 0] = np.inf
        lengths[r][0] = _to_goal(start_costs[r], goal)
    routes = []
    for r, mask in enumerate(_split(lengths)):
        mine = [i for i in range(len(exact)) if mask >> i & 1]
        order = tour.held_karp(firsts[r][mine], sub_costs[np.ix_(mine, mine)])
        routes.append(([fixed[r]] if fixed[r] is not None else []) + [exact[mine[i]] for i in order])
    for k in later:
        routes = _cheapest_insertion(routes, k, start_costs, costs, fixed)
    return routes


def plan_cost(routes, start_costs, costs):
    """What plan_routes minimises: the longest route's length, and TOTAL_WEIGHT of the total."""
    lengths = [tour.tour_length(route, start_costs[r], costs) for r, route in enumerate(routes)]
    return max(lengths) + TOTAL_WEIGHT * sum(lengths)


def _cheapest_insertion(routes, token, start_costs, costs, fixed):
    """routes with token put where the longest route grows least, then the total, on a route of a
    robot that may visit it."""
    best = None
    for r, route in enumerate(routes):
        if not np.isfinite(start_costs[r][token]):
            continue
        for place in range(1 if fixed[r] is not None else 0, len(route) + 1):
            candidate = [route[:place] + [token] + route[place:] if j == r else other
                         for j, other in enumerate(routes)]
            key = plan_cost(candidate, start_costs, costs)
            if best is None or key < best[0]:
                best = (key, candidate)
    return best[1]
