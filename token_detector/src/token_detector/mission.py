"""Phase 1 as a plain state machine: map on the first round trip, then search.

``TokenMission.step(percepts)`` returns the command and what happened, so
the node only has to publish, print and save:

- MAPPING: the mapping behaviours until the RoundtripMonitor reports the
  round trip; then the ``ROUNDTRIP_COMPLETE`` event (the node prints
  ROUNDTRIP_MESSAGE and saves the map) and the switch to SEARCHING.
- SEARCHING: the token search behaviours; a ``TOKEN_REGISTERED`` event for
  every new token (the registry has already written the token file), a
  ``TOKEN_KNOWN`` one for a crossing of a registered token (``crossing()``).
  Beyond the seed, the camera's sightings are remembered in both phases and
  the search drives to them (RevisitSighting, through goals: the in-process
  navigator or move_base); ``revisit_sighting: enabled: false`` in the
  parameters, or no goals, searches by wall following alone, as the seed.
- DONE once ``num_tokens`` tokens are registered: the robot stands still.
- CARRIED_OFF, from either phase, once the KidnapWatch finds the scans no
  longer fit each other along the odometry (the robot was lifted and put
  down elsewhere): the ``CARRIED_OFF`` event, and the robot stands still
  for good. gmapping cannot find the robot again in its map, so nothing
  phase 1 did after that could be trusted; the token file and a saved map
  stay as they were.

In both lists Unstick comes first: a ``STUCK`` event each time it takes over
from a robot that was told to move and did not (token_detector.unstick).
"""

import yaml

from token_detector.arbiter import Arbiter
from token_detector.behaviours import CaptureToken, RevisitSighting, mapping_behaviours, search_behaviours
from token_detector.kidnap_watch import KidnapWatch
from token_detector.roundtrip_monitor import RoundtripMonitor
from token_detector.sightings import Sightings
from token_detector.unstick import Unstick
from token_detector.wall_following import WallFollowingParams

MAPPING, SEARCHING, DONE, CARRIED_OFF = "mapping", "searching", "done", "carried_off"
ROUNDTRIP_COMPLETE, TOKEN_REGISTERED, TOKEN_KNOWN, FINISHED, STUCK = (
    "roundtrip_complete", "token_registered", "token_known", "finished", "stuck")
ROUNDTRIP_MESSAGE = "Initial roundtrip complete! Switched to different behaviors"

# Sections of param/token_detector.yaml the mission reads; each maps to the
# keyword arguments of one class, whose defaults are the seed's values.
PARAM_SECTIONS = ("wall_following", "roundtrip", "step_onto_token", "move_towards_token",
                  "token_pass", "sightings", "revisit_sighting", "unstick", "kidnap_watch")


def load_params(path):
    """The mission sections of a parameter YAML file; ValueError names file and problem."""
    return read_sections(path, PARAM_SECTIONS)


def read_sections(path, sections):
    """{section: mapping} of the named sections of a parameter YAML file ({} where absent);
    ValueError names file and problem."""
    try:
        with open(path) as stream:
            data = yaml.safe_load(stream) or {}
    except (IOError, OSError, yaml.YAMLError) as error:
        raise ValueError("%s: cannot read parameters: %s" % (path, error))
    if not isinstance(data, dict):
        raise ValueError("%s: expected a mapping of parameter sections" % path)
    for section in sections:
        if not isinstance(data.get(section) or {}, dict):
            raise ValueError("%s: section %r must be a mapping" % (path, section))
    return dict((section, dict(data.get(section) or {})) for section in sections)


class MissionStep(object):
    """One step's command, the behaviour that gave it and the events."""

    def __init__(self, command, behaviour, events):
        self.command = command
        self.behaviour = behaviour
        self.events = events


class TokenMission(object):
    """Phase 1: map the labyrinth, then find ``num_tokens`` tokens.

    registry: token_registry.TokenRegistry (it writes the token file).
    params: mapping of PARAM_SECTIONS to keyword arguments (see load_params).
    skip_roundtrip: start searching at once (the map exists already).
    goals: RevisitSighting's GoalClient (InProcessGoals, MoveBaseGoals), or None.
    """

    def __init__(self, num_tokens, registry, params=None, skip_roundtrip=False, goals=None):
        if num_tokens < 1:
            raise ValueError("num_tokens must be at least 1, got %r" % num_tokens)
        params = params or {}
        self.num_tokens = int(num_tokens)
        self.registry = registry
        wall_params = WallFollowingParams(**params.get("wall_following", {}))
        self.monitor = RoundtripMonitor(**params.get("roundtrip", {}))
        self.sightings = Sightings(**params.get("sightings", {}))
        self.kidnap_watch = KidnapWatch(**params.get("kidnap_watch", {}))
        revisit = dict(params.get("revisit_sighting", {}))
        self.mapping = Arbiter(mapping_behaviours(wall_params, self.monitor, params.get("unstick")))
        self.search = Arbiter(search_behaviours(
            wall_params, registry, step_onto=params.get("step_onto_token"),
            move_towards=params.get("move_towards_token"), unstick=params.get("unstick"),
            sightings=self.sightings if revisit.pop("enabled", True) and goals is not None else None,
            goals=goals, revisit=revisit,
            **params.get("token_pass", {})))
        self.phase = SEARCHING if skip_roundtrip else MAPPING
        self.command = None     # the last step's, for the percepts of the next (Unstick)

    def _search_behaviour(self, kind):
        return next((b for b in self.search.behaviours if isinstance(b, kind)), None)

    def revisit_target(self):
        """The Sighting the search is driving to, or None."""
        revisit = self._search_behaviour(RevisitSighting)
        return None if revisit is None else revisit.target

    def crossing(self):
        """Map (x, y) of the search's last token crossing, or None."""
        return self._search_behaviour(CaptureToken).crossing

    def pause(self):
        """The robot stands still (an input it drives on is missing): no behaviour drives, none counts it stuck."""
        self.mapping.stop()
        self.search.stop()
        self.command = None

    def step(self, percepts):
        percepts.command = self.command
        step = self._step(percepts)
        self.command = step.command
        return step

    @staticmethod
    def _arbitrate(arbiter, percepts, events):
        was = arbiter.active
        command = arbiter.step(percepts)
        if isinstance(arbiter.active, Unstick) and arbiter.active is not was:
            events.append(STUCK)
        return command

    def _step(self, percepts):
        events = []
        if self.phase in (MAPPING, SEARCHING) and self.kidnap_watch.observe(percepts):
            self.pause()
            self.phase = CARRIED_OFF
            events.append(CARRIED_OFF)
        if self.phase in (DONE, CARRIED_OFF):
            return MissionStep((0.0, 0.0), None, events)
        self.sightings.observe(percepts)
        if self.phase == MAPPING:
            command = self._arbitrate(self.mapping, percepts, events)
            behaviour = type(self.mapping.active).__name__
            if self.monitor.done:
                self.mapping.stop()
                self.phase = SEARCHING
                events.append(ROUNDTRIP_COMPLETE)
            return MissionStep(command, behaviour, events)
        percepts.tokens = list(self.registry.tokens)
        before = len(self.registry)
        command = self._arbitrate(self.search, percepts, events)
        behaviour = type(self.search.active).__name__
        if len(self.registry) > before:
            events.append(TOKEN_REGISTERED)
        elif isinstance(self.search.active, CaptureToken):
            events.append(TOKEN_KNOWN)
        if len(self.registry) >= self.num_tokens:
            self.search.stop()
            self.phase = DONE
            events.append(FINISHED)
            command = (0.0, 0.0)
        return MissionStep(command, behaviour, events)
