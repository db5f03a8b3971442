"""The faults of a lab day, scheduled into the simulation.

A fault is a kind, a start (simulation seconds), a duration and the kind's
parameters. The kinds, after the seed's troubleshooting list and what a lab
day brings:

- ``lidar_silent``: no scan at all (the LDS-01's driver died, its USB cable).
- ``lidar_zero``: scans whose every beam reads 0, the LDS-01's "no return"
  (its motor stopped).
- ``lidar_dropout``: a ``fraction`` of each scan's beams read 0.
- ``camera_silent``: no camera frame (raspicam_node stalls when the Pi overheats).
- ``pixy_silent``: no Pixy message (unplugged).
- ``tf_delay``: odometry and its tf arrive ``delay`` seconds late, as from a
  robot whose clock lags the remote PC's (the seed's "extrapolation into the
  future" and costmap transform timeouts).
- ``wheel_stall``: the wheels ignore cmd_vel (a low battery): the robot stops.
- ``odom_slip``: the robot travels ``fraction`` less than its wheels (and so
  its odometry) say; the IMU's heading stays true.
- ``kidnap``: the robot is lifted to ``pose`` (x, y, yaw) at the start; once.
- ``wall_moved``: a wall ``box`` (cx, cy, width, height, yaw) stands in the
  labyrinth from the start on, where the map has none; once.

Faults come from the simulator's ``~faults`` parameter (a list of mappings)
or at run time on ``/sim/fault`` (one mapping in YAML), e.g.
``{kind: lidar_silent, start: 30, duration: 5}``; a fault without a start
begins when it is received.
"""

import math

# kind -> (lasts, parameters with their defaults); a fault that does not last happens once.
KINDS = {
    'lidar_silent': (True, {}),
    'lidar_zero': (True, {}),
    'lidar_dropout': (True, {'fraction': 0.3}),
    'camera_silent': (True, {}),
    'pixy_silent': (True, {}),
    'tf_delay': (True, {'delay': 0.5}),
    'wheel_stall': (True, {}),
    'odom_slip': (True, {'fraction': 0.3}),
    'kidnap': (False, {'pose': None}),
    'wall_moved': (False, {'box': None}),
}
# Which sensor's readings a fault silences.
SILENCES = {'lidar_silent': 'scan', 'camera_silent': 'camera', 'pixy_silent': 'pixy'}


class Fault(object):
    """One fault: kind, start and duration (s; 0 for a fault that happens once) and params."""

    __slots__ = ('kind', 'start', 'duration', 'params')

    def __init__(self, kind, start, duration=0.0, **params):
        self.kind, self.start, self.duration, self.params = kind, float(start), float(duration), params

    @property
    def end(self):
        return self.start + self.duration

    def active(self, now):
        return self.start <= now < self.end

    def describe(self):
        details = ', '.join('%s %s' % item for item in sorted(self.params.items()))
        lasting = ' for %.1f s' % self.duration if KINDS[self.kind][0] else ''
        return '%s at %.1f s%s%s' % (self.kind, self.start, lasting, ' (%s)' % details if details else '')

    def __repr__(self):
        return 'Fault(%s)' % self.describe()


def _number(value, what):
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError('%s must be a number, got %r' % (what, value))
    if not math.isfinite(number):
        raise ValueError('%s must be finite, got %r' % (what, value))
    return number


def _numbers(value, count, what):
    if not isinstance(value, (list, tuple)) or len(value) != count:
        raise ValueError('%s must be a list of %d numbers, got %r' % (what, count, value))
    return tuple(_number(v, what) for v in value)


def parse_fault(spec, now):
    """The Fault of one mapping (from a parameter or a message); start defaults to now.

    Raises ValueError saying what is wrong with it.
    """
    if not isinstance(spec, dict):
        raise ValueError('a fault is a mapping such as {kind: lidar_silent, start: 30, duration: 5}, got %r'
                         % (spec,))
    spec = dict(spec)
    kind = spec.pop('kind', None)
    if kind not in KINDS:
        raise ValueError('unknown fault kind %r (known: %s)' % (kind, ', '.join(sorted(KINDS))))
    lasts, defaults = KINDS[kind]
    start = _number(spec.pop('start', now), kind + ' start')
    duration = 0.0
    if lasts:
        duration = _number(spec.pop('duration', None), kind + ' duration')
        if duration <= 0:
            raise ValueError('%s duration must be positive, got %r' % (kind, duration))
    unknown = set(spec) - set(defaults)
    if unknown:
        raise ValueError('%s takes %s, not %s' % (kind, ', '.join(sorted(defaults)) or 'no parameters',
                                                 ', '.join(sorted(unknown))))
    params = dict(defaults, **spec)
    if 'fraction' in params:
        params['fraction'] = _number(params['fraction'], kind + ' fraction')
        if not 0.0 <= params['fraction'] <= 1.0:
            raise ValueError('%s fraction must lie in [0, 1], got %r' % (kind, params['fraction']))
    if 'delay' in params:
        params['delay'] = _number(params['delay'], kind + ' delay')
        if params['delay'] < 0:
            raise ValueError('tf_delay delay must not be negative, got %r' % params['delay'])
    if kind == 'kidnap':
        params['pose'] = _numbers(params['pose'], 3, 'kidnap pose (x, y, yaw)')
    if kind == 'wall_moved':
        params['box'] = _numbers(params['box'], 5, 'wall_moved box (cx, cy, width, height, yaw)')
    return Fault(kind, start, duration, **params)


def parse_faults(specs, now):
    """Faults of a list of mappings (the ~faults parameter); ValueError names the one that is wrong."""
    if not isinstance(specs, (list, tuple)):
        raise ValueError('faults must be a list of mappings, got %r' % (specs,))
    faults = []
    for index, spec in enumerate(specs):
        try:
            faults.append(parse_fault(spec, now))
        except ValueError as error:
            raise ValueError('fault %d: %s' % (index + 1, error))
    return faults


class FaultSchedule(object):
    """The faults of a run: which are active now, and the one-off ones that fell due."""

    def __init__(self, faults=()):
        self.faults = []
        for fault in faults:
            self.add(fault)

    def add(self, fault):
        self.faults.append(fault)

    def active(self, kind, now):
        """The latest added fault of kind active at now, or None."""
        return next((f for f in reversed(self.faults) if f.kind == kind and f.active(now)), None)

    def silenced(self, sensor, now):
        return any(self.active(kind, now) for kind, silenced in SILENCES.items() if silenced == sensor)

    def due(self, now):
        """The one-off faults whose start has come, each returned once."""
        due = [f for f in self.faults if not KINDS[f.kind][0] and f.start <= now]
        self.faults = [f for f in self.faults if f not in due]
        return due
