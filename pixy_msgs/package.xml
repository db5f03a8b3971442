<?xml version="1.0"?>
<package format="3">
  <name>pixy_msgs</name>
  <version>0.1.0</version>
  <description>Pixy CMUcam5 messages exactly as jeskesen/pixy_ros defines them (PixyData md5 ef2e0586b5303fe53a804dd89384f7c8), so that its pixy_node builds against this package and our nodes accept what it publishes.</description>
  <maintainer email="tokens@example.org">Token mission team</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
