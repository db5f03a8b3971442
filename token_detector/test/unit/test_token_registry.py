"""Token registry: numbering, duplicate tolerance, the file it keeps written."""

import json
import os

import pytest

from map_files import atomic_file
from map_files.token_file import Token, read_tokens, write_tokens
from token_detector.token_registry import TokenRegistry, any_registered_token_within_distance


def token(name, x, y):
    return Token(name, x, y, 0.0, False)


def test_within_distance_uses_the_euclidean_distance_and_a_strict_threshold():
    tokens = [token(0, 0.0, 0.0), token(1, 3.0, 0.0)]
    assert any_registered_token_within_distance((0.1, 0.1), tokens)          # 0.14 m
    assert not any_registered_token_within_distance((0.15, 0.15), tokens)    # 0.21 m
    assert not any_registered_token_within_distance((0.0, -0.2), tokens)     # exactly 0.20 m
    assert any_registered_token_within_distance((0.0, -0.2), tokens, threshold=0.25)
    assert not any_registered_token_within_distance((0.0, 0.0), [])


def test_registry_numbers_tokens_drops_duplicates_and_writes_the_file(tmp_path):
    path = str(tmp_path / "token_positions.json")
    registry = TokenRegistry(path)
    first = registry.register(1.0, -2.7, 0.05)
    assert first.name == 0
    assert registry.register(1.1, -2.65, 0.3) is None    # 11 cm away: the same token
    assert registry.register(2.0, 0.0, 1.0).name == 1
    with open(path) as stream:
        data = json.load(stream)
    assert data == [
        {"name": 0, "found": False, "map_position": {"x": 1.0, "y": -2.7, "angle": 0.05}},
        {"name": 1, "found": False, "map_position": {"x": 2.0, "y": 0.0, "angle": 1.0}}]
    assert read_tokens(path) == registry.tokens


def test_a_crash_mid_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    path = str(tmp_path / "tokens.json")
    write_tokens(path, [token(0, 1.0, 2.0)])
    with open(path) as stream:
        before = stream.read()

    def crash(*args, **kwargs):
        raise OSError("disk gone")

    monkeypatch.setattr(atomic_file.os, "fsync", crash)
    registry = TokenRegistry(path)
    registry.tokens = read_tokens(path)
    with pytest.raises(OSError):
        registry.register(5.0, 5.0, 0.0)
    with open(path) as stream:
        assert stream.read() == before
    assert os.listdir(str(tmp_path)) == ["tokens.json"]
    assert len(registry) == 1        # not in the file, so not registered
