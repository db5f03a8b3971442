<launch>
  <!-- On the remote PC, phase 2 in one launch (the seed's steps 7 to 11): map server, amcl and
       move_base, the pose transformer, pathfinder, scheduler and the inspector. Put the robot
       anywhere in the labyrinth; it localizes, visits every token and prints Finished. -->
  <arg name="map_file" default="$(env HOME)/killerrobot/saved-map.yaml" doc="Map saved by phase 1"/>
  <arg name="token_file" default="$(env HOME)/killerrobot/token_positions.json" doc="Tokens saved by phase 1; the scheduler marks found tokens in it"/>
  <arg name="strategy" default="shortest_tour" doc="Token order: shortest_tour (real path lengths) or nearest (the seed's)"/>
  <arg name="open_rviz" default="true" doc="Open rviz with the phase 2 view"/>
  <arg name="move_forward_only" default="false" doc="Only move forward (move_base)"/>
  <arg name="debug" default="false" doc="Show the inspector's debug messages"/>

  <include file="$(find token_inspector)/launch/custom_navigation.launch">
    <arg name="map_file" value="$(arg map_file)"/>
    <arg name="open_rviz" value="$(arg open_rviz)"/>
    <arg name="move_forward_only" value="$(arg move_forward_only)"/>
  </include>
  <include file="$(find current_pos)/launch/launch_transformer.launch">
    <arg name="debug" value="false"/>
  </include>
  <include file="$(find token_inspector)/launch/find_path.launch">
    <arg name="token_file" value="$(arg token_file)"/>
  </include>
  <include file="$(find token_inspector)/launch/scheduler.launch">
    <arg name="token_file" value="$(arg token_file)"/>
    <arg name="strategy" value="$(arg strategy)"/>
  </include>
  <include file="$(find token_inspector)/launch/token_inspector.launch">
    <arg name="debug" value="$(arg debug)"/>
  </include>
</launch>
