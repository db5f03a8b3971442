<launch>
  <!-- Phase 2 of one robot of a team, in its namespace (robot:=tb3_0): its amcl and move_base
       (robot_navigation.launch), pose transformer, pathfinder, scheduler and inspector, on the one
       map that map_server serves on /map. The robots' schedulers share the token file and
       divide the tokens by coordination, telling each other on team_claims
       (token_inspector/TokenClaim, see scheduler.launch); each robot localizes on its own and
       prints Finished when the team has visited every token. -->
  <arg name="robot" doc="The robot's name: its namespace and frame prefix (tb3_0, tb3_1, ...)"/>
  <arg name="token_file" doc="The team's token file (a COPY of phase 1's): every scheduler writes the found flags into it"/>
  <arg name="team" doc="The team: a YAML list of its robots' names, or the simulator's robots list (their names count)"/>
  <arg name="team_claims" default="/team/claims" doc="TokenClaim topic the robots' schedulers share the tokens on"/>
  <arg name="coordination" default="claims" doc="How the team shares the tokens: found, claims or central (start team_planner.launch once for the team)"/>
  <arg name="strategy" default="shortest_tour" doc="Scheduler strategy: shortest_tour or the seed's nearest"/>
  <arg name="debug" default="false" doc="Show the inspector's debug messages"/>
  <arg name="shutdown_when_finished" default="false" doc="The inspector exits after Finished (the others go on)"/>

  <include file="$(find token_inspector)/launch/robot_navigation.launch">
    <arg name="robot" value="$(arg robot)"/>
    <arg name="local_costmap_scan" value="scan_with_teammates"/>
  </include>
  <group ns="$(arg robot)">
    <remap from="map" to="/map"/>
    <!-- The LiDAR does not see the other Burgers: their shared poses and the markers the camera sees go into
         the local costmap's scan. -->
    <node pkg="token_inspector" type="teammate_scan" name="teammate_scan" respawn="true">
      <rosparam file="$(find token_inspector)/param/teammate_scan.yaml" command="load"/>
      <rosparam param="team" subst_value="true">$(arg team)</rosparam>
      <param name="odom_frame" value="$(arg robot)/odom"/>
      <param name="base_frame" value="$(arg robot)/base_footprint"/>
    </node>
    <include file="$(find current_pos)/launch/launch_transformer.launch">
      <arg name="debug" value="false"/>
    </include>
    <param name="robot2map_conversion/base_frame" value="$(arg robot)/base_footprint"/>
    <include file="$(find token_inspector)/launch/find_path.launch">
      <arg name="token_file" value="$(arg token_file)"/>
      <arg name="map_topic" value="/map"/>
      <arg name="make_plan_service" value="move_base/make_plan"/>
    </include>
    <include file="$(find token_inspector)/launch/scheduler.launch">
      <arg name="token_file" value="$(arg token_file)"/>
      <arg name="strategy" value="$(arg strategy)"/>
      <arg name="team_claims" value="$(arg team_claims)"/>
      <arg name="coordination" value="$(arg coordination)"/>
    </include>
    <include file="$(find token_inspector)/launch/token_inspector.launch">
      <arg name="debug" value="$(arg debug)"/>
      <arg name="shutdown_when_finished" value="$(arg shutdown_when_finished)"/>
      <arg name="required" value="false"/>
    </include>
    <param name="inspector/base_frame" value="$(arg robot)/base_footprint"/>
    <param name="inspector/drive_scan" value="scan_with_teammates"/>
    <!-- Two touring robots that meet head-on where neither can pass: one gives way (give_way). -->
    <rosparam param="inspector/team" subst_value="true">$(arg team)</rosparam>
    <!-- Two robots that have not localized meet blind: the third back-off at one place turns round. -->
    <param name="inspector/unstick/turn_round_after" value="2"/>
  </group>
</launch>
