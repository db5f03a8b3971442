# One robot's word on one token, for a team on one token file (scheduler_server ~team_claims,
# the seed's coordination option 2). Each robot's scheduler publishes its claims and repeats
# its current claim and its visits every ~claim_period s; a robot not heard for ~claim_lapse s
# has its APPROACHING claim taken over by the others.
uint8 APPROACHING=0   # the token is this robot's goal: the others leave it
uint8 VISITED=1       # the robot has been on the token: done for the whole team
uint8 RELEASED=2      # the robot no longer approaches it (unreachable for it, or outranked)
uint8 WITHDRAWN=3     # the team planner (central) has taken it from the robot for another: it asks again

# stamp: when the claim was made (kept when it is repeated). Of two robots approaching the same
# token the earlier claim keeps it; of two made at the same time, the robot whose name sorts first.
Header header
string robot          # the robot's namespace, e.g. tb3_0
int64 token           # the token's name in the token file
uint8 state
