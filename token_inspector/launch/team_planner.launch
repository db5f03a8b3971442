<launch>
  <!-- The team's central planner (coordination central): one for the whole team, in the team
       namespace beside its claims topic. The robots' schedulers ask it on /team/next_goal. -->
  <arg name="token_file" doc="The team's token file (the one the robots' schedulers write the found flags into)"/>
  <arg name="team" doc="The team: a YAML list of its robots' names, or the simulator's robots list (their names count)"/>
  <arg name="params" default="$(find token_inspector)/param/team_planner.yaml" doc="Parameter file (claim_lapse, takeover_gain)"/>

  <group ns="team">
    <node pkg="token_inspector" type="team_planner" name="planner" output="screen" respawn="true">
      <rosparam file="$(arg params)" command="load"/>
      <param name="token_file" value="$(arg token_file)"/>
      <rosparam param="team" subst_value="true">$(arg team)</rosparam>
    </node>
  </group>
</launch>
