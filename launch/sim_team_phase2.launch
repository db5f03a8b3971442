<launch>
  <!-- Phase 2 of a team in the simulator (issue 19): up to four robots, tb3_0 to tb3_3, at their
       start poses in a labyrinth whose map and tokens phase 1 saved. One map_server; each
       robot's amcl, move_base, pose transformer, pathfinder, scheduler and inspector in its
       namespace (token_inspector robot_phase2.launch); the schedulers share one token file and
       divide the tokens by coordination on /team/claims (central: with the team planner). -->
  <arg name="world" default="lab" doc="Simulator world (see labyrinth_sim simulation.launch); a map_server map makes map = sim_world"/>
  <arg name="map_file" doc="map_server YAML of the known labyrinth (phase 1's saved-map.yaml)"/>
  <arg name="token_file" doc="A COPY of phase 1's token_positions.json: the schedulers write the found flags into it"/>
  <arg name="robots" doc="The team, a YAML list of the simulator's robots named tb3_0 to tb3_3, e.g. [{name: tb3_0, x: 1.0, y: 1.5, yaw: 0.0}, {name: tb3_1, ...}] (sim_world frame): each named one gets its phase 2 nodes"/>
  <arg name="coordination" default="claims" doc="How the team shares the tokens: found (the seed's option 1), claims (option 2) or central (option 3, one team planner)"/>
  <arg name="strategy" default="shortest_tour" doc="Scheduler strategy: shortest_tour or the seed's nearest"/>
  <arg name="speed" default="3" doc="Simulation speed, multiple of real time (0: as fast as possible)"/>
  <arg name="seed" default="0" doc="Seed of the simulator's noise (robot i's: seed + i)"/>
  <arg name="faults" default="[]" doc="Faults the simulator injects into every robot, a YAML list (see labyrinth_sim simulation.launch)"/>
  <arg name="sensors" default="[odom, truth, scan, camera, pixy]" doc="Sensors the simulator gives each robot (labyrinth_sim simulation.launch): phase 2 looks through the Raspberry Pi camera only for the team mates' markers"/>
  <arg name="rates" default="{camera: 5}" doc="Sensor rates (Hz) replacing the real drivers' (labyrinth_sim simulation.launch): a camera rendered for every robot at raspicam_node's 10 Hz took most of the CPU, and two robots meeting head-on at 0.22 m/s close by 9 cm between two of five frames a second"/>
  <arg name="debug" default="false" doc="Show the inspectors' debug messages"/>
  <arg name="shutdown_when_finished" default="true" doc="Each inspector exits once it printed Finished"/>

  <include file="$(find labyrinth_sim)/launch/simulation.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="faults" value="$(arg faults)"/>
    <arg name="robots" value="$(arg robots)"/>
    <arg name="sensors" value="$(arg sensors)"/>
    <arg name="rates" value="$(arg rates)"/>
  </include>
  <node pkg="map_server" type="map_server" name="map_server" args="$(arg map_file)"/>
  <include if="$(eval coordination == 'central')" file="$(find token_inspector)/launch/team_planner.launch">
    <arg name="token_file" value="$(arg token_file)"/>
    <arg name="team" value="$(arg robots)"/>
  </include>
  <!-- roslaunch cannot loop over a list: one include per possible name, each if the team has it. -->
  <include if="$(eval 'tb3_0' in robots)" file="$(find token_inspector)/launch/robot_phase2.launch">
    <arg name="robot" value="tb3_0"/>
    <arg name="token_file" value="$(arg token_file)"/>
    <arg name="team" value="$(arg robots)"/>
    <arg name="coordination" value="$(arg coordination)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="debug" value="$(arg debug)"/>
    <arg name="shutdown_when_finished" value="$(arg shutdown_when_finished)"/>
  </include>
  <include if="$(eval 'tb3_1' in robots)" file="$(find token_inspector)/launch/robot_phase2.launch">
    <arg name="robot" value="tb3_1"/>
    <arg name="token_file" value="$(arg token_file)"/>
    <arg name="team" value="$(arg robots)"/>
    <arg name="coordination" value="$(arg coordination)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="debug" value="$(arg debug)"/>
    <arg name="shutdown_when_finished" value="$(arg shutdown_when_finished)"/>
  </include>
  <include if="$(eval 'tb3_2' in robots)" file="$(find token_inspector)/launch/robot_phase2.launch">
    <arg name="robot" value="tb3_2"/>
    <arg name="token_file" value="$(arg token_file)"/>
    <arg name="team" value="$(arg robots)"/>
    <arg name="coordination" value="$(arg coordination)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="debug" value="$(arg debug)"/>
    <arg name="shutdown_when_finished" value="$(arg shutdown_when_finished)"/>
  </include>
  <include if="$(eval 'tb3_3' in robots)" file="$(find token_inspector)/launch/robot_phase2.launch">
    <arg name="robot" value="tb3_3"/>
    <arg name="token_file" value="$(arg token_file)"/>
    <arg name="team" value="$(arg robots)"/>
    <arg name="coordination" value="$(arg coordination)"/>
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="debug" value="$(arg debug)"/>
    <arg name="shutdown_when_finished" value="$(arg shutdown_when_finished)"/>
  </include>
</launch>
