import math

import numpy as np

from grid_navigation.scan import scan_points


def test_invalid_beams_are_dropped():
    ranges = [1.0, 0.0, float("inf"), float("nan"), 0.05, 4.0, 2.0, -1.0]
    points = scan_points(ranges, 0.0, math.pi / 2, 0.12, 3.5, sensor_pose=(-0.032, 0.0, 0.0))
    assert points.shape == (2, 2)
    np.testing.assert_allclose(points[0], [1.0 - 0.032, 0.0], atol=1e-9)
    np.testing.assert_allclose(points[1], [-2.032, 0.0], atol=1e-9)   # beam 6 at 3 pi
