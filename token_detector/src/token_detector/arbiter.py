"""The subsumption arbiter, and the lifecycle of the behaviours it runs.

A behaviour lives as py_trees' behaviours do (initialise / update /
terminate), with the guard kept apart from what it takes in:

- ``observe(percepts)``: every control step, before any guard is asked,
  whichever behaviour drives. What must not be missed goes in here (a Pixy
  sighting, a camera detection, the distance driven), so that no guard
  needs side effects and none depends on being asked.
- ``applicable(percepts) -> bool``: the guard, asked in priority order
  until one says yes; it changes nothing.
- ``start(percepts)``: the arbiter hands it the drive.
- ``act(percepts)``: one step's command, (linear, angular), or None while
  something outside the node drives on cmd_vel (move_base).
- ``stop()``: the drive is taken from it (a higher behaviour applies, it no
  longer does, or the arbiter stops): whatever it started outside the node
  (a move_base goal) ends here.

Behaviour gives the three hooks that most behaviours leave empty.
"""


class Behaviour(object):
    """A behaviour with nothing to observe, start or stop; subclasses give applicable and act."""

    def observe(self, percepts):
        pass

    def applicable(self, percepts):
        raise NotImplementedError

    def start(self, percepts):
        pass

    def act(self, percepts):
        raise NotImplementedError

    def stop(self):
        pass


class Arbiter(object):
    """Runs the first applicable behaviour of an ordered list (highest priority first)."""

    def __init__(self, behaviours):
        self.behaviours = list(behaviours)
        self.active = None

    def step(self, percepts):
        """The command of the first applicable behaviour, which is kept in ``active``.

        (linear, angular); None while the behaviour has move_base drive; a
        standstill when no behaviour applies.
        """
        for behaviour in self.behaviours:
            behaviour.observe(percepts)
        chosen = next((b for b in self.behaviours if b.applicable(percepts)), None)
        if chosen is not self.active:
            self.stop()
            self.active = chosen
            if chosen is not None:
                chosen.start(percepts)
        return (0.0, 0.0) if chosen is None else chosen.act(percepts)

    def stop(self):
        """No behaviour drives any more."""
        if self.active is not None:
            self.active.stop()
        self.active = None
