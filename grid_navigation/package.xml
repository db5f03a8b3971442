<?xml version="1.0"?>
<package format="3">
  <name>grid_navigation</name>
  <version>0.1.0</version>
  <description>What the robot's code, the simulator and the evaluation share, as a ROS-free Python library: planar poses, costmap from an occupancy grid, geodesics and snapping to free space, an A* global planner, footprint and motion checks with a dynamic window controller and recoveries, the Navigator that steps them (phase 1's in-process search driver), scan points, amcl's likelihood-field sensor model and the share of a scan that fits a map (phase 2's localization gate and lost check).</description>
  <maintainer email="tokens@example.org">Token mission team</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>map_files</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
