# gmapping parameters of phase 1, loaded over turtlebot3_slam's config/gmapping_params.yaml
# (what is not here is TurtleBot3's). (seed) marks the seed's values.
delta: 0.02            # (seed) m per map cell: token positions and the walls' faces to 2 cm
# gmapping's own default. TurtleBot3's 100 cost about 1 s of CPU per scan at 2 cm cells here:
# gmapping matched one scan in 4 s of sim time, and once the simulator ran at 4.5x it lost track
# (150 failed matches in the lab's first 230 s, the round trip ended at 213 s). 30 match 0.63 scans
# a second (17 failures in phase 1), at some cost in map quality (lab: 3.2/4.5 cm on the map).
particles: 30
