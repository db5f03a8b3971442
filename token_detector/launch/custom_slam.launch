<launch>
  <!-- SLAM for phase 1, the odom -> map pose transformer, and rviz with the camera's detections.
       gmapping as turtlebot3_slam starts it, with param/gmapping.yaml over TurtleBot3's parameters. -->
  <arg name="robot_description" default="true" doc="Publish the Burger's frames from its URDF (turtlebot3_remote.launch), as on the robot; the simulator publishes its own"/>
  <arg name="model" default="$(optenv TURTLEBOT3_MODEL burger)" doc="TurtleBot3 model for turtlebot3's launch files"/>
  <arg name="open_rviz" default="true" doc="Open rviz with the phase 1 view"/>
  <arg name="debug" default="false" doc="Log every pose the transformer converts"/>

  <include if="$(arg robot_description)" file="$(find turtlebot3_bringup)/launch/turtlebot3_remote.launch">
    <arg name="model" value="$(arg model)"/>
  </include>

  <include file="$(find turtlebot3_slam)/launch/turtlebot3_gmapping.launch">
    <arg name="model" value="$(arg model)"/>
  </include>
  <rosparam ns="turtlebot3_slam_gmapping" command="load" file="$(find token_detector)/param/gmapping.yaml"/>

  <include file="$(find current_pos)/launch/launch_transformer.launch">
    <arg name="debug" value="$(arg debug)"/>
  </include>

  <node if="$(arg open_rviz)" pkg="rviz" type="rviz" name="rviz_phase1"
        args="-d $(find token_detector)/rviz/phase1.rviz"/>
  <!-- The camera with the detections, for rviz's image panel (it cannot show compressed images). -->
  <include if="$(arg open_rviz)" file="$(find token_detector)/launch/image_viewer.launch">
    <arg name="display" value="false"/>
  </include>
</launch>
