<launch>
  <arg name="token_file" default="$(env HOME)/killerrobot/token_positions.json"
       doc="Token file from phase 1 (positions of the tokens paths lead to)"/>
  <arg name="map_topic" default="map" doc="Latched OccupancyGrid the path lengths are measured on"/>
  <arg name="make_plan_service" default="/move_base/make_plan"
       doc="nav_msgs/GetPlan service that plans provide_path_service's paths"/>
  <arg name="params" default="$(find token_inspector)/param/pathfinder.yaml"
       doc="Parameter file (robot_radius, snap_radius, frame_id)"/>

  <!-- Started again if it dies: it keeps nothing but the map and the token file it reads. -->
  <node pkg="token_inspector" type="pathfinder" name="pathfinder" output="screen" respawn="true">
    <rosparam file="$(arg params)" command="load"/>
    <param name="token_file" value="$(arg token_file)"/>
    <remap from="map" to="$(arg map_topic)"/>
    <remap from="move_base/make_plan" to="$(arg make_plan_service)"/>
  </node>
</launch>
