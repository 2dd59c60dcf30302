"""stride.mpc: the controller a robot's loop calls, and the simulated plant stride mpc drives.

    config = stride.Config.from_yaml("examples/hopper-mpc.yaml")
    controller = stride.mpc.Controller(config)
    controller.prepare()                      # the offline plan, every horizon recorded
    plant = stride.mpc.Plant(config)          # or your own simulator
    t, period = 0.0, config.to_dict()["mpc"]["control_period"]
    while t < T:
        log = controller.step(t, plant.q, plant.qd)   # re-plan from the measurement
        ...                                           # apply controller.command(t, q, qd)

A step's plan takes over at its log's ``applied_at`` (mpc.delay); ``command`` returns the
plan in force (with the joint feedback when given the state) and how long to hold it.
"""

from ._core import Controller, Plant

__all__ = ["Controller", "Plant"]
