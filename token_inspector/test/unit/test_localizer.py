"""WallLocalizer's gate on hand-made amcl estimates."""
import math

import numpy as np
import pytest

from token_detector.percepts import Percepts, WallPoint
from token_detector.wall_following import WallFollowingParams
from token_inspector.localizer import (LocalizationGate, LostCheck, WallLocalizer,
                                       estimate_from_covariance)


def covariance(var_x, var_y, var_yaw):
    cov = [0.0] * 36
    cov[0], cov[7], cov[35] = var_x, var_y, var_yaw
    cov[14] = cov[21] = cov[28] = 1e5   # z, roll, pitch: huge, and they must not matter
    return cov


def estimate(stamp, var=0.001, x=1.0):
    return estimate_from_covariance(stamp, (x, 2.0, 0.5), covariance(var, var, var))


def seed_gate(**params):
    """The seed's gate: variances and time only."""
    return LocalizationGate(min_agreement=0.0, confirm_distance=0.0, confirm_turn=0.0, **params)


def straight_gate(**params):
    """The gate without the turn: these tests drive straight."""
    return LocalizationGate(min_time=0.0, min_agreement=0.9, confirm_turn=0.0, **params)


def test_covariance_diagonal_is_read_from_row_major_entries():
    e = estimate_from_covariance(4.0, (1.0, 2.0, 0.5), covariance(0.1, 0.2, 0.3))
    assert (e.var_x, e.var_y, e.var_yaw) == (0.1, 0.2, 0.3)
    assert (e.x, e.y, e.yaw, e.stamp) == (1.0, 2.0, 0.5, 4.0)


def test_covariance_of_wrong_size_is_rejected():
    with pytest.raises(ValueError):
        estimate_from_covariance(0.0, (0, 0, 0), [0.0] * 9)


def test_nothing_passes_before_start():
    gate = seed_gate()
    assert not gate.update(estimate(10.0))


def test_confident_estimate_waits_for_min_time():
    gate = seed_gate(min_time=3.0)
    gate.start(100.0)
    assert not gate.update(estimate(100.5))
    assert not gate.update(estimate(102.9))
    assert gate.update(estimate(103.0))
    assert gate.localized.stamp == 103.0


def test_estimates_from_before_the_start_never_count():
    gate = seed_gate(min_time=0.0)
    gate.start(100.0)
    assert not gate.update(estimate(99.0))
    assert not gate.update(estimate(100.0))


@pytest.mark.parametrize("variances", [(0.008, 0.001, 0.001), (0.001, 0.007, 0.001),
                                       (0.001, 0.001, 0.05)])
def test_each_variance_must_be_below_its_threshold(variances):
    gate = seed_gate(min_time=3.0, max_var_x=0.007, max_var_y=0.007, max_var_yaw=0.007)
    gate.start(0.0)
    e = estimate_from_covariance(10.0, (0, 0, 0), covariance(*variances))
    assert not gate.update(e)


def test_localized_stays_localized_and_restart_forgets():
    gate = seed_gate(min_time=1.0)
    gate.start(0.0)
    assert gate.update(estimate(2.0))
    assert gate.update(estimate(3.0, var=1.0))
    gate.start(5.0)
    assert gate.localized is None
    assert not gate.update(estimate(5.5))


def test_bad_parameters_are_rejected():
    with pytest.raises(ValueError):
        LocalizationGate(min_time=-1.0)
    with pytest.raises(ValueError):
        LocalizationGate(max_var_yaw=0.0)
    with pytest.raises(ValueError):
        LocalizationGate(min_agreement=1.5)
    with pytest.raises(ValueError):
        LocalizationGate(confirm_distance=-0.1)
    with pytest.raises(ValueError):
        LocalizationGate(max_misfit_time=-1.0)
    with pytest.raises(ValueError):
        LocalizationGate(relocalize_time=-1.0)


def test_estimate_must_come_the_confirm_distance_with_each_scan_fitting():
    gate = straight_gate(confirm_distance=1.0)
    gate.start(0.0)
    assert not gate.update(estimate(1.0, x=0.0), 0.97)
    assert not gate.update(estimate(2.0, x=0.4), 0.95)
    assert not gate.update(estimate(3.0, x=0.8), 0.95)
    assert gate.update(estimate(4.0, x=1.0), 0.92)
    assert gate.localized.x == 1.0


