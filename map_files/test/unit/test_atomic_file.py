import os

import pytest

from map_files import atomic_file
from map_files.atomic_file import write_atomically


def test_writes_and_replaces(tmp_path):
    path = str(tmp_path / "out.txt")
    write_atomically(path, b"first")
    write_atomically(path, b"second")
    with open(path, "rb") as stream:
        assert stream.read() == b"second"
    assert os.listdir(str(tmp_path)) == ["out.txt"]


def test_a_crash_before_the_rename_keeps_the_old_file(tmp_path, monkeypatch):
    path = str(tmp_path / "out.txt")
    write_atomically(path, b"old")

    def crash(*args):
        raise OSError("disk gone")

    monkeypatch.setattr(atomic_file.os, "replace", crash)
    with pytest.raises(OSError):
        write_atomically(path, b"new")
    with open(path, "rb") as stream:
        assert stream.read() == b"old"
    assert os.listdir(str(tmp_path)) == ["out.txt"]


# A writer that rewrites the token file as fast as it can, each time with one token more, as the
# detector and the scheduler do; it says "ready" once the file exists.
WRITER = """
import sys
from map_files.token_file import Token, write_tokens
path, count = sys.argv[1], 0
while True:
    count += 1
    write_tokens(path, [Token(n, 0.1 * n, 0.2 * n, 0.0, n % 2 == 0) for n in range(count)])
    if count == 1:
        print("ready", flush=True)
"""


def test_a_writer_killed_at_any_moment_leaves_a_whole_token_file(tmp_path):
    import random
    import signal
    import subprocess
    import sys
    import time

    from map_files.token_file import read_tokens

    path = str(tmp_path / "token_positions.json")
    rng = random.Random(0)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    longest = 0
    for _ in range(25):
        writer = subprocess.Popen([sys.executable, "-c", WRITER, path], stdout=subprocess.PIPE, env=env)
        assert writer.stdout.readline() == b"ready\n"
        time.sleep(rng.uniform(0.0, 0.05))
        writer.send_signal(signal.SIGKILL)
        writer.wait()
        tokens = read_tokens(path)     # raises on a torn or empty file
        assert [t.name for t in tokens] == list(range(len(tokens))) and tokens
        assert all(t.found == (t.name % 2 == 0) for t in tokens)
        longest = max(longest, len(tokens))
    assert longest > 1, "the writer never got past its first file: the kills tested nothing"
