"""PixycamDetector on labyrinth_sim's Pixy model: the driver's empty messages, the block geometry."""
import numpy as np
import pytest

from labyrinth_sim.pixy import PixyBlock, PixyModel
from labyrinth_sim.world import Token as WorldToken
from token_detector.pixy_detector import PixycamDetector, block_offset


def test_default_limit_holds_through_the_driver_empty_messages():
    # The simulator's Pixy: empties at 1/3, the robot parked on a token.
    model, rng = PixyModel(), np.random.RandomState(3)
    token = [WorldToken(0, 0.09, 0.0)]
    pixy = PixycamDetector()
    states = [pixy.update(model.read((0.0, 0.0, 0.0), token, rng)) for _ in range(250)]
    assert sum(states[5:]) / float(len(states[5:])) > 0.98


def test_block_offset_inverts_the_pixy_geometry():
    model = PixyModel()
    for x, y in [(0.09, 0.0), (0.1, 0.02), (0.075, -0.03)]:
        u, v = model.to_image((0.0, 0.0, 0.0), np.array([[x, y]]))[0]
        block = PixyBlock(1, u, v, 1, 1, 0.0)
        assert block_offset(block) == pytest.approx((x, y), abs=1e-9)
    image_centre = PixyBlock(1, 160, 100, 40, 30, 0.0)
    assert block_offset(image_centre) == pytest.approx((0.09, 0.0))
