<launch>
  <!-- Phase 1: map on a first left-wall round trip, then find and save every token.
       Needs SLAM, the pose transformer and the robot (or the simulator): custom_slam.launch. -->
  <arg name="num_tokens" doc="Number of tokens in the labyrinth (required, at least 1)"/>
  <arg name="skip_roundtrip" default="false" doc="Skip the token-ignoring mapping round trip and search for tokens at once"/>
  <arg name="debug" default="false" doc="Show debug messages (active behaviour) in the console"/>
  <arg name="output_dir" default="$(env HOME)/killerrobot" doc="Where token_positions.json and saved-map.yaml/.pgm are written"/>
  <arg name="shutdown_when_finished" default="false" doc="Exit once all tokens are found (scripted runs); otherwise stand still until Ctrl-C"/>
  <arg name="search_driver" default="in_process" doc="What drives the search to the camera's sightings: in_process (grid_navigation's navigator in the node) or move_base (the move_base action; start token_inspector move_base.launch beside)"/>

  <!-- A detector that dies mid-mission is started again and takes over (token_detector.mission_note);
       a scripted run ends with it instead (required and respawn exclude each other). -->
  <node pkg="token_detector" type="token_detector" name="token_detector" output="screen"
        required="$(arg shutdown_when_finished)" respawn="$(eval not shutdown_when_finished)">
    <rosparam file="$(find token_detector)/param/token_detector.yaml" command="load"/>
    <param name="num_tokens" value="$(arg num_tokens)" type="int"/>
    <param name="skip_roundtrip" value="$(arg skip_roundtrip)"/>
    <param name="debug" value="$(arg debug)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="shutdown_when_finished" value="$(arg shutdown_when_finished)"/>
    <param name="search_driver" value="$(arg search_driver)"/>
  </node>
</launch>
