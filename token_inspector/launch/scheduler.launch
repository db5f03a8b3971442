<launch>
  <arg name="token_file" default="$(env HOME)/killerrobot/token_positions.json"
       doc="Token file from phase 1; the scheduler writes the found flags back into it"/>
  <arg name="strategy" default="shortest_tour"
       doc="Visiting order: shortest_tour (shortest total path, replanned at every request) or the seed's nearest"/>
  <arg name="params" default="$(find token_inspector)/param/scheduler.yaml"
       doc="Parameter file (strategy)"/>
  <arg name="team_claims" default=""
       doc="For a robot of a team (launched in its namespace): the TokenClaim topic the robots' schedulers share the tokens on, e.g. /team/claims; empty for a robot alone"/>
  <arg name="coordination" default="claims"
       doc="How a team shares the tokens: found (leave the visited ones), claims (and the ones others approach) or central (team_planner.launch plans for all)"/>

  <!-- Started again if it dies: it keeps the found flags in its token file and its skip counts
       in ~skips. A new launch starts with no token given up (roslaunch sets this once, not on a
       respawn; a yaml param replaces the whole dict where rosparam would merge into it). -->
  <node pkg="token_inspector" type="scheduler_server" name="scheduler_server" output="screen" respawn="true">
    <rosparam file="$(arg params)" command="load"/>
    <param name="skips" type="yaml" value="{}"/>
    <param name="token_file" value="$(arg token_file)"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="team_claims" value="$(arg team_claims)"/>
    <param name="coordination" value="$(arg coordination)"/>
  </node>
</launch>
