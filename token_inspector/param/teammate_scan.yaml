# teammate_scan parameters (the same defaults are in the code).
map_frame: map
# A team mate's body in the scan: a disc of body_radius round its body centre, body_offset
# forward of its base_footprint (Burger: 138 mm wide, 178 mm long with the wheels, centre
# 32 mm behind the wheel axle; TurtleBot3's robot_radius 0.105).
body_radius: 0.105    # m
body_offset: -0.032   # m
# A localizing team mate counts once amcl's x and y variances are below this (m^2), and the
# mates' shared poses count while this robot localizes once its own amcl is as sure.
sure_variance: 0.01
# Team mates the Raspberry Pi camera sees by their markers (token_inspector.mate_sighting).
camera_position: [0.009, 0.004, 0.15]   # m, the camera in base_footprint (the calibration grid's fit)
marker_bottom: 0.09      # m, the marker sleeve's lower rim above the floor
marker_radius: 0.06      # m
# m from base_footprint: placed within 5 cm out to 0.6 m, nearer than true farther on (the floor
# fit is extrapolated past the calibration grid's 0.8 m).
sighting_range: 1.0
# s a camera frame's sightings stay in the scan: 5 frames of raspicam_node's 10 Hz, 2.5 of the
# team simulation's 5 Hz.
sighting_lifetime: 0.5
odom_frame: odom
# This robot's inspector's phase (latched): shared poses count from touring on.
inspector_phase: inspector/phase
base_frame: base_footprint
