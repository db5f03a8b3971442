# amcl parameters of phase 2, loaded over turtlebot3_navigation's amcl.launch (what is not
# here is TurtleBot3's). Measured in the simulator against the true pose, on estimates amcl
# called sure (covariance below the seed's 0.007), median position error / median yaw error:
#   lab map 5token_full, one kidnapped start:
#     TurtleBot3's parameters                                  7.3 cm / 0.15 rad
#     this file but for its four odometry lines ("diff", 0.1)  5.2 cm / 0.11 rad
#   small world, one kidnapped start:
#     "diff", alphas 0.02, sigma 0.05, 90 beams               12.5 cm / 0.20 rad
#       the same with exact sensors and odometry               4.6 cm / 0.04 rad
#     this file ("diff-corrected")                             3.3 cm / 0.014 rad
#   (the workspace's amcl stand-in, 5token_full:               0.8 cm / 0.02 rad)
# The steady yaw error goes with amcl's "diff" model, the old one with a known error in its
# noise terms; "diff-corrected" wants alphas about ten times smaller, as its documentation
# says. The Burger's wheel odometry drifts a few degrees per metre, well inside these.
odom_model_type: diff-corrected
odom_alpha1: 0.02
odom_alpha2: 0.02
odom_alpha3: 0.02
odom_alpha4: 0.02
# The LDS-01: +-1.5 cm up to 0.5 m, +-5 % beyond, on walls 5 cm thick. TurtleBot3's sigma 0.2
# and z_rand 0.5 let a cloud 10 cm off fit as well as one on the robot. 60 of the 360 beams
# keep the likelihood from collapsing the cloud on one scan among look-alike corridors.
laser_max_beams: 60
laser_sigma_hit: 0.1
laser_z_hit: 0.95
laser_z_rand: 0.05
# likelihood_field scores a particle by the sum of its beams' likelihoods cubed, so a cloud a few
# cm off scores nearly as well as one on the robot; likelihood_field_prob multiplies them, as the
# beam model is meant. Six kidnapped starts on each lab map, sure estimates after the gate,
# median / 90th percentile of the error:
#   likelihood_field        5token_full 1.7-5.2 / 2.6-6.1 cm, 7token_round 1.6-3.3 / 3.3-4.8 cm
#   likelihood_field_prob   5token_full 1.3-2.0 / 1.9-2.4 cm, 7token_round 0.6-0.9 / 1.1-1.4 cm
# and the gate passed after 19-37 s instead of 32-97 s.
laser_model_type: likelihood_field_prob
# A kidnapped start spreads max_particles over the whole free space: 3000 leave the lab's
# look-alike corridors too thinly covered.
max_particles: 10000
# An update every 10 cm or 0.1 rad: two a second at 0.22 m/s (TurtleBot3: every 20 cm).
update_min_d: 0.1
update_min_a: 0.1
# TurtleBot3's resample_interval 1 stays: on phase 1's gmapping map of the lab world (688f542's),
# 10 kidnapped starts (bench_phase2.py --phase1 --runs 10 --seed 3 --time-limit 150), localized
# within 0.3 m of where the map puts the truth / median time to the gate: as here 9/10, 39 s;
# resample_interval 2 7/10, 34 s (one not localized); selective_resampling 8/10, 39 s (one not).
