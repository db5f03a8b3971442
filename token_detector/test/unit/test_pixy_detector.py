"""PixycamDetector debouncing on hand-made blocks."""
from collections import namedtuple

import pytest

from token_detector.pixy_detector import PixycamDetector


Block = namedtuple("Block", "signature x y width height angle")


RED = Block(1, 160, 100, 40, 30, 0.0)


def test_on_token_survives_fewer_than_the_limit_of_empty_messages():
    pixy = PixycamDetector(empty_limit=3)
    assert not pixy.on_token                     # nothing seen yet
    assert pixy.update([RED])
    assert pixy.update([]) and pixy.update([])   # two empties: still on it
    assert not pixy.update([])                   # the third ends it
    assert pixy.update([RED])


def test_last_block_is_the_largest_matching_one_of_this_message():
    pixy = PixycamDetector(signature=1)
    big = Block(1, 10, 10, 50, 50, 0.0)
    other_colour = Block(2, 20, 20, 90, 90, 0.0)
    pixy.update([RED, big, other_colour])
    assert pixy.last_block == big
    pixy.update([])
    assert pixy.last_block is None
    assert not PixycamDetector().update([other_colour])


def test_empty_limit_must_be_positive():
    with pytest.raises(ValueError):
        PixycamDetector(empty_limit=0)
