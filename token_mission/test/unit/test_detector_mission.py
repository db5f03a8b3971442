"""TokenMission in closed loop in the simulator's worlds: the whole small mission, the lab search."""
import math

from behaviour_loop import MissionLoop
from grid_navigation.planar import compose, inverse
from labyrinth_sim.world_map import world_occupancy_map
from map_files.token_file import Token, read_tokens
from token_detector.in_process_goals import InProcessGoals
from token_detector.mission import DONE, FINISHED, ROUNDTRIP_COMPLETE, STUCK, TokenMission
from token_detector.token_registry import TokenRegistry


def test_small_world_mission_finds_every_token_once_and_precisely(tmp_path):
    loop = MissionLoop("small")
    registry = TokenRegistry(str(tmp_path / "token_positions.json"))
    mission = TokenMission(len(loop.world.tokens), registry, goals=InProcessGoals())
    events = []
    while mission.phase != DONE and loop.robot.time < 600.0:
        step = mission.step(loop.percepts())
        events += step.events
        loop.step(step.command)
    assert events[0] == ROUNDTRIP_COMPLETE and events[-1] == FINISHED
    assert loop.robot.bumps == 0 and STUCK not in events   # Unstick never took a robot that moved
    # Map positions against the truth moved into the map frame (start pose).
    matched = set()
    for token in read_tokens(registry.path):
        x, y, _ = compose(loop.world.start, (token.x, token.y, 0.0))
        error, name = min((math.hypot(x - t.x, y - t.y), t.name) for t in loop.world.tokens)
        assert error < 0.03
        matched.add(name)
    assert matched == set(t.name for t in loop.world.tokens)


# Lab world run at 4x (issue 5): searching since 1374 s, five tokens
# registered (map frame, as the run wrote them), then the camera saw token 11
# past the end of the wall on its right; MoveTowardsToken drove into that wall
# end at 2345 s and stayed pressed against it until the timeout.
LAB_REGISTERED = [(3.025, 3.048), (4.178, 0.072), (2.388, 0.669), (3.063, 1.271),
                  (1.084, 4.816)]


LAB_POSE_AT_2336_S = (1.43, 5.48, 1.68)    # recorded true pose, world frame


def test_lab_world_token_past_a_wall_end_is_reached_without_touching_the_wall():
    loop = MissionLoop("lab")
    loop.robot.pose = LAB_POSE_AT_2336_S
    registry = TokenRegistry()
    registry.tokens = [Token(name, x, y, 0.0, False)
                       for name, (x, y) in enumerate(LAB_REGISTERED)]
    mission = TokenMission(len(loop.world.tokens), registry, skip_roundtrip=True, goals=InProcessGoals())
    poses = []
    while loop.robot.time < 60.0 and loop.robot.bumps == 0:
        loop.step(mission.step(loop.percepts()).command)
        poses.append(loop.robot.pose)
    assert loop.robot.bumps == 0, "bumped at %r" % (loop.robot.pose,)
    # It went on: token 11 registered (map positions against the truth moved
    # into the map frame), and the robot is driving, not stalled somewhere.
    token_11 = [t for t in loop.world.tokens if t.name == 11][0]
    found = [compose(loop.world.start, (t.x, t.y, 0.0)) for t in registry.tokens[5:]]
    assert any(math.hypot(x - token_11.x, y - token_11.y) < 0.05 for x, y, _ in found)
    last = poses[-50:]
    assert sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(last, last[1:])) > 0.3


def test_lab_world_search_drives_to_a_token_the_mapping_round_trip_saw():
    # The round trip's camera saw token 6, on the labyrinth's left side; the
    # search plans its way there on the map instead of following walls (and
    # takes the tokens its camera sees on the way).
    loop = MissionLoop("lab")
    slam_map = world_occupancy_map(loop.world, frame=loop.world.start)
    registry = TokenRegistry()
    mission = TokenMission(len(loop.world.tokens), registry, skip_roundtrip=True, goals=InProcessGoals())
    truth = dict((t.name, compose(inverse(loop.world.start), (t.x, t.y, 0.0)))
                 for t in loop.world.tokens)
    for _ in range(3):
        mission.sightings.add(truth[6][0] + 0.03, truth[6][1] - 0.02)
    behaviours, found = set(), set()
    while 6 not in found and loop.robot.time < 200.0:
        step = mission.step(loop.percepts(map=slam_map, time=loop.robot.time))
        behaviours.add(step.behaviour)
        loop.step(step.command)
        for token in registry.tokens:
            error, name = min((math.hypot(token.x - x, token.y - y), name)
                              for name, (x, y, _) in truth.items())
            assert error < 0.03
            found.add(name)
    assert 6 in found and loop.robot.bumps == 0
    assert "RevisitSighting" in behaviours and "WallFollower" not in behaviours


def test_without_goals_the_search_follows_walls_as_the_seed():
    loop = MissionLoop("lab")
    mission = TokenMission(len(loop.world.tokens), TokenRegistry(), skip_roundtrip=True)
    for _ in range(3):
        mission.sightings.add(1.0, 1.0)
    snapshot = loop.percepts(map=world_occupancy_map(loop.world, frame=loop.world.start))
    assert mission.step(snapshot).behaviour in ("WallFollower", "FindWall")
