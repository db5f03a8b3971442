"""Head-on in a corridor one robot wide: one robot of the two gives way, to a refuge off the other's plan."""
import numpy as np

from token_inspector.give_way import DRIVE, GO_ON, STAND, GiveWay, Mate, near_path, refuge, yields_to

RESOLUTION = 0.05


def line(x0, x1, y=0.15):
    return np.array([[x, y] for x in np.linspace(x0, x1, int(abs(x1 - x0) / 0.05) + 1)])


def corridor_with_pocket():
    """Free cells of a corridor 4 m long (y 0.1 to 0.2) with a pocket up to y 1.0 at x 2.5 to 2.8."""
    free = np.zeros((24, 80), dtype=bool)
    free[2:4, :] = True
    free[2:20, 50:56] = True
    return free


def test_near_path_measures_to_the_segments():
    path = [[0.0, 0.0], [2.0, 0.0]]
    assert near_path((1.0, 0.25), path, 0.3) and not near_path((1.0, 0.35), path, 0.3)
    assert not near_path((2.4, 0.0), path, 0.3) and not near_path((1.0, 0.0), [], 0.3)


def test_head_on_the_later_name_gives_way_and_the_other_drives_on():
    tb3_0 = Mate("tb3_0", (1.2, 0.15), line(1.2, 3.8))
    tb3_1 = Mate("tb3_1", (2.0, 0.15), line(2.0, 0.2))
    assert yields_to("tb3_1", tb3_1.position, tb3_1.plan, [tb3_0], 1.0, 0.3, 2.0, 0.25) is tb3_0
    assert yields_to("tb3_0", tb3_0.position, tb3_0.plan, [tb3_1], 1.0, 0.3, 2.0, 0.25) is None


def test_a_robot_standing_in_the_way_gives_way_whatever_its_name():
    driving = Mate("tb3_1", (1.2, 0.15), line(1.2, 3.8))
    standing = Mate("tb3_0", (2.0, 0.15), [])
    assert yields_to("tb3_0", standing.position, standing.plan, [driving], 1.0, 0.3, 2.0, 0.25) is driving
    assert yields_to("tb3_1", driving.position, driving.plan, [standing], 1.0, 0.3, 2.0, 0.25) is None


def test_a_robot_driving_ahead_the_same_way_is_followed_not_given_way_by():
    behind = Mate("tb3_0", (1.2, 0.15), line(1.2, 3.8))
    ahead = Mate("tb3_1", (1.8, 0.15), line(1.8, 3.5))
    turning_back = Mate("tb3_1", (1.8, 0.15), line(1.8, 0.2))
    assert yields_to("tb3_1", ahead.position, ahead.plan, [behind], 1.0, 0.3, 2.0, 0.25) is None
    assert yields_to("tb3_0", behind.position, behind.plan, [ahead], 1.0, 0.3, 2.0, 0.25) is None
    # Its plan back the other way: a head-on meeting, the later name gives way.
    assert yields_to("tb3_1", turning_back.position, turning_back.plan, [behind], 1.0, 0.3, 2.0, 0.25) is behind


def test_a_robot_does_not_give_way_to_a_mate_that_gives_way_to_it():
    # tb3_0 drives to its refuge past tb3_1, head-on: by the plans alone tb3_1, the later name, gives way.
    to_refuge = Mate("tb3_0", (1.6, 0.15), line(1.6, 2.6), giving_way=("tb3_1", 5.0))
    assert yields_to("tb3_1", (2.0, 0.15), line(2.0, 0.2), [to_refuge], 1.0, 0.3, 2.0, 0.25) is None
    to_another = Mate("tb3_0", (1.6, 0.15), line(1.6, 2.6), giving_way=("tb3_2", 5.0))
    assert yields_to("tb3_1", (2.0, 0.15), line(2.0, 0.2), [to_another], 1.0, 0.3, 2.0, 0.25) is to_another


def test_of_two_giving_way_to_each_other_the_later_to_begin_drives_on_at_one_time_the_earlier_name():
    def giving_way(me, since, mate):
        rule = GiveWay(me, meet_distance=1.0, clearance=0.3, horizon=2.0, max_wait=30.0)
        assert rule.step(since, (2.0, 0.15), line(2.0, 0.2), [mate], lambda mate: (2.65, 0.8)) == DRIVE
        return rule
    earlier = Mate("tb3_0", (1.2, 0.15), line(1.2, 3.8), giving_way=("tb3_1", 4.0))
    rule = giving_way("tb3_1", 5.0, Mate("tb3_0", (1.2, 0.15), line(1.2, 3.8)))
    assert rule.step(5.5, (2.1, 0.3), [], [earlier], None) == GO_ON and rule.mate is None
    assert rule.ended == "tb3_0 gives way to this robot"
    later = Mate("tb3_0", (1.2, 0.15), line(1.2, 3.8), giving_way=("tb3_1", 6.0))
    rule = giving_way("tb3_1", 5.0, Mate("tb3_0", (1.2, 0.15), line(1.2, 3.8)))
    assert rule.step(6.5, (2.1, 0.3), [], [later], None) == DRIVE and rule.mate == "tb3_0"
    # At one time: tb3_1, the later name, goes on giving way; tb3_0 drives on.
    at_once = Mate("tb3_0", (1.2, 0.15), line(1.2, 3.8), giving_way=("tb3_1", 5.0))
    rule = giving_way("tb3_1", 5.0, Mate("tb3_0", (1.2, 0.15), line(1.2, 3.8)))
    assert rule.step(5.5, (2.1, 0.3), [], [at_once], None) == DRIVE
    rule = GiveWay("tb3_0", meet_distance=1.0, clearance=0.3, horizon=2.0, max_wait=30.0)
    rule.mate, rule.since, rule.refuge = "tb3_1", 5.0, (0.5, 0.8)
    assert rule.step(5.5, (1.2, 0.15), [], [Mate("tb3_1", (2.0, 0.15), line(2.0, 0.2), ("tb3_0", 5.0))],
                     None) == GO_ON


