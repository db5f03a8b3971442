# Two rooms joined by one corridor 0.40 m wide and 2.5 m long, where two Burgers cannot pass:
# the head-on meeting of team_headon.test, the killed robot of team_killed_robot.test.
# map.pgm/map.yaml is this world as a perfect phase 1 would have mapped it
# (labyrinth_sim.world_map at 0.02 m, as the seed maps, the cells the robot cannot reach
# unknown, saved by map_files.map_io); tb3_N_tokens.json are the robots' token files in
# team_headon.test, team_tokens.json the team's in team_killed_robot.test.
name: headon
wall_height: 0.20
walls:
  # west room, 1.5 x 1.5 m
  - {from: [0.0, 0.0], to: [1.5, 0.0]}
  - {from: [0.0, 0.0], to: [0.0, 1.5]}
  - {from: [0.0, 1.5], to: [1.5, 1.5]}
  - {from: [1.5, 0.0], to: [1.5, 0.55]}
  - {from: [1.5, 0.95], to: [1.5, 1.5]}
  # the corridor
  - {from: [1.5, 0.55], to: [4.0, 0.55]}
  - {from: [1.5, 0.95], to: [4.0, 0.95]}
  # east room, 1.2 x 1.9 m, with a wall piece in it
  - {from: [4.0, 0.0], to: [4.0, 0.55]}
  - {from: [4.0, 0.95], to: [4.0, 1.9]}
  - {from: [4.0, 0.0], to: [5.2, 0.0]}
  - {from: [5.2, 0.0], to: [5.2, 1.9]}
  - {from: [4.0, 1.9], to: [5.2, 1.9]}
  - {x: 4.75, y: 1.45, w: 0.5, h: 0.05}
tokens:
  - {name: 1, x: 4.9, y: 0.3}     # team_headon.test: tb3_0's, in the east room
  - {name: 2, x: 0.3, y: 1.2}     # team_headon.test: tb3_1's, in the west room
  - {name: 3, x: 1.2, y: 0.3}
  - {name: 4, x: 4.75, y: 1.15}
start: {x: 0.4, y: 0.4, yaw: 0.0}
