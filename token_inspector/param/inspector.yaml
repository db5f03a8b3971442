# inspector parameters (the same defaults are in the code). (seed) marks the seed's values.
control_rate: 10.0            # Hz of the behaviour and runner decisions
frame_id: map                 # frame of the goals sent to move_base and of the markers

# WallLocalizer: wall follow after global_localization until amcl_pose passes this gate.
min_localization_time: 3.0    # (seed) s of driving before any estimate counts
max_var_x: 0.007              # (seed) m^2, amcl_pose covariance[0]
max_var_y: 0.007              # (seed) m^2, covariance[7]
max_var_yaw: 0.007            # (seed) rad^2, covariance[35]
# Beyond the seed: a tight cloud on a look-alike place passes the variances, so the estimate
# must also come confirm_distance (straight line) from where it was first sure, or
# confirm_path along its way (circling an island), each scan on the way fitting the map there
# (grid_navigation.scan_agreement). Measured on recorded lab runs: 0.8 m straight, or 1.5 m
# along, passed a look-alike place 1.1 m off. confirm_distance 0: the seed's gate.
min_scan_agreement: 0.9       # share of the scan's beams ending within the tolerance of a wall
scan_agreement_tolerance: 0.05  # m from a beam's end point to the map's nearest wall face
# On phase 1's gmapping map of the lab world a look-alike kept fitting for 1.25 m straight, round
# a dead end; with 2.0 the right estimates passed at most 8 s later (bench_gate.py, 9 runs).
confirm_distance: 2.0         # m, straight line from the first sure estimate
confirm_path: 3.0             # m along the estimates (the lab's smallest island loop is 3.3 m)
# rad the heading must also turn on that way: one straight corridor fits every other, at any
# heading (phase 1's gmapping map of the lab world: 1.2 m straight passed a place 1.36 m and
# 90 degrees off).
confirm_turn: 1.5
relocalize_time: 120.0        # s without passing before global localization again (0: never)
# s amcl may stay sure while most of its scans do not fit the map before global localization
# again (0: never): a cloud on a look-alike place stays there (phase 1's gmapping map of the lab
# world: twice for the whole relocalize_time in one phase 2), fitting a scan now and then. Ten
# kidnapped starts on that map (bench_phase2.py --phase1 --runs 10 --seed 3 --time-limit 150), with
# 20 s: localized after 29-117 s, mean 51 s, six respreads; with 8 s: 29-76 s, mean 45 s, the same
# six respreads, the four runs with them 4-42 s sooner (none respread more often), 9 of 10 right either way.
max_misfit_time: 8.0
# Lost after the gate: the median share of the last lost_window scans on the map's walls below
# lost_agreement, and the inspector localizes again (localizer.LostCheck; lost_window 0: never).
lost_agreement: 0.85
lost_window: 10
# ... unless the median share among the beams not cut short (ending in the open with no wall of the map
# on their way: something the map lacks, a moved wall) is at least lost_unblocked (above 1: never so).
lost_unblocked: 0.9
base_frame: base_footprint    # frame of amcl's pose; the LiDAR's mount is looked up against it

# MoveBaseRunner
robot_radius: 0.105           # m; a token nearer a wall of the map than this is approached beside it
snap_radius: 0.25             # m; farthest that approach point may lie from the token
reach_distance: 0.025         # m, move_base feedback pose this near the token = reached (token_extent's margin)
max_failures: 10              # (seed) consecutive move_base failures before the WallFollowerRunner
recovery_time: 12.0           # (seed) s of wall following after a move_base failure
# A try fails when the robot has not come progress_distance from where it was progress_time ago:
# DWA shuttled back and forth at a corner for up to 560 s before move_base gave up (phase 2 on
# phase 1's gmapping map of the lab world).
progress_time: 30.0           # s (0: only move_base's result ends a try)
progress_distance: 0.5        # m
# s on one token, localizing again included, before it goes back to the scheduler as unreachable
# (skip_token_service: it comes again after the others; 0: never). The longest approach measured
# on the shipped worlds took 230 s (lab, move_base stalled by two tokens at walls).
give_up_time: 300.0

