"""What every hard-case validation run is first checked for: its cost record and its result, with
the named time series finite at every step (no NaN, no inf)."""
import json

import numpy as np

from studies.outputs.results import read_result


def finished_run(out, series=("pressure_drop", "particle_kinetic_energy")):
    """(run.json as a dict, result.nc as a Dataset) of the run in ``out``; asserts ``series`` finite."""
    rec = json.loads((out / "run.json").read_text())
    ds = read_result(out / "result.nc")
    for name in series:
        assert np.all(np.isfinite(ds[name].values)), name
    return rec, ds
