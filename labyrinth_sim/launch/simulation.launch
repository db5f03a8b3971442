<launch>
  <arg name="world" default="lab" doc="Shipped world name (worlds/NAME.yaml), a path to a YAML world, a map_server map YAML (tokens from token_positions.json beside it) or a Gazebo SDF world, or random:SEED[:islands]"/>
  <arg name="speed" default="1.0" doc="Simulation speed as a multiple of real time; 0 runs as fast as the CPU allows"/>
  <arg name="seed" default="0" doc="Seed of every noise source (odometry drift, lidar, camera, pixy)"/>
  <arg name="noise" default="true" doc="Sensor noise and odometry drift on (false: perfect sensors and odometry)"/>
  <arg name="odom_scale_std" default="0.005" doc="Odometry drift: standard deviation of each wheel's scale error (drawn once per run)"/>
  <arg name="odom_noise_std" default="0.002" doc="Odometry drift: wheel travel noise, metres per square root of metre rolled"/>
  <arg name="lighting" default="0.0" doc="Camera lighting variation, 0 (even light) to 1 (strong gain and gradient)"/>
  <arg name="sensors" default="[odom, truth, scan, camera, pixy]" doc="Sensors to simulate, a YAML list"/>
  <arg name="rates" default="{}" doc="Sensor rates (Hz) replacing the real drivers', a YAML map such as {camera: 5}"/>
  <arg name="publish_world_tf" default="false" doc="Publish the true sim_world -> odom transform (only without SLAM or localization, which own map -> odom)"/>
  <arg name="faults" default="[]" doc="Faults to inject, a YAML list such as [{kind: lidar_silent, start: 30, duration: 5}] (kinds and their parameters: labyrinth_sim/faults.py); more at run time on /sim/fault"/>
  <arg name="robots" default="[]" doc="A team instead of one robot at the world's start, a YAML list such as [{name: tb3_0, x: 1.0, y: 1.5, yaw: 0.0}, ...]: each robot's topics in its namespace, its frames prefixed (tb3_0/odom), its truth under /sim/NAME/"/>
  <arg name="open_rviz" default="false" doc="Open rviz with the simulator view"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="labyrinth_sim" type="simulator" name="labyrinth_sim" output="screen" required="true">
    <param name="world" value="$(arg world)"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="noise" value="$(arg noise)"/>
    <param name="lighting" value="$(arg lighting)"/>
    <param name="odom_scale_std" value="$(arg odom_scale_std)"/>
    <param name="odom_noise_std" value="$(arg odom_noise_std)"/>
    <rosparam param="sensors" subst_value="true">$(arg sensors)</rosparam>
    <rosparam param="rates" subst_value="true">$(arg rates)</rosparam>
    <param name="publish_world_tf" value="$(arg publish_world_tf)"/>
    <rosparam param="faults" subst_value="true">$(arg faults)</rosparam>
    <rosparam param="robots" subst_value="true">$(arg robots)</rosparam>
  </node>

  <node if="$(arg open_rviz)" pkg="rviz" type="rviz" name="rviz_simulation"
        args="-d $(find labyrinth_sim)/rviz/simulation.rviz"/>
  <!-- The camera for rviz's image panel (rviz cannot show compressed images here). -->
  <include if="$(arg open_rviz)" file="$(find token_detector)/launch/image_viewer.launch">
    <arg name="display" value="false"/>
  </include>
</launch>