# WallFollowerRunner (and the WallLocalizer): phase 1's wall follower, farther from the wall
# so that move_base's next try does not start inside the walls' inflated cost.
wall_following:
  wall_distance: 0.30         # m from the LiDAR to the left wall (phase 1: 0.20)
  detection_distance: 0.40    # m, a wall nearer than this is "the wall" (phase 1: 0.30)
  min_wrap_distance: 0.20     # m, round a wall end it keeps the distance it has down to this (a narrow gap)
align_tolerance: 0.15         # rad, TurnTowardsGoal is done within this of the goal's bearing
goal_near: 0.5                # m, a goal this near, ahead and clear is driven to straight

# Stuck (token_detector.unstick): in contact a wall is nearer than the LiDAR's 12 cm minimum range
# and drops out of the scan. Told over the last window s to drive min_distance m or turn min_turn
# rad, and the pose made less than max_share of both: back off back_distance at back_speed against
# the way it pressed (if it only turned: the roomier straight way, then the other), else turn
# turn_back at turn_speed against its turn, each for at most max_time s; stuck again within
# retry_distance of the last back-off, the next way, and farther (see unstick.Unstick).
unstick:
  window: 3.0
  min_distance: 0.05
  min_turn: 0.5
  max_share: 0.2
  back_distance: 0.08
  back_speed: 0.05
  turn_back: 0.5
  turn_speed: 0.5
  max_time: 4.0
  retry_distance: 0.3
  # The 3rd back-off in a row at one place (2: after two) turns the robot round when the scan shows
  # the way it pressed clear: a team mate the LiDAR cannot see (robot_phase2.launch sets 2; 0: never).
  # A robot alone keeps 0: on the lab world one of 30 wall starts then stayed within 0.3 m of it.
  turn_round_after: 0

# Visit: the robot stands on the token.
# m, base within this of the centre by the localized pose: half a 10 cm token less amcl's error.
# With 0.05, amcl 1-2 cm off put the true base 5.6 cm from the centre, off the paper (5token_full).
token_extent: 0.03
pixy_match: 0.10              # m, Pixy view centre within this of the goal = the goal token
pixy_forward: 0.09            # m, Pixy view centre ahead of base_footprint
max_pose_age: 0.2             # s; a pose further from a Pixy sighting judges no visit by it
max_evidence_age: 1.0         # s; older poses and sightings judge no visit (late odometry is judged)
# A visit by the base's pose alone needs the scan of its time to fit the map from that pose (this share
# of its beams on the walls, as lost_agreement; 0: not checked): after a kidnap amcl's pose stood on a token.
min_visit_agreement: 0.85
# A visit by the base's pose alone (no Pixy sighting) counts after one turn on the spot, which ends
# early when the Pixy sees the token (visit.LookAround): on phase 1's gmapping maps the pose and the
# token's place together put the true base 5-7 cm off the token's centre, beside the paper.
look_around:
  speed: 1.0                  # rad/s (0: no turn, the base's pose alone makes the visit)
  clearance: 0.15             # m from the token to the map's nearest wall, else no turn (the Burger sweeps 11 cm)
pixy_signature: 1             # colour signature the token was trained as

# LaserScan topic the wall followers (the localizer's and the runner's) drive on, if fresh; empty: the
# scan. A team robot's is its scan with its team mates in it (teammate_scan, robot_phase2.launch); the
# localization and the visit checks always judge the scan itself.
drive_scan: ""

# A team robot's (robot_phase2.launch sets team: the team's names): two touring robots that meet
# where neither can pass give way by one rule (token_inspector.give_way), judged on each team
# mate's pose_tf, inspector/phase and move_base plan on plan_topic (under /NAME/ for a mate).
# Robots meet within meet_distance (m); a robot stands in another's way within clearance (m) of
# the first horizon (m) of its plan; the one that gives way drives to the nearest refuge
# clearance off the other's plan and stands there at most max_wait (s).
team: []
plan_topic: move_base/GlobalPlanner/plan
give_way:
  meet_distance: 1.0
  clearance: 0.3
  horizon: 2.0
  max_wait: 30.0

# Inputs (token_detector.input_watch): the robot stands still while scan or pose_tf has not come
# for their timeout (s), or while the scans have fewer than min_scan_returns returns (the LDS-01
# stopped), and drives on when they are back; camera and Pixy silences are only reported.
input_watch:
  scan_timeout: 1.0
  pose_timeout: 0.5
  camera_timeout: 2.0
  pixy_timeout: 1.0
  min_scan_returns: 10