def test_robots_apart_or_out_of_each_others_way_drive_on():
    far = Mate("tb3_0", (0.2, 0.15), line(0.2, 3.8))
    assert yields_to("tb3_1", (2.0, 0.15), line(2.0, 0.2), [far], 1.0, 0.3, 2.0, 0.25) is None
    beside = Mate("tb3_0", (2.0, 0.9), line(2.0, 0.9, y=0.9))
    assert yields_to("tb3_1", (2.0, 0.15), line(2.0, 0.2), [beside], 1.0, 0.3, 2.0, 0.25) is None


def test_the_refuge_is_the_pocket_off_the_others_way_not_behind_it():
    free = corridor_with_pocket()
    mate = Mate("tb3_0", (1.2, 0.15), line(1.2, 3.8))
    x, y = refuge(free, RESOLUTION, (0.0, 0.0), (2.0, 0.15), mate, 0.3)
    assert 2.5 <= x <= 2.8 and y >= 0.45
    # Behind the other robot there is room, but not without passing it; ahead its plan fills the corridor.
    no_pocket = free.copy()
    no_pocket[4:, :] = False
    assert refuge(no_pocket, RESOLUTION, (0.0, 0.0), (2.0, 0.15), mate, 0.3) is None


def test_giving_way_lasts_until_the_other_has_passed_or_the_wait_is_over():
    free = corridor_with_pocket()
    rule = GiveWay("tb3_1", meet_distance=1.0, clearance=0.3, horizon=2.0, max_wait=30.0)

    def find(mate):
        return refuge(free, RESOLUTION, (0.0, 0.0), (2.0, 0.15), mate, 0.3)
    coming = Mate("tb3_0", (1.2, 0.15), line(1.2, 3.8))
    assert rule.step(0.0, (2.0, 0.15), line(2.0, 0.2), [coming], find) == DRIVE and rule.mate == "tb3_0"
    assert rule.step(5.0, (2.65, 0.8), [], [Mate("tb3_0", (2.6, 0.15), line(2.6, 3.8))], find) == DRIVE
    arrived = Mate("tb3_0", (3.0, 0.15), [])     # near, but standing: its plan is over
    assert rule.step(9.0, (2.65, 0.8), [], [arrived], find) == GO_ON and rule.mate is None
    assert rule.step(9.5, (2.0, 0.15), line(2.0, 0.2), [coming], find) == DRIVE
    gone = Mate("tb3_0", (3.8, 0.15), line(3.8, 5.0))
    assert rule.step(9.6, (2.65, 0.8), [], [gone], find) == GO_ON
    assert rule.step(10.0, (2.0, 0.15), line(2.0, 0.2), [coming], lambda mate: None) == STAND
    assert rule.step(39.9, (2.0, 0.15), line(2.0, 0.2), [coming], lambda mate: None) == STAND
    assert rule.step(40.0, (2.0, 0.15), line(2.0, 0.2), [coming], lambda mate: None) == GO_ON


def test_a_refuge_is_found_when_the_two_robots_stand_nearer_than_the_clearance():
    free = corridor_with_pocket()
    mate = Mate("tb3_0", (1.85, 0.15), line(1.85, 3.8))
    x, y = refuge(free, RESOLUTION, (0.0, 0.0), (2.05, 0.15), mate, 0.3)
    assert 2.5 <= x <= 2.8 and y >= 0.45


def test_two_robots_touching_without_plans_the_later_name_backs_off_out_of_touch():
    free = corridor_with_pocket()
    free[4:, :] = False     # no pocket: the one way off is back along the corridor
    tb3_0, tb3_1 = Mate("tb3_0", (1.8, 0.15), []), Mate("tb3_1", (2.0, 0.15), [])
    assert yields_to("tb3_1", tb3_1.position, tb3_1.plan, [tb3_0], 1.0, 0.3, 2.0, 0.25) is tb3_0
    assert yields_to("tb3_0", tb3_0.position, tb3_0.plan, [tb3_1], 1.0, 0.3, 2.0, 0.25) is None
    # Out of touch, neither in the other's way: both drive on.
    assert yields_to("tb3_1", (2.1, 0.15), [], [tb3_0], 1.0, 0.3, 2.0, 0.25) is None

    rule = GiveWay("tb3_1", meet_distance=1.0, clearance=0.3, horizon=2.0, max_wait=30.0, touch_distance=0.25)

    def find(mate):
        return refuge(free, RESOLUTION, (0.0, 0.0), (2.0, 0.15), mate, 0.3)
    assert rule.step(0.0, tb3_1.position, [], [tb3_0], find) == DRIVE
    x, y = rule.refuge
    assert 2.1 <= x <= 2.25, "backs off away from tb3_0, out of its clearance and no farther"
    assert rule.step(1.0, (2.05, 0.15), [], [tb3_0], find) == DRIVE, "still in touch: it goes on backing off"
    assert rule.step(2.0, (x, y), [], [tb3_0], find) == GO_ON
