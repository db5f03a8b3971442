"""sim_run's checks between the phases (the launches themselves run in the rostests)."""
import pytest

from token_mission.sim_run import MissionError, fault_argument, phase1_distances


def test_phase1_without_a_map_is_a_mission_error_naming_the_folder(tmp_path):
    with pytest.raises(MissionError, match="phase 1 left no usable map and tokens in %s" % tmp_path):
        phase1_distances(str(tmp_path))


def test_faults_go_to_roslaunch_as_one_line_of_yaml():
    import yaml
    faults = [{"kind": "kidnap", "start": 60, "pose": [-0.21109529685865036, -0.5590257549021489, 3.0]},
              {"kind": "lidar_silent", "start": 30.5, "duration": 5}]
    argument = fault_argument(faults)
    assert "\n" not in argument and yaml.safe_load(argument) == faults
    assert fault_argument([]) == "[]"
