"""What a restarted token_detector takes over from the one before it in the same mission.

Beside its token file the detector keeps a note, ``.token_detector.json``: the
roscore's ``/run_id`` and whether the mapping round trip is done. A detector
started under the same roscore (respawned after a crash, or restarted by
hand) takes over the tokens registered so far and, once the round trip was
done, searches at once: nothing found is lost or registered twice. Under a
new roscore it starts a mission of its own, as before, and so it does after
a detector that ended its mission for good (the robot carried off: the tokens
lie on a map that is lost, ``end``).
"""
import json
import os

from map_files.atomic_file import write_atomically

NOTE_FILE = ".token_detector.json"


class MissionNote(object):
    """The note in folder of the mission run under the roscore run_id (None: unknown, never taken over)."""

    def __init__(self, folder, run_id):
        self.path = os.path.join(folder, NOTE_FILE)
        self.run_id = run_id

    def previous(self):
        """Whether this mission's round trip is done, from an earlier detector's note; None without one."""
        try:
            with open(self.path) as stream:
                note = json.load(stream)
        except (IOError, OSError, ValueError):
            return None
        if self.run_id is None or not isinstance(note, dict) or note.get("run_id") != self.run_id:
            return None
        return bool(note.get("roundtrip_done"))

    def write(self, roundtrip_done):
        write_atomically(self.path, (json.dumps({"run_id": self.run_id, "roundtrip_done": bool(roundtrip_done)})
                                     + "\n").encode("utf-8"))

    def end(self):
        """No later detector takes this mission over: the note goes (the token file stays)."""
        try:
            os.remove(self.path)
        except FileNotFoundError:
            pass
