"""The user's PETSc options over the code's settings (coupling/fem/petsc_options.py): a solve keeps
its settings without them, takes them under its own prefix only, and the TFM's Newton step and the
k-epsilon steps read theirs; `spoutbed run --petsc-option` refuses a name of no solve in one line
and records what it was given in run.json."""
import json
from pathlib import Path

import numpy as np
import pytest
from mpi4py import MPI
from petsc4py import PETSc

from coupling.fem.petsc_options import PREFIXES, configure, ksp_with, set_options, split_option, user_options
from studies.cli import main


@pytest.fixture
def options():
    """set_options, with every name it set taken out of PETSc's database afterwards."""
    given = []

    def put(values):
        given.extend(values)
        set_options(values)
    yield put
    database = PETSc.Options()
    for name in given:
        database.delValue(name)


def _ksp():
    ksp = PETSc.KSP().create(MPI.COMM_SELF)
    ksp.setType("gmres")
    ksp.setTolerances(rtol=1e-6)
    return ksp


def test_a_solve_keeps_its_settings_without_user_options():
    ksp = configure(_ksp(), "gas_k_")
    assert ksp.getType() == "gmres" and ksp.getTolerances()[0] == pytest.approx(1e-6)
    assert ksp.getOptionsPrefix() == "gas_k_"


def test_the_user_options_win_under_their_prefix_only(options):
    options({"gas_k_ksp_type": "cg", "gas_k_ksp_rtol": "1e-9"})
    ours, other = configure(_ksp(), "gas_k_"), configure(_ksp(), "gas_epsilon_")
    assert ours.getType() == "cg" and ours.getTolerances()[0] == pytest.approx(1e-9)
    assert other.getType() == "gmres" and other.getTolerances()[0] == pytest.approx(1e-6)
    assert user_options() == {"gas_k_ksp_rtol": "1e-9", "gas_k_ksp_type": "cg"}


def test_ksp_with_takes_the_code_settings_then_the_user_options_and_leaves_no_private_names(options):
    """The code's settings dict ({"ksp_type": "cg", "pc_type": "jacobi"}) applied, the user's
    gas_k_pc_type over it, the prefix gas_k_, and nothing of the settings left in the database."""
    A = PETSc.Mat().createAIJ([4, 4], comm=MPI.COMM_SELF)
    A.setUp()
    diagonal = A.createVecLeft()
    diagonal.set(2.0)
    A.setDiagonal(diagonal)
    A.assemble()
    options({"gas_k_pc_type": "none"})
    before = set(PETSc.Options().getAll())
    ksp = ksp_with(MPI.COMM_SELF, A, {"ksp_type": "cg", "pc_type": "jacobi", "ksp_rtol": 1e-7}, "gas_k_")
    assert ksp.getType() == "cg" and ksp.getTolerances()[0] == pytest.approx(1e-7)
    assert ksp.getPC().getType() == "none" and ksp.getOptionsPrefix() == "gas_k_"
    assert set(PETSc.Options().getAll()) == before


def test_an_unknown_prefix_is_a_programming_error():
    with pytest.raises(ValueError, match="prefix"):
        configure(_ksp(), "gas_")


@pytest.mark.parametrize("text, parsed", [("tfm_ksp_rtol=1e-8", ("tfm_ksp_rtol", "1e-8")),
                                          ("-tfm_snes_monitor", ("tfm_snes_monitor", "")),
                                          ("gas_pressure_pc_factor_ordering_type=rcm",
                                           ("gas_pressure_pc_factor_ordering_type", "rcm"))])
def test_split_option(text, parsed):
    assert split_option(text) == parsed


@pytest.mark.parametrize("text", ["ksp_rtol=1e-8", "tfm_", "gas_ksp_type=cg", ""])
def test_a_name_of_no_solve_is_refused(text):
    with pytest.raises(ValueError, match="NAME must start with a solve's prefix"):
        split_option(text)


def test_every_prefix_is_documented():
    text = (Path(__file__).resolve().parents[3] / "docs" / "petsc-options.md").read_text()
    assert all(f"`{p}`" in text for p in PREFIXES)


def test_the_tfm_newton_step_and_the_k_epsilon_steps_read_theirs(options):
    """A TFM solver with the k-epsilon gas built after --petsc-option tfm_ksp_rtol=1e-9,
    gas_k_pc_type=jacobi and gas_k_ksp_type=gmres: its Newton step's GMRES stops at 1e-9 (the code's
    KRYLOV_RTOL is 1e-6), the k step is GMRES with Jacobi, the eps step keeps LU."""
    from coupling.turbulence.params import GasKEpsilon
    from meshes.rectangle import tagged_rectangle
    from tfm.params import TFMParams
    from tfm.solver import KRYLOV_RTOL, TFMSolver
    assert KRYLOV_RTOL != pytest.approx(1e-9)
    options({"tfm_ksp_rtol": "1e-9", "gas_k_pc_type": "jacobi", "gas_k_ksp_type": "gmres"})
    solver = TFMSolver(*tagged_rectangle(0.02, 0.04, 2, 4), TFMParams(gas_turbulence=GasKEpsilon()))
    assert solver._snes.getKSP().getTolerances()[0] == pytest.approx(1e-9)
    k_solver, eps_solver = solver.turbulence.k_eps._k_equation.ksp, solver.turbulence.k_eps._eps_equation.ksp
    assert k_solver.getType() == "gmres" and k_solver.getPC().getType() == "jacobi"
    assert eps_solver.getType() == "preonly" and eps_solver.getPC().getType() == "lu"


def test_the_cli_refuses_an_option_of_no_solve_in_one_line(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["run", "zhao2008-slot", "--model", "tfm", "--out", str(out), "--petsc-option", "ksp_rtol=1e-8"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("spoutbed: error: --petsc-option: ")
    assert not out.exists()


def test_a_run_records_the_options_it_was_given(tmp_path):
    out = tmp_path / "run"
    try:
        assert main(["run", "zhao2008-slot", "--model", "tfm", "--out", str(out), "--set", "numerics.mesh_ratio=25",
                     "--set", "numerics.inlet_cells=2", "--set", "numerics.end_time=0.001",
                     "--set", "numerics.average_start=0", "--petsc-option", "tfm_ksp_rtol=1e-8"]) == 0
    finally:
        PETSc.Options().delValue("tfm_ksp_rtol")
    record = json.loads((out / "run.json").read_text())
    assert record["petsc_options"] == {"tfm_ksp_rtol": "1e-8"}
    assert np.isfinite(record["total_wall_s"])
