"""Several Burgers in one labyrinth on one clock.

Each robot is a Simulation of its own (its odometry drift, LiDAR noise and
camera noise seeded apart, its own faults) in the shared world; ``Team.step``
advances them all by one tick. Robots collide with each other as with walls:
a motion that would make two footprints overlap stops at contact and is a
bump of the robot that moved. The LiDAR does not see the other robots: the
Burger's body stays below its scan plane, as on the real robot. Each robot
wears a marker of its own colour (camera_render.MARKER_*) that the others'
cameras see; none is token red.
"""

from labyrinth_sim.faults import parse_faults
from labyrinth_sim.simulation import ALL_SENSORS, Simulation
from labyrinth_sim.world import body_centre, footprints_overlap
from labyrinth_sim.world_loaders import resolve_world


# Marker colours (RGB) of robots 0, 1, ... when none is given: far from the tokens' red in hue.
MARKER_RGB = ((30, 90, 220), (40, 170, 60), (230, 200, 0), (170, 60, 190))


class Team(object):
    """Robots ``names`` at the start poses ``starts`` (x, y, yaw in the world), one Simulation each.

    seed: robot i's noise is seeded with seed + i; colours: each robot's
    marker (r, g, b), MARKER_RGB's where None or not given; options: Simulation's other keyword
    arguments (faults, sensors, noise, ...), the same for all. Raises
    ValueError when a start overlaps a wall or another robot.
    """

    def __init__(self, world, camera_grid_csv, names, starts, seed=0, colours=None, **options):
        if len(names) != len(starts) or not names:
            raise ValueError("one start pose per robot, at least one robot (got %d names, %d starts)"
                             % (len(names), len(starts)))
        if len(set(names)) != len(names):
            raise ValueError("robot names must differ: %s" % list(names))
        for i, a in enumerate(starts):
            for j in range(i):
                if footprints_overlap(a, starts[j]):
                    raise ValueError("robots %s and %s start overlapping" % (names[j], names[i]))
        self.names = list(names)
        self.colours = [tuple(c) if c else MARKER_RGB[i % len(MARKER_RGB)]
                        for i, c in enumerate(colours or [None] * len(names))]
        self.members = []
        for index, start in enumerate(starts):
            self.members.append(Simulation(world, camera_grid_csv, seed=seed + index, start=tuple(start),
                                           others=self._others_of(index), markers=self._markers_of(index),
                                           **options))

    def _others_of(self, index):
        return lambda: [member.robot.pose for i, member in enumerate(self.members) if i != index]

    def _markers_of(self, index):
        def markers():
            seen = []
            for i, (member, (r, g, b)) in enumerate(zip(self.members, self.colours)):
                if i != index:
                    seen.append(body_centre(*member.robot.pose) + ((b, g, r),))
            return seen
        return markers

    @property
    def time(self):
        return self.members[0].time

    def step(self):
        """Advance every robot one tick; [(name, readings)] in the names' order."""
        return [(name, member.step()) for name, member in zip(self.names, self.members)]


def team_from_params(param, worlds_dir, camera_grid):
    """The Team the simulator node's parameters describe; param(name, default) reads one.

    ``robots``, a list of {name, x, y, yaw, colour} (the world frame; colour
    the marker's [r, g, b], 0-255, optional), makes a team; without it one
    robot named "" stands at the world's start. Every robot gets the same
    options and faults. Raises WorldError or ValueError when
    the world, a robot or a fault cannot be used.
    """
    world = resolve_world(param('world', 'lab'), worlds_dir)
    robots = param('robots', None)
    if robots:
        try:
            names = [str(robot['name']) for robot in robots]
            starts = [(float(robot['x']), float(robot['y']), float(robot.get('yaw', 0.0))) for robot in robots]
            colours = [robot.get('colour') and [int(v) for v in robot['colour']] for robot in robots]
        except (KeyError, TypeError, ValueError, AttributeError) as error:
            raise ValueError('robots: each needs a name, x and y (and may have yaw and colour): %s' % error)
        if any(c and len(c) != 3 for c in colours):
            raise ValueError('robots: a colour is [r, g, b]')
    else:
        names, starts, colours = [''], [world.start], None
    return Team(world, param('camera_grid', camera_grid), names, starts, colours=colours,
                seed=int(param('seed', 0)), noise=bool(param('noise', True)),
                sensors=param('sensors', list(ALL_SENSORS)), rates=param('rates', {}),
                lighting=float(param('lighting', 0.0)),
                odom_scale_std=float(param('odom_scale_std', 0.005)),
                odom_noise_std=float(param('odom_noise_std', 0.002)), faults=parse_faults(param('faults', []), 0.0))
