#!/usr/bin/env python3
"""Real-time factor of the simulator node for each sensor set.

Starts the node at full speed (speed:=0) on its own ROS master, lets it run,
and prints simulated seconds per wall second and per CPU second of the
simulator process (the single-core figure: the node is one busy thread).

    rosrun labyrinth_sim bench_simulation.py [--world lab] [--seconds 10]
"""
import argparse
import os
import subprocess
import sys
import time

SENSOR_SETS = [
    ['odom', 'truth'],
    ['odom', 'truth', 'scan'],
    ['odom', 'truth', 'pixy'],
    ['odom', 'truth', 'camera'],
    ['odom', 'truth', 'scan', 'camera', 'pixy'],
]
PORT = 11390  # a master of its own, so a running roscore is not disturbed
CLOCK_TICKS = os.sysconf('SC_CLK_TCK')


def simulator_pid():
    """The simulator started by this benchmark: other simulators may run on other masters."""
    port = (':%d' % PORT).encode()
    for pid in os.listdir('/proc'):
        if not pid.isdigit():
            continue
        try:
            with open('/proc/%s/cmdline' % pid, 'rb') as f:
                args = f.read().split(b'\0')
            with open('/proc/%s/environ' % pid, 'rb') as f:
                environment = f.read().split(b'\0')
        except OSError:
            continue
        masters = [e for e in environment if e.startswith(b'ROS_MASTER_URI=')]
        if any(a.endswith(b'/simulator') for a in args) and b'__name:=labyrinth_sim' in args \
                and masters and masters[0].rstrip(b'/').endswith(port):
            return int(pid)
    return None


def cpu_seconds(pid):
    with open('/proc/%d/stat' % pid) as f:
        fields = f.read().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / float(CLOCK_TICKS)  # utime + stime


def measure(world, sensors, seconds, sim_clock):
    launch = subprocess.Popen(['roslaunch', '-p', str(PORT), 'labyrinth_sim', 'simulation.launch',
                               'world:=' + world, 'speed:=0', 'sensors:=[%s]' % ', '.join(sensors)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.time() + 60
        pid = None
        while time.time() < deadline and (pid is None or sim_clock() is None):
            time.sleep(0.2)
            pid = pid or simulator_pid()
        if pid is None or sim_clock() is None:
            raise RuntimeError('the simulator did not start')
        time.sleep(1.0)  # past start-up (world loading, camera fit)
        wall0, sim0, cpu0 = time.time(), sim_clock(), cpu_seconds(pid)
        time.sleep(seconds)
        wall1, sim1, cpu1 = time.time(), sim_clock(), cpu_seconds(pid)
        return (sim1 - sim0) / (wall1 - wall0), (sim1 - sim0) / max(cpu1 - cpu0, 1e-9)
    finally:
        launch.terminate()
        launch.wait()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--world', default='lab', help='world as simulation.launch takes it (default: lab)')
    parser.add_argument('--seconds', type=float, default=10.0, help='wall seconds measured per sensor set')
    args = parser.parse_args()

    os.environ['ROS_MASTER_URI'] = 'http://localhost:%d' % PORT
    import rospy
    from rosgraph_msgs.msg import Clock

    latest = {}
    master = subprocess.Popen(['roscore', '-p', str(PORT)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        time.sleep(3.0)
        rospy.init_node('bench_simulation', disable_signals=True)
        rospy.Subscriber('/clock', Clock, lambda msg: latest.__setitem__('t', msg.clock.to_sec()), queue_size=1)
        print('world %s, %.0f s per sensor set' % (args.world, args.seconds))
        print('%-36s %14s %14s' % ('sensors', 'sim s/wall s', 'sim s/CPU s'))
        for sensors in SENSOR_SETS:
            latest.clear()
            wall_factor, cpu_factor = measure(args.world, sensors, args.seconds, lambda: latest.get('t'))
            print('%-36s %14.1f %14.1f' % (', '.join(sensors), wall_factor, cpu_factor))
            sys.stdout.flush()
    finally:
        rospy.signal_shutdown('done')
        master.terminate()
        master.wait()


if __name__ == '__main__':
    main()
