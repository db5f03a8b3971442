"""The pixy_msgs/PixyData message that pixy_node publishes for one frame of blocks.

Shared by the simulator node and the recorded test bags, so both carry the driver's
quirk: a frame without blocks has an empty header (zero stamp, no frame).
"""
from pixy_msgs.msg import PixyBlock, PixyData

FRAME_ID = "pixy_frame"   # pixy_node's default ~frame_id


def pixy_message(stamp, blocks):
    """PixyData for labyrinth_sim.pixy blocks seen at stamp (a rospy.Time)."""
    msg = PixyData()
    if blocks:
        msg.header.stamp, msg.header.frame_id = stamp, FRAME_ID
    for block in blocks:
        b = PixyBlock(type=PixyBlock.NORMAL_SIGNITURE, signature=block.signature, angle=block.angle)
        b.roi.x_offset, b.roi.y_offset = block.x, block.y
        b.roi.width, b.roi.height = block.width, block.height
        msg.blocks.append(b)
    return msg
