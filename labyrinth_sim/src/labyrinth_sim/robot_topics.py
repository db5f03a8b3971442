"""One simulated robot's ROS side: its drivers' topics and tf, its ground truth, its commands.

A robot alone (name "") has the real robot's names: ``odom``, ``scan``,
``cmd_vel``, ... in the node's namespace, frames ``odom``, ``base_footprint``
and the sensors', ground truth on ``sim/true_pose``. A team robot named
tb3_0 has them under its namespace and with its frame prefix, as
multi-robot TurtleBot3 setups name them: ``tb3_0/scan`` in frame
``tb3_0/base_scan``, tf ``tb3_0/odom`` -> ``tb3_0/base_footprint``, truth on
``sim/tb3_0/true_pose``. One ``/clock`` serves the team (the node's).
"""
import rospy
import tf2_ros
import yaml
from geometry_msgs.msg import PointStamped, Pose2D, PoseStamped, Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CompressedImage, LaserScan
from std_msgs.msg import String

from current_pos.conversions import pose_stamped, stamped_transform
from grid_navigation.planar import compose, inverse
from labyrinth_sim.sensor_messages import (camera_message, odometry_message, pixy_message, point_message,
                                           scan_message, sensor_frames)
from pixy_msgs.msg import PixyData

WORLD_FRAME = 'sim_world'


class RobotTopics(object):
    """Publishers and subscribers of the team robot ``name`` (a labyrinth_sim Simulation).

    on_command(linear, angular) and on_fault(yaml_text) are called from the
    subscribers' threads: the node serialises them with its stepping.
    """

    def __init__(self, name, simulation, base_frame, odom_frame, publish_world_tf, on_command, on_fault):
        self.name = name
        self.simulation = simulation
        self.prefix = name + '/' if name else ''
        sim_ns = 'sim/' + self.prefix
        self.base_frame, self.odom_frame = self.prefix + base_frame, self.prefix + odom_frame
        self.publish_world_tf = publish_world_tf
        self.odom_pub = rospy.Publisher(self.prefix + 'odom', Odometry, queue_size=10)
        prefix = self.prefix
        self.outputs = {  # reading kind -> (publisher, its message of (stamp, data)); odom has tf too
            'scan': (rospy.Publisher(prefix + 'scan', LaserScan, queue_size=5),
                     lambda stamp, ranges: scan_message(stamp, ranges, prefix)),
            'camera': (rospy.Publisher(prefix + 'raspicam_node/image/compressed', CompressedImage, queue_size=2),
                       lambda stamp, jpeg: camera_message(stamp, jpeg, prefix)),
            'pixy': (rospy.Publisher(prefix + 'my_pixy/block_data', PixyData, queue_size=10),
                     lambda stamp, blocks: pixy_message(stamp, blocks, prefix)),
            'truth': (rospy.Publisher(sim_ns + 'true_pose', PoseStamped, queue_size=10),
                      lambda stamp, pose: pose_stamped(pose, WORLD_FRAME, stamp)),
            'bump': (rospy.Publisher(sim_ns + 'bump', PointStamped, queue_size=10),
                     lambda stamp, pose: point_message(stamp, WORLD_FRAME, pose))}
        self.tf = tf2_ros.TransformBroadcaster()
        rospy.Subscriber(prefix + 'cmd_vel', Twist, lambda msg: on_command(msg.linear.x, msg.angular.z),
                         queue_size=1)
        # A teleport is a kidnapping, carried out (or refused) at the next step.
        rospy.Subscriber(sim_ns + 'teleport', Pose2D, lambda msg: on_fault(yaml.safe_dump(
            {'kind': 'kidnap', 'pose': [msg.x, msg.y, msg.theta]})), queue_size=1)
        rospy.Subscriber(sim_ns + 'fault', String, lambda msg: on_fault(msg.data), queue_size=10)

    def static_frames(self):
        """The sensors' frames below base_footprint, for a static broadcaster."""
        return sensor_frames(rospy.Time(0), self.base_frame, self.simulation.camera_model, self.prefix)

    def publish(self, kind, stamp, data):
        if kind == 'odom':
            self.publish_odom(stamp, data)
            return
        publisher, message = self.outputs[kind]
        publisher.publish(message(stamp, data))
        if kind == 'bump':
            rospy.logwarn_throttle(1.0, 'labyrinth_sim: %sbump at (%.2f, %.2f)',
                                   self.name + ' ' if self.name else '', data[0], data[1])

    def publish_odom(self, stamp, data):
        odom_pose, velocity = data
        transforms = [stamped_transform(stamp, self.odom_frame, self.base_frame, odom_pose)]
        if self.publish_world_tf:
            # Where odometry's frame truly lies: only for looking at the sim without SLAM.
            world_to_odom = compose(self.simulation.robot.pose, inverse(odom_pose))
            transforms.append(stamped_transform(stamp, WORLD_FRAME, self.odom_frame, world_to_odom))
        self.tf.sendTransform(transforms)
        self.odom_pub.publish(odometry_message(stamp, self.odom_frame, self.base_frame, odom_pose, velocity))
