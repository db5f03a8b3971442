"""Wall following in closed loop: round trips of the simulator's worlds without bumps."""
import math

from behaviour_loop import ClosedLoop
from token_detector.roundtrip_monitor import RoundtripMonitor
from token_detector.wall_following import FindWall, WallFollower


def run_round_trip(world_name, max_time, dropout_rate=0.0):
    """Map-phase behaviours until the monitor reports the round trip."""
    loop = ClosedLoop(world_name, dropout_rate=dropout_rate)
    monitor = RoundtripMonitor()
    behaviours = [WallFollower(monitor=monitor), FindWall()]
    while not monitor.done and loop.robot.time < max_time:
        snapshot = loop.percepts()
        behaviour = next(b for b in behaviours if b.applicable(snapshot))
        loop.step(behaviour.act(snapshot))
    return loop, monitor


def visited_cells(path, cell):
    return set((int(x // cell), int(y // cell)) for x, y, _ in path)


def test_round_trip_of_the_small_world_without_bumps():
    loop, monitor = run_round_trip("small", max_time=400.0, dropout_rate=0.05)
    assert monitor.done
    assert loop.robot.bumps == 0
    # Round the dividing piece: both arms of the U and the passage above it.
    xs = [x for x, _, _ in loop.path]
    ys = [y for _, y, _ in loop.path]
    assert min(xs) < 0.5 and max(xs) > 1.5 and max(ys) > 1.5
    # Back where the wall following started (true pose, not just the monitor's view).
    end = loop.map_pose()
    assert math.hypot(end[0] - monitor.start[0], end[1] - monitor.start[1]) <= 0.2


def test_round_trip_of_the_lab_world_without_bumps():
    loop, monitor = run_round_trip("lab", max_time=3000.0)
    assert monitor.done
    assert loop.robot.bumps == 0
    # The lab is 13 x 10 cells of 0.6 m; left-wall following from the outer
    # wall passes through every cell of the part connected to it.
    assert len(visited_cells(loop.path, 0.6)) == 13 * 10
