"""Boundary data shared by the two models (a floor, like coupling.closures, coupling.fem and
coupling.turbulence: it imports nothing of the project, so tfm may import it).

- ``inlet_schedule``: the inlet gas velocity in time, a linear ramp or a piecewise-linear schedule.
"""