@pytest.mark.parametrize("x, agreement, restart", [
    (1.2, 0.72, 1.4),    # a scan off the map: the next good estimate starts anew
    (1.2, None, 1.4),    # a scan not checked counts as not fitting
    (2.0, 0.97, 2.0)])   # a jump: the cloud moved, so the stretch starts where it now is
def test_a_scan_off_the_map_or_a_jump_starts_the_confirming_stretch_anew(x, agreement, restart):
    gate = straight_gate(confirm_distance=1.0)
    gate.start(0.0)
    for stamp, xi in enumerate((0.0, 0.4, 0.8), start=1):
        gate.update(estimate(stamp, x=xi), 0.97)
    assert not gate.update(estimate(4.0, x=x), agreement)
    for stamp, xi in enumerate((restart, restart + 0.4, restart + 0.8), start=5):
        assert not gate.update(estimate(stamp, x=xi), 0.97)
    assert gate.update(estimate(8.0, x=restart + 1.0), 0.97)


def test_a_cloud_sure_where_no_scan_fits_is_stuck_after_the_misfit_time():
    gate = straight_gate(max_misfit_time=10.0)
    gate.start(0.0)
    gate.update(estimate(1.0), 0.7)
    gate.update(estimate(6.0, var=0.05), 0.6)    # unsure for a moment: the misfit goes on
    gate.update(estimate(10.9), 0.8)
    assert not gate.stuck
    gate.update(estimate(11.0), 0.8)
    assert gate.stuck
    gate.start(12.0)                              # spread again: a new cloud
    assert not gate.stuck


def test_a_look_alike_that_fits_now_and_then_is_stuck_a_mostly_fitting_cloud_is_not():
    look_alike, right = straight_gate(max_misfit_time=10.0), straight_gate(max_misfit_time=10.0)
    for gate in (look_alike, right):
        gate.start(0.0)
    for stamp in range(1, 12):
        look_alike.update(estimate(float(stamp)), 0.92 if stamp % 3 == 0 else 0.85)    # 3 of 11 fit
        right.update(estimate(float(stamp)), 0.85 if stamp % 3 == 0 else 0.97)         # 8 of 11 fit
    assert look_alike.stuck and not right.stuck


def test_the_misfit_time_counts_the_latest_scans_only():
    gate = straight_gate(max_misfit_time=10.0)
    gate.start(0.0)
    for stamp in range(1, 11):
        gate.update(estimate(float(stamp)), 0.97)
    for stamp in range(11, 16):
        gate.update(estimate(float(stamp)), 0.7)
    assert not gate.stuck               # 5 to 15 s: 6 of 11 fitted
    for stamp in range(16, 22):
        gate.update(estimate(float(stamp)), 0.7)
    assert gate.stuck                   # 11 to 21 s: none


def test_scans_not_measured_make_no_cloud_stuck():
    gate = straight_gate(max_misfit_time=10.0)
    gate.start(0.0)
    gate.update(estimate(1.0), 0.7)
    gate.update(estimate(11.0), None)
    assert not gate.stuck


def test_unsure_misfits_and_a_zero_misfit_time_never_make_a_cloud_stuck():
    unsure = straight_gate(max_misfit_time=10.0)
    never = straight_gate(max_misfit_time=0.0)
    for gate in (unsure, never):
        gate.start(0.0)
    for stamp in range(1, 30):
        unsure.update(estimate(stamp, var=0.05), 0.5)
        never.update(estimate(stamp), 0.5)
    assert not unsure.stuck and not never.stuck


