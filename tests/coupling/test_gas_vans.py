"""The VANS gas solver alone: an 85 m/s jet through a narrow inlet stays finite (CFL printed)."""
import numpy as np

from coupling.gas_vans import VansGas
from coupling.params import GasParams
from meshes import MeshSpec, SlotGeometry, build_mesh


def test_jet_85_m_per_s_narrow_inlet_stays_finite(capsys):
    bundle = build_mesh(SlotGeometry(width=0.05, height=0.12, depth=0.02, inlet_width=0.002, base="flat"),
                        MeshSpec(cell_size=0.006, inlet_cell_size=0.001, refine_distance=0.02))
    gas = VansGas(bundle.mesh, bundle.facet_tags,
                  GasParams(inlet_velocity=85.0, ramp_time=0.002, dt=2e-5, adaptive=True, cfl_target=0.8,
                            dt_max=1e-4, depth=0.02))
    for _ in range(300):
        gas.step(report_every=100)
    assert np.all(np.isfinite(gas.u.x.array)) and np.all(np.isfinite(gas.p.x.array))
    assert gas.time > 0.003 and 0.5 * 85.0 < gas.max_speed() < 3 * 85.0
    assert "CFL" in capsys.readouterr().out


def test_model_b_rest_state_is_hydrostatic():
    from meshes.rectangle import tagged_rectangle
    msh, ft = tagged_rectangle(0.02, 0.05, 4, 10)
    gas = VansGas(msh, ft, GasParams(model="B", inlet_velocity=0.0, dt=1e-3, depth=0.01))
    gas.set_void_fraction(np.full(gas.eps.x.array.size, 0.5), first=True)
    for _ in range(5):
        gas.step()
    assert gas.max_speed() < 1e-8
    # model B carries the full hydrostatic column rho g H
    assert abs(gas.p.x.array.max() - 1.225 * 9.81 * 0.05) < 1e-6


def test_iterative_solvers_agree_with_lu():
    """The iterative solvers (coupling.krylov: GMRES predictor, CG correction, both with
    Eisenstat-SSOR; matrices and vectors assembled by coupling.fem.fast_assembly) against the direct
    reference (MUMPS LU for predictor and correction, dolfinx's assembly; the pressure is a sparse
    Cholesky in both): after 40 steps of a jet with a packed region (beta > 0, eps < 1) the
    velocity and pressure agree to well below the discretisation error (1e-7 relative; measured
    5.2e-9 for u and 1.6e-11 for p at the solvers' rtol of 1e-10, where PETSc's SOR-GMRES and
    Jacobi-CG at 1e-9 left 1.7e-8 and 5.9e-11)."""
    from meshes.rectangle import tagged_rectangle
    fields = {}
    for solver in ("direct", "iterative"):
        msh, ft = tagged_rectangle(0.03, 0.06, 6, 12)
        gas = VansGas(msh, ft, GasParams(inlet_velocity=2.0, ramp_time=0.001, dt=2e-4, depth=0.01,
                                         linear_solver=solver))
        D0 = gas.D0.tabulate_dof_coordinates()
        dense = D0[:, 1] < 0.02
        beta = np.where(dense, 2e4, 0.0)
        gas.set_void_fraction(np.where(gas.E.tabulate_dof_coordinates()[:, 1] < 0.02, 0.45, 1.0), first=True)
        gas.set_drag(beta, np.zeros((beta.size, 2)))
        for _ in range(40):
            gas.step()
        fields[solver] = (gas.u.x.array.copy(), gas.p.x.array.copy())
    (u_d, p_d), (u_i, p_i) = fields["direct"], fields["iterative"]
    assert np.abs(u_i - u_d).max() <= 1e-7 * np.abs(u_d).max()
    assert np.abs(p_i - p_d).max() <= 1e-7 * np.abs(p_d).max()


def test_particles_on_the_inlet_do_not_throttle_the_inflow():
    """The scene's inlet velocity is superficial (the gas comes through the open orifice): with a
    packed layer (eps = 0.45) resting on the inlet, the volume flux through every horizontal
    section is U times the inlet width W once the flow is steady (mass conservation by hand:
    incompressible gas, eps fixed in time), so its mean over the column height H,
    (1/H) int eps u_z dx, is U W; before this was imposed the inflow was eps_in U W, 45 % of it.
    The interstitial speed on the inlet is U / 0.45."""
    import ufl
    from dolfinx import fem
    from meshes.rectangle import tagged_rectangle
    width, height, u_sup = 0.03, 0.06, 2.0
    msh, ft = tagged_rectangle(width, height, 6, 12)
    gas = VansGas(msh, ft, GasParams(inlet_velocity=u_sup, dt=2e-4, depth=0.01))
    packed = gas.E.tabulate_dof_coordinates()[:, 1] < 0.02
    gas.set_void_fraction(np.where(packed, 0.45, 1.0), first=True)
    beta = np.where(gas.D0.tabulate_dof_coordinates()[:, 1] < 0.02, 2e4, 0.0)
    gas.set_drag(beta, np.zeros((beta.size, 2)))
    for _ in range(60):
        gas.step()
    assert abs(gas.inlet_void_fraction() - 0.45) < 1e-12
    assert abs(gas.inlet_speed(gas.time) - u_sup / 0.45) < 1e-9
    mean_flux = fem.assemble_scalar(fem.form(gas.eps * gas.u[1] * ufl.dx)) / height
    assert abs(mean_flux - u_sup * width) < 1e-4 * u_sup * width


def test_fallback_solvers_agree_with_the_fast_path(monkeypatch):
    """Parallel runs assemble by dolfinx and solve the predictor by PETSc's GMRES with SOR
    (coupling.gas_vans._solver "gmres_sor"): forced here in serial by refusing the fast assembly
    for the vector forms, 20 steps of a jet into a packed region agree with the fast path
    (coupling.fem.fast_assembly + coupling.krylov) to 1e-7, as both agree with LU."""
    from coupling.fem import fast_assembly
    from meshes.rectangle import tagged_rectangle
    supported = fast_assembly.supported
    fields = {}
    for path in ("fast", "fallback"):
        if path == "fallback":
            monkeypatch.setattr(fast_assembly, "supported",
                                lambda form: form.function_spaces[0].dofmap.index_map_bs == 1 and supported(form))
        msh, ft = tagged_rectangle(0.03, 0.06, 6, 12)
        gas = VansGas(msh, ft, GasParams(inlet_velocity=2.0, ramp_time=0.001, dt=2e-4, depth=0.01))
        assert (gas.predictor.krylov is None) == (path == "fallback")
        dense = gas.D0.tabulate_dof_coordinates()[:, 1] < 0.02
        gas.set_void_fraction(np.where(gas.E.tabulate_dof_coordinates()[:, 1] < 0.02, 0.45, 1.0), first=True)
        gas.set_drag(np.where(dense, 2e4, 0.0), np.zeros((dense.size, 2)))
        for _ in range(20):
            gas.step()
        fields[path] = (gas.u.x.array.copy(), gas.p.x.array.copy())
    (u_f, p_f), (u_s, p_s) = fields["fast"], fields["fallback"]
    assert np.abs(u_s - u_f).max() <= 1e-7 * np.abs(u_f).max()
    assert np.abs(p_s - p_f).max() <= 1e-7 * np.abs(p_f).max()
