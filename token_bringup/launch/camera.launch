<launch>
  <!-- The Raspberry Pi camera v2 as the seed set it up (its camerav2_custom.launch):
       410x308 keeps the Pi cool and the frames on time, saturation 70 and incandescent white
       balance make the red tokens stand out under the lab's lights. The camera_info is
       raspicam_node's own calibration for 410x308; token_detector's ground projection uses
       its own grid (token_detector/config/camera_grid_410x308.csv), measured at this size.
       Images: /raspicam_node/image/compressed. -->
  <arg name="framerate" default="10" doc="Frames per second"/>
  <arg name="camera_frame_id" default="raspicam" doc="Frame of the camera's images"/>

  <node pkg="raspicam_node" type="raspicam_node" name="raspicam_node" output="screen">
    <param name="private_topics" value="true"/>
    <param name="camera_frame_id" value="$(arg camera_frame_id)"/>
    <param name="camera_info_url" value="package://raspicam_node/camera_info/camerav2_410x308.yaml"/>
    <param name="camera_name" value="camerav2_410x308"/>
    <param name="width" value="410"/>
    <param name="height" value="308"/>
    <param name="framerate" value="$(arg framerate)"/>
    <param name="saturation" value="70"/>
    <param name="awb_mode" value="incandescent"/>
    <param name="enable_raw" value="false"/>
  </node>
</launch>
