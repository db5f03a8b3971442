# scheduler_server parameters (the same defaults are in the code).
# shortest_tour: the order of the shortest total path over the remaining tokens,
#   replanned from the robot at every request (exact up to 13 tokens);
# nearest: the seed's strategy, the remaining token with the shortest path first.
strategy: shortest_tour
# Reports of a token as unreachable (skip_token_service) before it is given up; a skipped token
# comes again only when no token skipped fewer times is left.
max_skips: 2
# A robot of a team (~team_claims set, token_inspector.team_claims). How the team shares the tokens:
# found (the seed's option 1: only the others' visits are left out), claims (option 2: nor the
# tokens they approach) or central (option 3: the team_planner service ~team_planner gives each
# robot its next token).
coordination: claims
team_planner: /team/next_goal
# s without a word from a robot before its claim lapses and its token goes to another (longer than
# a restart of the scheduler takes, so a respawned one keeps its token); s between repeats of a
# robot's claim and visits; s to listen after a claim before answering, for a claim made at the
# same time to arrive.
claim_lapse: 10.0
claim_period: 1.0
claim_settle: 1.0
# The robot's inspector's phase topic: while no inspector publishes it (died, not restarted), the
# scheduler stops repeating, its claim released, so the team takes the robot for stopped.
inspector_phase: inspector/phase
