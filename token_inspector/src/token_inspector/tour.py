"""Visiting order of the remaining tokens: an open-path travelling salesman.

The robot starts at its pose and has to reach every remaining token once; it
need not come back, so the tour is an open path with a fixed start. Costs
come in two parts:

- ``start_costs[k]``: path length from the robot to token k;
- ``costs[j][k]``: path length from token j to token k.

``shortest_tour`` is exact (Held–Karp dynamic programming) up to
``EXACT_LIMIT`` tokens and a nearest-neighbour tour improved by 2-opt and
Or-opt beyond. ``nearest_neighbour`` is the seed's strategy: its first
token is the one closest to the robot, which the seed chose at each request.

Held–Karp accepts any costs; the local search assumes symmetric token-to-token
costs (a reversed stretch of the tour keeps its length).
"""

import numpy as np

# Held–Karp keeps 2^n * n partial tours: 13 tokens are 106 496 of them,
# well under a second; every token more doubles time and memory.
EXACT_LIMIT = 13
# Improvements smaller than this are rounding noise; ignoring them ends the local search.
TOLERANCE = 1e-9
# Perturbations of the iterated local search beyond EXACT_LIMIT.
KICKS = 50


def tour_length(order, start_costs, costs):
    """Length of visiting the tokens in order, starting at the robot."""
    if not len(order):
        return 0.0
    legs = sum(costs[a][b] for a, b in zip(order, order[1:]))
    return float(start_costs[order[0]] + legs)


def _held_karp_table(start_costs, costs):
    """best[mask, k]: the length of the shortest path that starts at the robot,
    visits exactly the tokens in the bit set mask and ends at token k; came_from[mask, k]
    the token before k on it (-1 for the first).

    Masks with the same number of tokens only depend on masks with one token
    less, so each such layer is one vectorised step over all its masks.
    """
    n = len(start_costs)
    masks = np.arange(1 << n)
    bits = (masks[:, None] >> np.arange(n)[None, :]) & 1
    sizes = bits.sum(axis=1)
    best = np.full((1 << n, n), np.inf)
    came_from = np.full((1 << n, n), -1, dtype=int)
    best[1 << np.arange(n), np.arange(n)] = start_costs
    for size in range(2, n + 1):
        layer = masks[sizes == size]
        for k in range(n):
            ending = layer[bits[layer, k] == 1]
            before = ending ^ (1 << k)
            # best[before, j] is inf for j not in before, so j ranges over before only.
            candidates = best[before] + costs[:, k][None, :]
            came_from[ending, k] = np.argmin(candidates, axis=1)
            best[ending, k] = candidates[np.arange(len(ending)), came_from[ending, k]]
    return best, came_from


def held_karp(start_costs, costs):
    """Optimal visiting order (list of token indices) by Held–Karp."""
    start_costs = np.asarray(start_costs, dtype=float)
    costs = np.asarray(costs, dtype=float)
    n = len(start_costs)
    if n == 0:
        return []
    best, came_from = _held_karp_table(start_costs, costs)
    mask = (1 << n) - 1
    last = int(np.argmin(best[mask]))
    order = []
    while last >= 0:
        order.append(last)
        mask, last = mask ^ (1 << last), int(came_from[mask, last])
    return order[::-1]


def subset_tour_lengths(start_costs, costs):
    """lengths[mask]: the shortest tour's length over exactly the tokens in the bit set mask
    (0 for none, inf when one of them cannot be reached). 2^n entries: at most EXACT_LIMIT tokens."""
    start_costs = np.asarray(start_costs, dtype=float)
    n = len(start_costs)
    if n == 0:
        return np.zeros(1)
    lengths = _held_karp_table(start_costs, np.asarray(costs, dtype=float))[0].min(axis=1)
    lengths[0] = 0.0
    return lengths


def nearest_neighbour(start_costs, costs):
    """Greedy order: always the closest token not visited yet."""
    remaining = list(range(len(start_costs)))
    order = []
    row = start_costs
    while remaining:
        nearest = min(remaining, key=lambda k: row[k])
        order.append(nearest)
        remaining.remove(nearest)
        row = costs[nearest]
    return order


