<launch>
  <arg name="debug" default="true" doc="Log every converted pose (rospy debug level)"/>

  <!-- Stateless (tf in, PoseTF out): started again if it dies. -->
  <node pkg="current_pos" type="robot2map_conversion" name="robot2map_conversion" output="screen" respawn="true">
    <rosparam file="$(find current_pos)/param/robot2map_conversion.yaml" command="load"/>
    <param name="debug" value="$(arg debug)"/>
  </node>
</launch>