def test_the_particles_are_spread_again_when_stuck_or_after_the_relocalize_time():
    stuck = straight_gate(max_misfit_time=10.0, relocalize_time=120.0)
    slow = straight_gate(max_misfit_time=10.0, relocalize_time=120.0)
    patient = straight_gate(max_misfit_time=0.0, relocalize_time=0.0)
    assert stuck.respread_reason(500.0) is None           # not started: nothing to give up
    for gate in (stuck, slow, patient):
        gate.start(100.0)
    stuck.update(estimate(101.0), 0.7)
    stuck.update(estimate(111.0), 0.7)
    assert "look-alike" in stuck.respread_reason(111.0)
    slow.update(estimate(150.0, var=0.05), 0.7)            # never sure, never fitting
    assert slow.respread_reason(220.0) is None
    assert "120 s" in slow.respread_reason(220.5)
    assert patient.respread_reason(1e6) is None


def test_a_localized_gate_never_asks_for_a_respread():
    gate = straight_gate(confirm_distance=0.0, confirm_path=0.0, relocalize_time=1.0)
    gate.start(0.0)
    assert gate.update(estimate(0.5), 0.95)
    assert gate.respread_reason(100.0) is None


def test_amcl_unsure_for_a_moment_ends_no_stretch():
    gate = straight_gate(confirm_distance=1.0, confirm_path=3.0)
    gate.start(0.0)
    for stamp, x in enumerate((0.0, 0.4, 0.8), start=1):
        assert not gate.update(estimate(stamp, x=x), 0.97)
    assert not gate.update(estimate(4.0, x=0.9, var=0.05), 0.97)   # a U-turn's yaw variance
    assert gate.update(estimate(5.0, x=1.0), 0.97)


def test_a_long_unsure_turn_counts_its_way_and_only_a_sure_estimate_passes():
    gate = straight_gate(confirm_distance=1.0, confirm_path=3.0)
    gate.start(0.0)
    assert not gate.update(estimate(1.0, x=0.0), 0.97)
    for stamp, x in enumerate((0.2, 0.4, 0.6, 0.8, 1.0, 1.2), start=2):
        assert not gate.update(estimate(stamp, x=x, var=0.05), 0.97)   # 1.2 m unsure, 0.2 m steps
    assert gate.update(estimate(8.0, x=1.3), 0.97)


def test_shuttling_counts_along_the_path_only():
    gate = straight_gate(confirm_distance=1.0, confirm_path=3.0)
    gate.start(0.0)
    for stamp, x in enumerate((0.0, 0.4, 0.8, 0.4, 0.0, 0.4, 0.8, 0.4), start=1):
        assert not gate.update(estimate(stamp, x=x), 0.97)   # 2.8 m along, never 1 m away
    assert gate.update(estimate(9.0, x=0.0), 0.97)
    assert gate.confirming.along == pytest.approx(3.2)


def test_jitter_in_place_makes_no_way():
    """A robot turning in a dead end: amcl's mean jitters 2 cm at every update and goes nowhere."""
    gate = straight_gate(confirm_distance=1.0, confirm_path=3.0)
    gate.start(0.0)
    for stamp in range(1, 400):
        jitter = 0.02 * math.cos(2.4 * stamp)
        assert not gate.update(estimate(float(stamp), x=1.0 + jitter), 0.97)
    assert gate.confirming.along == 0.0


def test_small_steps_add_up_to_the_way():
    """Estimates 4 cm apart along a wall: the way is measured between points 0.1 m apart."""
    gate = straight_gate(confirm_distance=10.0, confirm_path=3.0)
    gate.start(0.0)
    xs = [0.04 * i for i in range(76)]     # 3.0 m
    for stamp, x in enumerate(xs[:-4], start=1):
        assert not gate.update(estimate(float(stamp), x=x), 0.97)
    assert gate.update(estimate(100.0, x=3.04), 0.97)


def turning(stamp, x, yaw, y=2.0):
    return estimate_from_covariance(stamp, (x, y, yaw), covariance(0.001, 0.001, 0.001))


def test_a_straight_corridor_does_not_pass_without_a_turn():
    gate = LocalizationGate(min_time=0.0, min_agreement=0.9, confirm_distance=1.0, confirm_turn=1.5)
    gate.start(0.0)
    for stamp in range(1, 21):   # 2 m straight, yaw jittering by 0.05 rad
        assert not gate.update(turning(float(stamp), 0.1 * stamp, 0.05 * (-1) ** stamp), 0.97)
    # Round a corner: the heading turns by 1.6 rad over the next estimates.
    for i, stamp in enumerate(range(21, 29), start=1):
        passed = gate.update(turning(float(stamp), 2.0, 0.2 * i, y=2.0 + 0.05 * i), 0.97)
    assert passed and gate.confirming.turned == pytest.approx(1.6 + 0.05)


