<launch>
  <!-- On the TurtleBot (Raspberry Pi): base and LDS-01, the Pixy and the Raspberry Pi camera,
       the seed's three terminals (turtlebot3_robot, pixy_usb, camerav2_custom) in one launch.
       Needs TURTLEBOT3_MODEL=burger and LDS_MODEL=LDS-01 (tools/env.sh sets both). -->
  <arg name="camera_framerate" default="10" doc="Raspberry Pi camera frames per second"/>

  <include file="$(find turtlebot3_bringup)/launch/turtlebot3_robot.launch"/>

  <!-- Publishes /my_pixy/block_data; train the Pixy on a token first (see README). -->
  <include file="$(find pixy_node)/launch/pixy_usb.launch"/>

  <include file="$(find token_bringup)/launch/camera.launch">
    <arg name="framerate" value="$(arg camera_framerate)"/>
  </include>
</launch>
