<launch>
  <!-- Records a simulated run (true trajectory, true tokens, bumps, phases, found tokens) for
       mission_report and the benchmarks. Reads the simulator's ground truth: simulation only. -->
  <arg name="output" doc="Recording file (JSON), e.g. OUTPUT_DIR/recording.json; other runs already in it are kept"/>
  <arg name="run" default="phase1" doc="Name of this run in the recording: phase1 or phase2"/>
  <arg name="world" default="" doc="The simulator world's name, noted in the recording for the report"/>
  <arg name="world_is_map" default="false" doc="true when the world is phase 1's saved map (then sim_world is the map frame)"/>
  <arg name="phase_topics" default="[/token_detector/phase]" doc="std_msgs/String phase topics to time, a YAML list (phase 2: [/inspector/phase])"/>
  <arg name="robots" default="[]" doc="A team: the simulator's robots list (their names count), each recorded as run RUN/NAME from /sim/NAME/ and its namespace's topics; []: the robot alone"/>
  <arg name="tour_topic" default="" doc="MarkerArray of the visited tokens in order (phase 2: /inspector/tokens); empty: none"/>

  <node pkg="token_mission" type="mission_recorder" name="mission_recorder" output="screen">
    <param name="output" value="$(arg output)"/>
    <param name="run" value="$(arg run)"/>
    <param name="world" value="$(arg world)"/>
    <param name="world_is_map" value="$(arg world_is_map)"/>
    <rosparam param="phase_topics" subst_value="true">$(arg phase_topics)</rosparam>
    <param name="tour_topic" value="$(arg tour_topic)"/>
    <rosparam param="robots" subst_value="true">$(arg robots)</rosparam>
  </node>
</launch>
