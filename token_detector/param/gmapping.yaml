# gmapping parameters of phase 1, loaded over turtlebot3_slam's config/gmapping_params.yaml
# (what is not here is TurtleBot3's). (seed) marks the seed's values.
delta: 0.02            # (seed) m per map cell: token positions and the walls' faces to 2 cm
# gmapping's own default. TurtleBot3's 100 cost about 1 s of CPU per scan at 2 cm cells here:
# gmapping matched one scan in 4 s of sim time, and once the simulator ran at 4.5x it lost track
# (150 failed matches in the lab's first 230 s, the round trip ended at 213 s). 30 match 0.63 scans
# a second (17 failures in phase 1), at some cost in map quality (lab: 3.2/4.5 cm on the map).
particles: 30
# TurtleBot3: 2.0. Every map update draws the best particle's whole trajectory afresh (one ray
# per beam and scan node) in gmapping's scan callback, so its cost grows with the round trip and
# takes the time of scan matches: on the lab world at 6x, 2 s let gmapping match 887 scans in
# phase 1's 1940 sim s, 10 s 1420 (1.6x), and five seeds then gave 1.3-2.0 cm median, 2.8-4.4 cm
# max on the map where 2 s had left about one run in five at 3.2-3.5/4.5-12.0 cm. The detector
# and move_base see the map 10 s old at most; the map saved at the end is the last one.
map_update_interval: 10.0
