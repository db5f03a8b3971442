# team_planner parameters (the same defaults are in the code).
# s without a word (a request, a claim) from a robot before it no longer counts in the plan and its
# goal goes to another robot: as long as the schedulers' claim_lapse.
claim_lapse: 10.0
# m of the plan's makespan (the longest route) a robot's goal must save before the planner gives it
# to the asking robot instead: about 10 s of driving, so that goals do not change hands over a
# difference in the path lengths' noise.
takeover_gain: 2.0