def _with_ends(order, start_costs, costs):
    """(path, m): the order between two extra nodes, the robot and the open end.

    m is the cost matrix over the tokens plus the robot (index n) and the end
    (index n + 1): leaving the robot costs start_costs, reaching the end is
    free. With both ends fixed in place, the open path becomes an ordinary
    path between two fixed nodes, and every move below is a local edge swap.
    """
    n = len(start_costs)
    m = np.zeros((n + 2, n + 2))
    m[:n, :n] = costs
    m[n, :n] = start_costs
    return [n] + list(order) + [n + 1], m


def two_opt(path, m):
    """Reverse stretches of the path while that shortens it (first improvement).

    Reversing path[i..j] replaces the edges (path[i-1], path[i]) and
    (path[j], path[j+1]) by (path[i-1], path[j]) and (path[i], path[j+1]).
    """
    improved = True
    while improved:
        improved = False
        for i in range(1, len(path) - 2):
            for j in range(i + 1, len(path) - 1):
                a, b, c, d = path[i - 1], path[i], path[j], path[j + 1]
                if m[a, c] + m[b, d] < m[a, b] + m[c, d] - TOLERANCE:
                    path[i:j + 1] = path[i:j + 1][::-1]
                    improved = True
    return path


def _stretch_move(path, m, max_segment):
    """The first shortening move of a stretch of up to max_segment tokens, or None."""
    for length in range(1, max_segment + 1):
        for i in range(1, len(path) - length):
            first, last = path[i], path[i + length - 1]
            before, after = path[i - 1], path[i + length]
            saved = m[before, first] + m[last, after] - m[before, after]
            rest = path[:i] + path[i + length:]
            for k in range(len(rest) - 1):
                u, v = rest[k], rest[k + 1]
                if u == before:
                    continue   # back where it came from
                forward = m[u, first] + m[last, v] - m[u, v]
                backward = m[u, last] + m[first, v] - m[u, v]
                if min(forward, backward) < saved - TOLERANCE:
                    segment = path[i:i + length]
                    if backward < forward:
                        segment = segment[::-1]
                    return rest[:k + 1] + segment + rest[k + 1:]
    return None


def or_opt(path, m, max_segment=3):
    """Move stretches of up to max_segment tokens elsewhere, either way round,
    while that shortens the path.

    Catches what 2-opt's reversals cannot, like one token visited on the
    wrong side of a detour.
    """
    while True:
        moved = _stretch_move(path, m, max_segment)
        if moved is None:
            return path
        path = moved


def _descend(path, m):
    """2-opt and Or-opt in turn until neither shortens the path."""
    while True:
        length = _path_length(path, m)
        path = or_opt(two_opt(path, m), m)
        if _path_length(path, m) >= length - TOLERANCE:
            return path


def _path_length(path, m):
    return float(sum(m[a, b] for a, b in zip(path, path[1:])))


def _double_bridge(path, rng):
    """The path's tokens cut into four stretches A B C D and joined as A C B D:
    a jump 2-opt and Or-opt cannot undo in one move."""
    tokens = path[1:-1]
    p, q, r = sorted(rng.choice(np.arange(1, len(tokens)), 3, replace=False))
    tokens = tokens[:p] + tokens[q:r] + tokens[p:q] + tokens[r:]
    return [path[0]] + tokens + [path[-1]]


def local_search(start_costs, costs, kicks=KICKS, seed=0):
    """Iterated local search: nearest neighbour, descent, then kicks.

    Each kick is a double bridge of the best path so far followed by a
    descent, kept when it is shorter. The seeded generator makes the result
    repeatable.
    """
    path, m = _with_ends(nearest_neighbour(start_costs, costs), start_costs, costs)
    path = _descend(path, m)
    if len(path) < 6:
        return path[1:-1]   # a double bridge needs four tokens
    rng = np.random.RandomState(seed)
    best = _path_length(path, m)
    for _ in range(kicks):
        candidate = _descend(_double_bridge(path, rng), m)
        length = _path_length(candidate, m)
        if length < best - TOLERANCE:
            path, best = candidate, length
    return path[1:-1]


def shortest_tour(start_costs, costs, exact_limit=EXACT_LIMIT):
    """Visiting order of all tokens: exact up to exact_limit tokens, local search beyond."""
    if len(start_costs) <= exact_limit:
        return held_karp(start_costs, costs)
    return local_search(start_costs, costs)

