# team_planner parameters (the same defaults are in the code).
# s without a word (a request, a claim) from a robot before it no longer counts in the plan and its
# goal goes to another robot: as long as the schedulers' claim_lapse.
claim_lapse: 10.0
