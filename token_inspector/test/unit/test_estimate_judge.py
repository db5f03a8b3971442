"""EstimateJudge: amcl estimates paired with their scans in either order, then gated or checked."""
import math

import numpy as np

from token_detector.pose_history import PoseHistory
from token_detector.wall_following import WallFollowingParams
from token_inspector.estimate_judge import EstimateJudge, Scan
from token_inspector.localizer import LocalizationGate, LostCheck, WallLocalizer, estimate_from_covariance
from grid_navigation.scan_agreement import ScanAgreement

RESOLUTION = 0.05
SURE = [0.001 if i in (0, 7, 35) else 0.0 for i in range(36)]


def box():
    """A 3 m x 1 m box (walls one cell thick), origin (-1, -0.5): its walls' faces are at
    x = -0.95 and 1.95, y = -0.45 and 0.45."""
    data = np.zeros((20, 60), dtype=bool)
    data[0, :] = data[-1, :] = data[:, 0] = data[:, -1] = True
    return ScanAgreement(data, RESOLUTION, (-1.0, -0.5, 0.0), tolerance=0.05)


def scan_from(stamp, x, y, count=72):
    """The exact scan from (x, y) at heading 0, LiDAR at the base's centre."""
    angles = np.linspace(-math.pi, math.pi, count, endpoint=False)
    ranges = []
    for a in angles:
        c, s = math.cos(a), math.sin(a)
        hits = [(w - y) / s for w in (-0.45, 0.45) if abs(s) > 1e-9 and (w - y) / s > 0]
        hits += [(w - x) / c for w in (-0.95, 1.95) if abs(c) > 1e-9 and (w - x) / c > 0]
        ranges.append(min(hits))
    return Scan(stamp, "base_scan", ranges, float(angles[0]), 2.0 * math.pi / count, 0.12, 3.5)


def estimate(stamp, x, y):
    return estimate_from_covariance(stamp, (x, y, 0.0), SURE)


def judge(min_agreement=0.9, lost_window=3, mounted=True):
    # The seed's gate: sure after min_time, no confirming stretch.
    gate = LocalizationGate(min_time=1.0, min_agreement=min_agreement, confirm_distance=0.0,
                            confirm_path=0.0, confirm_turn=0.0)
    result = EstimateJudge(WallLocalizer(gate, WallFollowingParams()), LostCheck(0.85, lost_window),
                           lambda frame: (0.0, 0.0, 0.0) if mounted else None)
    result.scan_agreement = box()
    result.start(0.0)
    return result


def test_an_estimate_before_its_scan_is_judged_when_the_scan_comes():
    j = judge()
    assert j.on_estimate(estimate(2.0, 0.3, 0.1)) is None
    assert j.localizer.gate.localized is None           # waiting for the scan of t = 2.0
    j.on_scan(scan_from(1.8, 0.3, 0.1))                  # not its scan
    assert j.localizer.gate.localized is None
    j.on_scan(scan_from(2.0, 0.3, 0.1))
    assert j.localizer.gate.localized.stamp == 2.0


def test_an_estimate_after_its_scan_finds_it_among_the_kept_ones():
    j = judge()
    for stamp in (1.6, 1.8, 2.0, 2.2):
        j.on_scan(scan_from(stamp, 0.3, 0.1))
    j.on_estimate(estimate(1.8, 0.3, 0.1))
    assert j.localizer.gate.localized.stamp == 1.8


def test_a_sure_estimate_off_the_scan_does_not_pass_and_says_why():
    j = judge()
    j.on_scan(scan_from(2.0, 0.3, 0.1))
    why = j.on_estimate(estimate(2.0, 0.9, -0.2))        # the scan was taken elsewhere
    assert j.localizer.gate.localized is None
    assert "% of its scan meets the map's walls" in why


def test_without_a_mount_nothing_can_be_checked_and_nothing_passes():
    j = judge(mounted=False)
    j.on_scan(scan_from(2.0, 0.3, 0.1))
    why = j.on_estimate(estimate(2.0, 0.3, 0.1))
    assert j.localizer.gate.localized is None and "cannot be checked" in why


def test_without_scan_checks_estimates_are_gated_at_once():
    j = judge(min_agreement=0.0, lost_window=0)
    j.on_estimate(estimate(2.0, 0.3, 0.1))              # no scan ever came
    assert j.localizer.gate.localized.stamp == 2.0


def test_once_localized_scans_that_stop_fitting_mean_lost_until_the_next_start():
    j = judge(lost_window=3)
    j.on_scan(scan_from(2.0, 0.3, 0.1))
    j.on_estimate(estimate(2.0, 0.3, 0.1))
    for stamp in (2.2, 2.4):
        j.on_scan(scan_from(stamp, 0.3, 0.1))
        j.on_estimate(estimate(stamp, 0.9, -0.2))
    assert not j.lost                                    # two of a window of three
    j.on_scan(scan_from(2.6, 0.3, 0.1))
    j.on_estimate(estimate(2.6, 0.9, -0.2))
    assert j.lost
    j.start(3.0)
    assert not j.lost and j.localizer.gate.localized is None


def test_the_agreement_of_a_moment_is_the_nearest_scans_seen_from_the_pose_of_its_time():
    j = judge()
    poses = PoseHistory()
    assert j.agreement_at(poses, 2.0) is None            # no scan yet
    j.on_scan(scan_from(2.0, 0.3, 0.1))
    assert j.agreement_at(poses, 2.05) is None           # no pose yet
    poses.add(1.9, (0.2, 0.1, 0.0))
    poses.add(2.1, (0.4, 0.1, 0.0))                     # at 2.0, interpolated: where the scan was taken
    assert j.agreement_at(poses, 2.05) == 1.0
    assert j.agreement_at(poses, 2.6) is None           # the nearest scan is too far from that moment
    kidnapped = PoseHistory()
    kidnapped.add(2.0, (1.0, -0.2, 0.0))
    assert j.agreement_at(kidnapped, 2.0) < 0.5
