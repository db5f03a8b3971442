# One object seen by the Pixy CMUcam5, as jeskesen/pixy_ros's pixy_node publishes it
# (the constant's spelling is the driver's). If type is NORMAL_SIGNITURE, ignore angle.
uint16 NORMAL_SIGNITURE=0
uint16 COLOR_CODE=1

uint16 type
uint16 signature
sensor_msgs/RegionOfInterest roi
float32 angle # in radians
