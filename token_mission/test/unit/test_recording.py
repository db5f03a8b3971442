"""What mission_recorder keeps of a run, message by message (token_mission.recording.Run)."""
from token_mission.recording import Run, robot_topic, team_progress, team_run_name


def test_poses_are_kept_once_a_period_and_the_first_is_the_start():
    run = Run()
    for t in (1.0, 1.1, 1.25, 1.3, 1.5):
        run.add_pose(t, (t, 0.0, 0.5), period=0.2)
    assert run.start == (1.0, 0.0, 0.5)
    assert [pose[0] for pose in run.trajectory] == [1.0, 1.25, 1.5]
    assert run.trajectory[1] == [1.25, 1.25, 0.0, 0.5] and run.end_time == 1.5


def test_a_phase_repeated_on_its_topic_is_no_change():
    run = Run()
    for t, topic, phase in ((1.0, "/a", "mapping"), (2.0, "/a", "mapping"), (3.0, "/b", "localizing"),
                            (4.0, "/a", "searching")):
        run.add_phase(topic, t, phase)
    assert run.phase_events() == [(1.0, "mapping"), (3.0, "localizing"), (4.0, "searching")]


def test_a_found_token_keeps_the_time_it_was_first_seen_and_moves_with_the_map():
    run = Run()
    run.set_found([(0, 1.0, 2.0)], now=10.0)
    run.set_found([(0, 1.02, 2.0), (1, 3.0, 1.0)], now=12.0)
    assert run.found_tokens == [{"name": 0, "x": 1.02, "y": 2.0, "t": 10.0},
                                {"name": 1, "x": 3.0, "y": 1.0, "t": 12.0}]


def test_a_visited_token_keeps_the_time_of_its_visit_in_the_tour():
    # The inspector republishes its whole tour at every goal: a visit is timed by its first message.
    run = Run()
    run.set_tour([(3, 1.0, 2.0)], now=40.0)
    run.set_tour([(3, 1.0, 2.0), (1, 0.5, 0.5)], now=75.0)
    run.set_tour([(3, 1.0, 2.0), (1, 0.5, 0.5)], now=90.0)
    assert run.tour == [{"name": 3, "x": 1.0, "y": 2.0, "t": 40.0}, {"name": 1, "x": 0.5, "y": 0.5, "t": 75.0}]


def test_progress_counts_found_tokens_in_phase_1_and_visited_ones_in_phase_2():
    run = Run(true_tokens=[{"name": n, "x": 0.0, "y": 0.0} for n in range(3)])
    assert run.progress(touring=False) == ("waiting", "found", 0, 3)
    run.add_phase("/inspector/phase", 5.0, "touring")
    run.set_found([(0, 1.0, 2.0)], now=1.0)
    run.set_tour([(2, 0.0, 0.0)], now=6.0)
    assert run.progress(touring=False) == ("touring", "found", 1, 3)
    assert run.progress(touring=True) == ("touring", "visited", 1, 3)


def test_a_teams_progress_names_each_robots_phase_and_counts_a_token_once():
    tb3_0 = Run(phases={"/inspector/phase": [[0.0, "touring"]]}, true_tokens=[{"name": n} for n in range(3)],
                tour=[{"name": 2, "x": 0.0, "y": 0.0, "t": 3.0}, {"name": 0, "x": 1.0, "y": 0.0, "t": 5.0}])
    tb3_1 = Run(phases={"/inspector/phase": [[0.0, "localizing"]]}, true_tokens=[{"name": n} for n in range(3)],
                tour=[{"name": 2, "x": 0.0, "y": 0.0, "t": 4.0}])
    assert team_progress({"tb3_1": tb3_1, "tb3_0": tb3_0}, True) == (
        "tb3_0 touring 2, tb3_1 localizing 1", "visited", 2, 3)
    assert team_progress({"": tb3_0}, True) == tb3_0.progress(True)


def test_a_team_robots_runs_and_topics_carry_its_name():
    assert team_run_name("phase2", "tb3_1") == "phase2/tb3_1" and team_run_name("phase2", "") == "phase2"
    assert robot_topic("tb3_1", "/inspector/phase") == "/tb3_1/inspector/phase"
    assert robot_topic("", "/inspector/phase") == "/inspector/phase"
