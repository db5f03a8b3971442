"""TokenMission phases on hand-made percepts, and the parameter file (closed-loop runs are
token_mission's test_detector_mission.py)."""
import math
import os

import pytest

from map_files.token_file import read_tokens
from token_detector.in_process_goals import InProcessGoals
from token_detector.mission import (CARRIED_OFF, DONE, FINISHED, MAPPING, PARAM_SECTIONS, ROUNDTRIP_COMPLETE,
                                    SEARCHING, TOKEN_KNOWN, TOKEN_REGISTERED, TokenMission, load_params)
from token_detector.percepts import Percepts, WallPoint
from token_detector.pixy_detector import PixycamDetector
from token_detector.raspicam_detector import RaspicamDetector
from token_detector.token_registry import TokenRegistry
from token_detector.wall_following import WallFollowingParams


PARAM_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "param",
                          "token_detector.yaml")


def along_wall(pose):
    return Percepts(sectors={"front": 1.0, "front_left": 0.23, "left": 0.2},
                    left_wall=WallPoint(0.2, math.pi / 2), pose=pose)


def test_mapping_ignores_tokens_then_switches_after_the_round_trip():
    mission = TokenMission(1, TokenRegistry())
    assert mission.phase == MAPPING
    on_token = along_wall((0.0, 0.0, 0.0))
    on_token.on_token = True
    assert mission.step(on_token).behaviour == "WallFollower"
    mission.step(along_wall((1.0, 0.0, 0.0)))
    step = mission.step(along_wall((0.05, 0.0, 0.0)))
    assert step.events == [ROUNDTRIP_COMPLETE]
    assert mission.phase == SEARCHING


def test_search_stops_once_all_tokens_are_registered(tmp_path):
    registry = TokenRegistry(str(tmp_path / "tokens.json"))
    mission = TokenMission(1, registry, skip_roundtrip=True)
    assert mission.phase == SEARCHING
    crossing = along_wall((0.0, 0.0, 0.0))
    crossing.on_token, crossing.pixy_points = True, [(0.09, 0.0)]
    assert mission.step(crossing).behaviour == "StepOntoToken"
    step = mission.step(along_wall((0.2, 0.0, 0.0)))
    assert step.events == [TOKEN_REGISTERED, FINISHED]
    assert step.command == (0.0, 0.0) and mission.phase == DONE
    assert mission.step(along_wall((0.3, 0.0, 0.0))).command == (0.0, 0.0)
    assert len(read_tokens(registry.path)) == 1


def test_a_crossing_the_registry_knows_is_reported_and_not_counted():
    class KnowsEveryToken(TokenRegistry):
        def register(self, x, y, angle, anchor=None, grid=None):
            return None     # e.g. a registered token the SLAM map has since moved here

    mission = TokenMission(1, KnowsEveryToken(), skip_roundtrip=True)
    crossing = along_wall((0.0, 0.0, 0.0))
    crossing.on_token, crossing.pixy_points = True, [(0.09, 0.0)]
    mission.step(crossing)
    step = mission.step(along_wall((0.2, 0.0, 0.0)))
    assert step.events == [TOKEN_KNOWN] and mission.phase == SEARCHING
    assert mission.crossing() == pytest.approx((0.09, 0.0))


def test_a_pause_takes_the_drive_from_every_behaviour_and_forgets_the_last_command():
    mission = TokenMission(1, TokenRegistry())
    mission.step(along_wall((0.0, 0.0, 0.0)))
    assert mission.mapping.active is not None and mission.command is not None
    mission.pause()
    assert mission.mapping.active is None and mission.search.active is None
    resumed = along_wall((0.0, 0.0, 0.0))
    mission.step(resumed)
    assert resumed.command is None, "the stuck watch must not take the standstill for a robot that did not obey"


@pytest.mark.parametrize("skip_roundtrip", [False, True])
def test_a_carried_off_robot_stands_still_for_good_and_registers_nothing(tmp_path, skip_roundtrip):
    class CarriedOffFromTheSecondStep(object):
        def __init__(self):
            self.steps = 0

        def observe(self, percepts):
            self.steps += 1
            return self.steps >= 2

    registry = TokenRegistry(str(tmp_path / "tokens.json"))
    mission = TokenMission(1, registry, skip_roundtrip=skip_roundtrip)
    mission.kidnap_watch = CarriedOffFromTheSecondStep()
    assert mission.step(along_wall((0.0, 0.0, 0.0))).command != (0.0, 0.0)
    crossing = along_wall((0.1, 0.0, 0.0))
    crossing.on_token, crossing.pixy_points = True, [(0.19, 0.0)]
    step = mission.step(crossing)
    assert step.events == [CARRIED_OFF] and step.command == (0.0, 0.0) and mission.phase == CARRIED_OFF
    for x in (0.2, 1.0, 0.05):
        step = mission.step(along_wall((x, 0.0, 0.0)))
        assert step.events == [] and step.command == (0.0, 0.0)
    assert len(registry) == 0


def test_num_tokens_must_be_positive():
    with pytest.raises(ValueError):
        TokenMission(0, TokenRegistry())


def test_parameter_file_matches_the_code_defaults():
    params = load_params(PARAM_FILE)
    assert set(params) == set(PARAM_SECTIONS)
    defaults = WallFollowingParams()
    for key, value in params["wall_following"].items():
        assert getattr(defaults, key) == pytest.approx(value)
    TokenMission(3, TokenRegistry(), params)     # every key is a real keyword
    import yaml
    with open(PARAM_FILE) as stream:
        everything = yaml.safe_load(stream)
    assert PixycamDetector(**everything["pixy"]).empty_limit == PixycamDetector().empty_limit
    RaspicamDetector(None, **everything["raspicam"])
    InProcessGoals(**everything["in_process_navigator"])
    assert everything["search_driver"] == "in_process"


def test_bad_parameter_files(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("wall_following: 3\n")
    with pytest.raises(ValueError) as error:
        load_params(str(path))
    assert "wall_following" in str(error.value) and str(path) in str(error.value)
    path.write_text("[1, 2]\n")
    with pytest.raises(ValueError):
        load_params(str(path))
    with pytest.raises(ValueError):
        load_params(str(tmp_path / "missing.yaml"))
