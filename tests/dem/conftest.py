"""Shared helpers of the DEM tests."""
import numpy as np
import pytest

from dem.params import CoulombFriction, DEMConfig, LinearSpringDashpot, Walls


def free_space_config(n=2, radius=1e-3, dt=1e-6, gravity=(0.0, 0.0, 0.0), **kw):
    """A small configuration without walls (domain +-1 m)."""
    kw.setdefault("contact", LinearSpringDashpot(1000.0, 0.9))
    kw.setdefault("walls", Walls(domain_min=(-1, -1, -1), domain_max=(1, 1, 1)))
    return DEMConfig(radii=np.full(n, radius), density=2380.0, dt=dt, gravity=gravity, **kw)


@pytest.fixture
def coulomb():
    return CoulombFriction(0.3)


def pytest_collection_modifyitems(config, items):
    """Long validation runs (marker 'validate') run only when asked for with -m validate."""
    if "validate" in (config.getoption("-m") or ""):
        return
    skip = pytest.mark.skip(reason="validation run: use `pytest -m validate` (make validate)")
    for item in items:
        if "validate" in item.keywords:
            item.add_marker(skip)
