"""`spoutbed bench cfd-dem SCENE --settled FILE` (benchmarks/cfd_dem.py): the bed is read and checked
against the scene before the mesh is built, as `spoutbed run --model dem` checks it (issue 21 items 3
and 4): a file that is no settled bed and a bed of another particle count are one line naming
--settled, exit 2 (they were a 25-line traceback, and a bench of a 400-particle bed reported as the
scene's 15,950 without a word)."""
import numpy as np
import pytest

from dem.checkpoint import save_checkpoint
from studies.cli import main


class _Bed:
    """The least a dem.checkpoint.save_checkpoint needs: n particles at rest, no contacts."""

    def __init__(self, n, d=2.03e-3, density=2380.0):
        from dem.state import ParticleState
        r = np.full(n, 0.5 * d)
        x = np.column_stack([np.linspace(-0.05, 0.05, n), np.full(n, 0.0075), np.full(n, 0.05)])
        self._state = ParticleState(x=x, v=np.zeros((n, 3)), w=np.zeros((n, 3)), radius=r,
                                    mass=density * 4.0 / 3.0 * np.pi * r ** 3, ids=np.arange(n), time=0.0, step=0,
                                    removed=0)
        self.n = n

    def state(self):
        return self._state

    def history(self):
        from dem.checkpoint import _HISTORY
        return {k: np.zeros(0) for k in _HISTORY}


@pytest.mark.parametrize("kind, words", [("garbage", "must be a settled bed"),
                                         ("other-arrays", "must be a settled bed"),
                                         ("400 particles", "holds 400 particles, the scene 15950")])
def test_a_settled_file_of_no_bed_or_another_bed_is_refused(tmp_path, capsys, kind, words):
    bed = tmp_path / "settled.npz"
    if kind == "garbage":
        bed.write_bytes(b"not a bed\n")
    elif kind == "other-arrays":
        np.savez(bed, alpha_s=np.zeros(4))
    else:
        save_checkpoint(bed, _Bed(400))
    assert main(["bench", "cfd-dem", "zhao2008-slot", "--settled", str(bed), "--steps", "1", "--warmup", "0"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith("spoutbed: error: --settled: ") and words in err
