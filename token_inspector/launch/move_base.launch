<launch>
  <!-- move_base, in both phases: beside the SLAM in phase 1 (the search drives to the camera's
       sightings with it), beside map_server and amcl in phase 2. As
       turtlebot3_navigation starts it, with param/move_base.yaml over TurtleBot3's parameters. -->
  <arg name="model" default="$(optenv TURTLEBOT3_MODEL burger)" doc="TurtleBot3 model for turtlebot3's launch files"/>
  <arg name="move_forward_only" default="false" doc="Only move forward (the real move_base's DWA planner gets no backward speeds)"/>
  <arg name="cmd_vel_topic" default="cmd_vel" doc="Where move_base's commands go (turtlebot3_navigation's default is /cmd_vel; relative, a team robot's namespace holds it)"/>
  <arg name="shutdown_costmaps" default="false" doc="Stop the real move_base's costmaps while it has no goal (phase 1: the mapping round trip needs none, and gmapping needs the CPU)"/>

  <include file="$(find turtlebot3_navigation)/launch/move_base.launch">
    <arg name="model" value="$(arg model)"/>
    <arg name="move_forward_only" value="$(arg move_forward_only)"/>
    <arg name="cmd_vel_topic" value="$(arg cmd_vel_topic)"/>
  </include>
  <rosparam ns="move_base" command="load" file="$(find token_inspector)/param/move_base.yaml"/>
  <param name="move_base/shutdown_costmaps" value="$(arg shutdown_costmaps)"/>
</launch>
