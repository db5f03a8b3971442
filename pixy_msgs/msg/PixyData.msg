# All blocks of one Pixy frame. The real driver sends a zero stamp when blocks is empty.
std_msgs/Header header
PixyBlock[] blocks
