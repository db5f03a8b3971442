<?xml version="1.0"?>
<package format="3">
  <name>grid_move_base</name>
  <version>0.1.0</version>
  <description>Grid navigation as a plain-Python library: costmap from an occupancy grid, geodesics, an A* global planner, a scan-checked dynamic window controller and recoveries, and the Navigator that steps them. Phase 1's search drives with it in token_detector (search_driver in_process); phase 2's runners and pathfinder use its pieces.</description>
  <maintainer email="tokens@example.org">Token mission team</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>current_pos</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
