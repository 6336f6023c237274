"""PETSc options of the project's solves, as dolfinx users set them: every PETSc solver object has a
fixed options prefix (``PREFIXES``), keeps the settings the code chose for it, and then takes from
PETSc's options database whatever the user put there under its prefix (``spoutbed run ...
--petsc-option tfm_ksp_rtol=1e-8``, or ``PETSC_OPTIONS`` in the environment), which wins.

The prefixes are shared by every object of one kind (all TFM Newton steps read ``tfm_``), so an
option applies to that solve in every solver of the run. Not every solve is a PETSc object: the
serial CFD-DEM gas solves its predictor with coupling.krylov (numba GMRES) and its correction as a
lumped or componentwise mass (coupling.gas_vans); those take no PETSc options, and say so in
``PREFIXES``. docs/petsc-options.md lists them.
"""
from __future__ import annotations

from petsc4py import PETSc

PREFIXES = {
    "tfm_": "TFM coupled step: SNES newtonls, full steps (line search basic) checked for decrease, then unchecked "
            "when that fails (tfm.solver.LINE_SEARCHES), converged by "
            "the per-field block test of tfm.block_convergence (not by snes_rtol/snes_atol), its KSP "
            "(tfm_ksp_: gmres, right preconditioning) and PC (tfm_pc_: lu, MUMPS, refactorised when it "
            "goes stale)",
    "tfm_theta_": "TFM granular energy step (transported Theta): KSP preonly, PC lu, MUMPS",
    "gas_k_": "k equation of the k-epsilon gas (both models): KSP preonly, PC lu (TFM); KSP gmres, PC ilu, rtol 1e-10 (CFD-DEM)",
    "gas_epsilon_": "epsilon equation of the k-epsilon gas (both models): KSP preonly, PC lu (TFM); KSP gmres, PC ilu, rtol 1e-10 (CFD-DEM)",
    "gas_predictor_": "CFD-DEM gas momentum predictor: in parallel runs gmres with SOR, with the direct "
                      "reference solver (coupling.params.GasParams linear_solver 'direct') preonly and lu "
                      "(MUMPS); the serial default is coupling.krylov's numba GMRES: no PETSc options",
    "gas_pressure_": "CFD-DEM gas pressure increment: KSP preonly, PC cholesky (PETSc, nested dissection)",
    "gas_correction_": "CFD-DEM gas velocity correction: in parallel runs cg with Jacobi, with the direct "
                       "reference solver preonly and lu; the serial default is a componentwise mass solve: "
                       "no PETSc options",
    "void_filter_": "CFD-DEM void-fraction smoothing (Helmholtz filter): KSP preonly, PC cholesky",
}
"""Options prefix of each PETSc solve -> what it is and its settings in the code."""


def configure(solver, prefix: str):
    """Give ``solver`` (a PETSc KSP or SNES whose settings the code has just made) the options
    ``prefix`` (one of PREFIXES) and let the user's options under it override those settings."""
    if prefix not in PREFIXES:
        raise ValueError(f"unknown PETSc options prefix {prefix!r}: one of {', '.join(PREFIXES)}")
    solver.setOptionsPrefix(prefix)
    solver.setFromOptions()
    return solver


def ksp_with(comm, A, settings: dict, prefix: str):
    """A PETSc KSP on the operator ``A`` with the code's ``settings`` ({option: value} without a
    prefix, e.g. {"ksp_type": "preonly", "pc_type": "lu"}, as dolfinx's LinearProblem takes them),
    then the user's options under ``prefix`` over them (``configure``)."""
    ksp = PETSc.KSP().create(comm)
    ksp.setOperators(A)
    database, private = PETSc.Options(), f"{prefix}code{id(ksp)}_"
    for name, value in settings.items():
        database[private + name] = value
    ksp.setOptionsPrefix(private)
    ksp.setFromOptions()
    for name in settings:
        database.delValue(private + name)
    return configure(ksp, prefix)


def split_option(text: str):
    """(name, value) of a command-line 'NAME=VALUE' or 'NAME' (a flag: value ''), with any leading '-'
    dropped; ValueError with the rule when NAME has none of the PREFIXES (longest first)."""
    name, _, value = text.lstrip("-").partition("=")
    if not any(name.startswith(p) and len(name) > len(p) for p in PREFIXES):
        raise ValueError(f"{text!r}: NAME must start with a solve's prefix ({', '.join(PREFIXES)}), "
                         "e.g. tfm_ksp_rtol=1e-8 (docs/petsc-options.md)")
    return name, value


def set_options(options: dict):
    """Put {name: value} into PETSc's options database (a value '' is a flag)."""
    database = PETSc.Options()
    for name, value in options.items():
        database[name] = value


def user_options(prefixes=tuple(PREFIXES)) -> dict:
    """{name: value} of PETSc's options database under the project's prefixes, for a run's record."""
    found = PETSc.Options().getAll()
    return {k: str(v) for k, v in sorted(found.items()) if any(k.startswith(p) for p in prefixes)}
