# scheduler_server parameters (the same defaults are in the code).
# shortest_tour: the order of the shortest total path over the remaining tokens,
#   replanned from the robot at every request (exact up to 13 tokens);
# nearest: the seed's strategy, the remaining token with the shortest path first.
strategy: shortest_tour
# Reports of a token as unreachable (skip_token_service) before it is given up; a skipped token
# comes again only when no token skipped fewer times is left.
max_skips: 2
