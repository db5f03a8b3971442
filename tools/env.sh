# Source this to use the built workspace in a shell:  source tools/env.sh
# shellcheck source=tools/workspace.sh
source "$(dirname "${BASH_SOURCE[0]}")/workspace.sh"
# The venv (made from /usr/bin/python3 with system site packages) comes first so that
# `python3` and every `#!/usr/bin/env python3` node can import rospy.
[ -d "$TOKEN_VENV/bin" ] && export PATH="$TOKEN_VENV/bin:/usr/bin:$PATH"
# The workspace's setup chains what it was built on: the underlay, or /opt/ros/noetic.
if [ -f "$TOKEN_WS/devel/setup.bash" ]; then
  source "$TOKEN_WS/devel/setup.bash"
elif [ -f /opt/ros/noetic/setup.bash ]; then
  source /opt/ros/noetic/setup.bash
fi
# What turtlebot3's launch files read: the Burger with its LDS-01.
export TURTLEBOT3_MODEL="${TURTLEBOT3_MODEL:-burger}"
export LDS_MODEL="${LDS_MODEL:-LDS-01}"
