"""sim_run's checks between the phases (the launches themselves run in the rostests)."""
import math
import os

import pytest
import rospkg

from labyrinth_sim.world_loaders import load_world
from token_mission import sim_runs
from token_mission.sim_run import TEAM_SPACING, MissionError, kidnapped_starts, phase1_distances, yaml_argument

LAB_MAP = os.path.join(os.path.dirname(rospkg.RosPack().get_path("token_mission")), "maps", "lab", "7token_round")


def test_phase1_without_a_map_is_a_mission_error_naming_the_folder(tmp_path):
    with pytest.raises(MissionError, match="phase 1 left no usable map and tokens in %s" % tmp_path):
        phase1_distances(str(tmp_path))


def test_faults_go_to_roslaunch_as_one_line_of_yaml():
    import yaml
    faults = [{"kind": "kidnap", "start": 60, "pose": [-0.21109529685865036, -0.5590257549021489, 3.0]},
              {"kind": "lidar_silent", "start": 30.5, "duration": 5}]
    argument = yaml_argument(faults)
    assert "\n" not in argument and yaml.safe_load(argument) == faults
    assert yaml_argument([]) == "[]"


def test_a_teams_starts_lie_apart_and_the_first_is_the_robot_alones():
    map_yaml, tokens = os.path.join(LAB_MAP, "saved-map.yaml"), os.path.join(LAB_MAP, "token_positions.json")
    world, distances = load_world(map_yaml, tokens_path=tokens), sim_runs.map_distances(map_yaml, tokens)
    # kidnapped_starts takes the map frame for the world's start pose, as phase 1 makes it; this world
    # is the map itself.
    world.start = (0.0, 0.0, 0.0)
    starts = kidnapped_starts(world, distances, 4, 3)
    assert len(starts) == 3 and kidnapped_starts(world, distances, 4)[0] == starts[0]
    assert all(math.hypot(a[0] - b[0], a[1] - b[1]) >= TEAM_SPACING for i, a in enumerate(starts) for b in starts[:i])
