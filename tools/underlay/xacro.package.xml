<?xml version="1.0"?>
<package format="2">
  <!-- Debian 12 has no xacro, and turtlebot3_description needs it to build and to load the
       Burger's URDF. ROS 1's xacro is on PyPI as a plain Python sdist (1.13.3); tools/setup.sh
       puts it into the underlay with this package.xml and xacro.CMakeLists.txt, which make it the
       catkin package `xacro` that $(find xacro)/xacro and find_package(catkin COMPONENTS xacro)
       look for. Ubuntu's ros-noetic-xacro replaces all of this. -->
  <name>xacro</name>
  <version>1.13.3</version>
  <description>xacro from PyPI, wrapped as a catkin package for the Debian underlay.</description>
  <maintainer email="tokens@example.org">Token mission team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>roslaunch</exec_depend>
</package>
