# gmapping parameters of phase 1, loaded over turtlebot3_slam's config/gmapping_params.yaml
# (what is not here is TurtleBot3's). (seed) marks the seed's values.
delta: 0.02            # (seed) m per map cell: token positions and the walls' faces to 2 cm
