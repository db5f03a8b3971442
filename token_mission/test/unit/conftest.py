"""Shared fixtures: the simulator's worlds and their maps (world frame = map frame), the cells a
wall mostly covers occupied."""
import os

import pytest

from labyrinth_sim.world_loaders import load_world
from labyrinth_sim.world_map import world_occupancy_map

WORLDS = os.path.join(os.path.dirname(__file__), "..", "..", "..", "labyrinth_sim", "worlds")
RESOLUTION = 0.05


def load(name):
    world = load_world(os.path.join(WORLDS, name + ".yaml"))
    grid = world_occupancy_map(world, RESOLUTION, min_solid=0.5)
    return world, grid.data, grid.origin


@pytest.fixture(scope="session")
def small():
    return load("small")


@pytest.fixture(scope="session")
def lab():
    return load("lab")
