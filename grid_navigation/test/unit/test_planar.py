import math

import numpy as np
import pytest

from grid_navigation.planar import (compose, inverse, normalize_angle, quaternion_from_yaw, transform_points,
                                  yaw_from_quaternion)


@pytest.mark.parametrize('yaw', [-3.1, -1.0, 0.0, 0.5, 1.5707, 3.1])
def test_yaw_survives_a_round_trip_through_a_quaternion(yaw):
    assert yaw_from_quaternion(*quaternion_from_yaw(yaw)) == pytest.approx(yaw, abs=1e-12)


def test_yaw_of_a_tilted_quaternion_is_its_heading():
    # 90 deg about z, then a small roll: the heading stays 90 deg.
    roll = 0.1
    qx, qy, qz, qw = math.sin(roll / 2) * math.cos(math.pi / 4), math.sin(roll / 2) * math.sin(math.pi / 4), \
        math.cos(roll / 2) * math.sin(math.pi / 4), math.cos(roll / 2) * math.cos(math.pi / 4)
    assert yaw_from_quaternion(qx, qy, qz, qw) == pytest.approx(math.pi / 2, abs=1e-9)


def test_compose_moves_a_point_ahead_of_a_turned_frame():
    assert compose((1.0, 2.0, math.pi / 2), (1.0, 0.0, 0.0)) == pytest.approx((1.0, 3.0, math.pi / 2))


def test_compose_with_inverse_is_identity():
    a = (0.7, -1.2, 2.5)
    assert compose(a, inverse(a)) == pytest.approx((0.0, 0.0, 0.0), abs=1e-12)
    assert compose(inverse(a), a) == pytest.approx((0.0, 0.0, 0.0), abs=1e-12)


def test_transform_points_places_each_point_as_compose_does():
    frame = (0.4, -1.2, 2.1)
    points = np.array([[0.0, 0.0], [1.0, 0.5], [-0.3, 2.0]])
    placed = transform_points(frame, points)
    assert placed.shape == (3, 2)
    for point, (x, y) in zip(points, placed):
        assert (x, y) == pytest.approx(compose(frame, (point[0], point[1], 0.0))[:2])


def test_normalize_angle_wraps_into_minus_pi_pi():
    assert normalize_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    assert normalize_angle(-3 * math.pi / 2) == pytest.approx(math.pi / 2)
    assert normalize_angle(0.25) == pytest.approx(0.25)
