"""ProgressWatch: a drive whose way left does not shrink is stalled after its time."""

from token_detector.progress import ProgressWatch


def test_shuttling_stalls_and_getting_nearer_along_the_way_does_not():
    watch = ProgressWatch(time=30.0, distance=0.5)
    assert not watch.stalled(1e6)       # nothing seen yet
    for step in range(300):             # 0.9 m back and forth for 30 s, 2 m from the goal
        watch.update(2.0 + 0.9 * (step % 2), 0.1 * step)
    assert not watch.stalled(29.9) and watch.stalled(30.0)
    watch.update(1.4, 30.0)             # 0.6 m nearer than the best so far
    assert not watch.stalled(59.9) and watch.stalled(60.0)
    watch.reset()
    assert not watch.stalled(100.0)
