# teammate_scan parameters (the same defaults are in the code).
map_frame: map
# A team mate's body in the scan: a disc of body_radius round its body centre, body_offset
# forward of its base_footprint (Burger: 138 mm wide, 178 mm long with the wheels, centre
# 32 mm behind the wheel axle; TurtleBot3's robot_radius 0.105).
body_radius: 0.105    # m
body_offset: -0.032   # m
# A localizing team mate counts once amcl's x and y variances are below this (m^2).
sure_variance: 0.01