def test_the_turn_is_measured_across_the_wrap_at_pi():
    gate = LocalizationGate(min_time=0.0, min_agreement=0.9, confirm_distance=0.5, confirm_turn=1.5)
    gate.start(0.0)
    yaws = [3.0, -3.0, -2.6, -2.2, -1.8, -1.6]    # through +-pi: 1.68 rad of turn, not 4.6
    for stamp, yaw in enumerate(yaws, start=1):
        done = gate.update(turning(float(stamp), 0.2 * stamp, yaw), 0.97)
    assert done and gate.confirming.turned == pytest.approx(2.0 * math.pi - 4.6)


def test_lost_when_the_median_of_the_window_falls_below():
    check = LostCheck(min_agreement=0.85, window=10)
    shares = [0.99] * 10 + [0.6] * 4       # a few bad scans: the median holds
    assert not any(check.update(share) for share in shares)
    assert [check.update(0.6) for _ in range(2)] == [True, True]   # half the last 10 below, then more
    check.reset()
    assert not check.update(0.1)           # a fresh window needs 10 first


def test_misses_cut_short_by_what_the_map_lacks_do_not_mean_lost():
    check = LostCheck(min_agreement=0.85, window=10, min_unblocked=0.9)
    assert not any(check.update(0.8, 0.97) for _ in range(15))     # beside a wall the map lacks
    assert not check.update(0.8, 0.5)                               # misses across walls begin
    assert [check.update(0.8, 0.5) for _ in range(4)] == [False, False, False, True]   # half of 10
    assert check.describe() == ("median 80% of the beams on the map's walls over the last 10 estimates, "
                                "74% of those not cut short")
    unmeasured = LostCheck(window=3)
    assert [unmeasured.update(0.5) for _ in range(3)] == [False, False, True]


def test_unmeasured_scans_do_not_count_and_window_zero_never_loses():
    check = LostCheck(window=3)
    assert not any(check.update(share) for share in (None, 0.1, None, 0.1))
    assert check.update(0.1)
    never = LostCheck(window=0)
    assert not any(never.update(0.0) for _ in range(20))


def test_the_wall_localizer_slows_for_a_wall_end_ahead_as_phase_1_does():
    # Along a free left wall, but with a wall end 1 cm ahead of the footprint outside the front cone.
    percepts = Percepts(sectors={"front": 1.0, "front_left": 0.23, "left": 0.2},
                        left_wall=WallPoint(0.2, math.pi / 2), pose=(0.0, 0.0, 0.0), free_ahead=0.01)
    localizer = WallLocalizer(seed_gate(), WallFollowingParams())
    linear, _ = localizer.step(percepts)
    assert linear == pytest.approx(0.0, abs=1e-9)
    percepts.free_ahead = math.inf
    assert localizer.step(percepts)[0] > 0.1


def test_the_wall_localizer_turns_only_where_the_footprint_swings_clear():
    # A wall ahead: the wall behaviours turn right on the spot. A post by the left rear corner of
    # the body (3.2 cm behind the axle, it swings left as the robot turns right) is in that sweep.
    def facing_a_wall(obstacles):
        percepts = Percepts(sectors={"front": 0.12, "front_left": 0.2, "left": 0.2},
                            left_wall=WallPoint(0.2, math.pi / 2), pose=(0.0, 0.0, 0.0), free_ahead=0.0)
        percepts.obstacles = obstacles
        return percepts
    linear, angular = WallLocalizer(seed_gate(), WallFollowingParams()).step(facing_a_wall(np.zeros((0, 2))))
    assert linear == 0.0 and angular < 0.0
    linear, angular = WallLocalizer(seed_gate(), WallFollowingParams()).step(facing_a_wall(np.array([[-0.09, 0.09]])))
    assert angular == 0.0 and linear > 0.0   # room first: the guard's straight way out
