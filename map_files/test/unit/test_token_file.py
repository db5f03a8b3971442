"""The token file: the real lab's files read, malformed ones refused with one clear error."""
import os

import pytest

from map_files.token_file import TokenFileError, read_tokens


def test_read_real_lab_token_files():
    lab_maps = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "maps", "lab")
    files = [os.path.join(root, name) for root, _, names in os.walk(lab_maps)
             for name in names if name == "token_positions.json"]
    assert len(files) == 2
    for path in files:
        assert read_tokens(path)


@pytest.mark.parametrize("text, problem", [
    ("", "not valid JSON"),
    ("{\"name\": 0}", "expected a JSON list"),
    ("[1]", "token 0 is not an object"),
    ("[{\"map_position\": {\"x\": 1, \"y\": 2}}]", "has no 'name'"),
    ("[{\"name\": \"a\", \"map_position\": {\"x\": 1, \"y\": 2}}]", "integer tag"),
    ("[{\"name\": 0, \"map_position\": {\"x\": 1}}]", "needs x and y"),
    ("[{\"name\": 0, \"map_position\": {\"x\": \"1\", \"y\": 2}}]", "x must be a finite number"),
    ("[{\"name\": 0, \"found\": 1, \"map_position\": {\"x\": 1, \"y\": 2}}]", "true or false"),
    ("[{\"name\": 0, \"map_position\": {\"x\": 1, \"y\": 2}},"
     " {\"name\": 0, \"map_position\": {\"x\": 3, \"y\": 2}}]", "duplicate token names"),
])
def test_malformed_token_files_give_one_clear_error(tmp_path, text, problem):
    path = tmp_path / "bad.json"
    path.write_text(text)
    with pytest.raises(TokenFileError) as error:
        read_tokens(str(path))
    assert str(path) in str(error.value) and problem in str(error.value)


def test_missing_token_file(tmp_path):
    with pytest.raises(TokenFileError) as error:
        read_tokens(str(tmp_path / "none.json"))
    assert "cannot read" in str(error.value)
