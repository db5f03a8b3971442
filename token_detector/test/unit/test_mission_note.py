from map_files.token_file import Token, read_tokens, write_tokens
from token_detector.mission_note import NOTE_FILE, MissionNote
from token_detector.token_registry import TokenRegistry


def test_a_detector_of_the_same_roscore_takes_over_one_of_another_does_not(tmp_path):
    folder = str(tmp_path)
    assert MissionNote(folder, "run-1").previous() is None, "no note: a mission of its own"
    MissionNote(folder, "run-1").write(False)
    assert MissionNote(folder, "run-1").previous() is False, "mapping when the detector died"
    MissionNote(folder, "run-1").write(True)
    assert MissionNote(folder, "run-1").previous() is True
    assert MissionNote(folder, "run-2").previous() is None, "a new roscore: a new mission"
    assert MissionNote(folder, None).previous() is None, "no run_id: never taken over"
    (tmp_path / NOTE_FILE).write_text("{not json")
    assert MissionNote(folder, "run-1").previous() is None


def test_a_mission_ended_for_good_is_not_taken_over(tmp_path):
    note = MissionNote(str(tmp_path), "run-1")
    note.write(True)
    note.end()
    assert MissionNote(str(tmp_path), "run-1").previous() is None
    note.end()   # twice, or with no note: nothing to remove


def test_a_registry_taken_over_numbers_on_and_knows_its_tokens(tmp_path):
    path = str(tmp_path / "token_positions.json")
    write_tokens(path, [Token(0, 1.0, 1.0, 0.0, False), Token(1, 2.0, 1.0, 0.5, False)])
    registry = TokenRegistry(path)
    registry.take_over()
    assert len(registry) == 2
    assert registry.register(2.02, 1.0, 0.0) is None, "a token taken over is not registered twice"
    token = registry.register(3.0, 1.0, 0.0)
    assert token.name == 2 and [t.name for t in read_tokens(path)] == [0, 1, 2]
