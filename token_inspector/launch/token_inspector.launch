<launch>
  <!-- Phase 2: localize, then visit every token the scheduler names, then print Finished.
       Needs custom_navigation.launch, the pose transformer, find_path.launch and scheduler.launch. -->
  <arg name="debug" default="false" doc="Show debug messages (runner decisions) in the console"/>
  <arg name="shutdown_when_finished" default="false" doc="Exit once every token is visited (scripted runs); otherwise stand still until Ctrl-C"/>
  <arg name="required" default="$(arg shutdown_when_finished)" doc="The launch ends when the inspector exits (a team robot's does not end its team's)"/>
  <arg name="params" default="$(find token_inspector)/param/inspector.yaml" doc="Parameter file (localization gate, runners, visit check)"/>

  <!-- An inspector that dies mid-tour is started again: it localizes anew and asks the scheduler
       for the next token (phase2_inspector_restart.test); a scripted run ends with it instead. -->
  <node pkg="token_inspector" type="inspector" name="inspector" output="screen"
        required="$(arg required)" respawn="$(eval not shutdown_when_finished)">
    <rosparam file="$(arg params)" command="load"/>
    <param name="debug" value="$(arg debug)"/>
    <param name="shutdown_when_finished" value="$(arg shutdown_when_finished)"/>
  </node>
</launch>
