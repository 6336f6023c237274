"""Save and load a run (state + contact history) as .npz, atomically (temp name + os.replace)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from dem.state import ParticleState
from meshes.atomic import write_npz

# present when external (gas) forces were set; "list" ("half") in checkpoints of the half list
# (older checkpoints hold the full list, converted on restart)
_OPTIONAL = ("external_f", "external_tq", "list")
_HISTORY = ("nbr", "nn", "hist", "bridge", "wnbr", "wnn", "whist", "phist", "xref", "builds", "f", "tq")


def save_checkpoint(path, sim, extra=None) -> Path:
    """Write sim's state and contact history to path (.npz). A crash mid-write leaves the previous
    file intact: data go to a temporary file in the same directory, then os.replace.
    ``extra`` {name: array}: state of a caller (the gas of CFD-DEM) saved in the same file, so the
    two never disagree; read back with load_extra."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    st = sim.state()
    arrays = dict(x=st.x, v=st.v, w=st.w, radius=st.radius, mass=st.mass, ids=st.ids,
                  time=np.float64(st.time), step=np.int64(st.step), removed=np.int64(st.removed),
                  removed_ids=np.asarray(getattr(sim, "removed_ids", []), dtype=np.int64))
    arrays.update({"h_" + k: v for k, v in sim.history().items()})
    arrays.update({"e_" + k: np.asarray(v) for k, v in (extra or {}).items()})
    write_npz(path, arrays)
    return path


def load_checkpoint(path) -> tuple[ParticleState, dict]:
    """(state, history) from a checkpoint written by save_checkpoint."""
    with np.load(Path(path)) as data:
        st = ParticleState(x=data["x"], v=data["v"], w=data["w"], radius=data["radius"], mass=data["mass"],
                           ids=data["ids"], time=float(data["time"]), step=int(data["step"]),
                           removed=int(data["removed"]))
        hist = {k: np.ascontiguousarray(data["h_" + k]) for k in _HISTORY}
        hist.update({k: np.ascontiguousarray(data["h_" + k]) for k in _OPTIONAL if "h_" + k in data.files})
    return st, hist


def load_extra(path) -> dict:
    """The ``extra`` arrays saved with a checkpoint ({} if none)."""
    with np.load(Path(path)) as data:
        return {k[2:]: np.array(data[k]) for k in data.files if k.startswith("e_")}


def restart(config, path):
    """A Simulation continuing from the checkpoint at path (same config)."""
    from dem.engine import Simulation
    st, hist = load_checkpoint(path)
    return Simulation.from_state(config, st, history=hist)
