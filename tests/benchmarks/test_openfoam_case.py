"""The OpenFOAM v1912 peer of a scene (benchmarks/openfoam, `spoutbed bench tfm`).

Fast tests (make test): the dictionary text and field files read back, the polyMesh of a small
mesh (closed cells, OpenFOAM's face order and orientation), the orthogonal mesh of zhao2008-slot,
the closures' mapping and departures, the case folder, the averages, bad input. The tests that run
OpenFOAM itself (checkMesh and a few steps of twoPhaseEulerFoam, the result read back) are marked
`validate` (make validate) and skipped when twoPhaseEulerFoam is not on PATH (as root:
apt-get install -y openfoam openfoam-examples, or run `spoutbed bench tfm SCENE` once).
"""
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from benchmarks.openfoam import cartesian, case, closures, foam_text, polymesh  # noqa: E402
from benchmarks.openfoam import results as of_results  # noqa: E402
from benchmarks.openfoam.section import Section  # noqa: E402
from studies.errors import SceneError  # noqa: E402
from tfm.closures.johnson_jackson_wall import li_benyahia_phi0  # noqa: E402
from studies.scene.scene import load_scene  # noqa: E402

HAVE_OPENFOAM = shutil.which("twoPhaseEulerFoam") is not None and shutil.which("checkMesh") is not None
needs_openfoam = pytest.mark.skipif(not HAVE_OPENFOAM, reason="OpenFOAM v1912 not installed (as root: apt-get "
                                    "install -y openfoam openfoam-examples)")


def scene(*overrides):
    return load_scene("zhao2008-slot", list(overrides), models=["tfm"])


def small_section():
    """Two quadrilaterals and a triangle: (0,0)-(2,0)-(2,1)-(0,1) split at x=1, a triangle on top."""
    pts = np.array([[0, 0], [1, 0], [2, 0], [0, 1], [1, 1], [2, 1], [1, 2]], float)
    cells = [(0, 1, 4, 3), (1, 2, 5, 4), (3, 4, 6)]
    edges = {"inlet": np.array([[0, 1]]), "outlet": np.array([[4, 6], [6, 3]]),
             "wall": np.array([[1, 2], [2, 5], [5, 4], [3, 0]])}
    return Section(pts, cells, edges)


# ---- dictionary text ---------------------------------------------------------------------------

def test_entries_render_nested_dicts_lists_and_switches():
    text = foam_text.entries({"a": 1, "b": {"c": True, "d": (1, 2.5)}, "e": foam_text.Raw("uniform (0 0 0)")})
    assert "a                1;" in text and "c                yes;" in text and "d                (1 2.5);" in text
    assert "e                uniform (0 0 0);" in text and "b\n{\n" in text


def test_fields_written_are_read_back(tmp_path):
    values = np.array([0.0, 0.65, 0.3])
    vectors = np.array([[1.0, 2.0, 0.0], [0.0, -1.5, 0.0], [3.0, 0.0, 0.0]])
    (tmp_path / "alpha").write_text(case.field_text("alpha.particles", foam_text.nonuniform(values), {
        "inlet": {"type": "fixedValue", "value": foam_text.Raw("uniform 0")}}))
    (tmp_path / "U").write_text(case.field_text("U.air", foam_text.nonuniform(vectors), {
        "inlet": {"type": "fixedValue", "value": foam_text.nonuniform(vectors[:1])}}))
    assert np.allclose(foam_text.internal_field(tmp_path / "alpha", 3), values)
    assert np.allclose(foam_text.internal_field(tmp_path / "U", 3), vectors)
    assert np.allclose(foam_text.patch_value(tmp_path / "U", "inlet", 1), vectors[0])
    (tmp_path / "u").write_text(case.field_text("U.air", foam_text.Raw("uniform (0 2 0)"), {}))
    assert np.allclose(foam_text.internal_field(tmp_path / "u", 2), [[0, 2, 0], [0, 2, 0]])


# ---- polyMesh ----------------------------------------------------------------------------------

def _face_vector(p):
    """Area vector of a planar polygon (Newell)."""
    return 0.5 * sum(np.cross(p[i], p[(i + 1) % len(p)]) for i in range(len(p)))


def test_polymesh_faces_are_ordered_oriented_and_close_every_cell():
    s = small_section()
    points, faces, owner, neighbour, patches = polymesh.build(s, depth=0.5)
    n_int = len(neighbour)
    assert n_int == 2 and np.all(owner[:n_int] < neighbour)
    assert list(zip(owner[:n_int], neighbour)) == sorted(zip(owner[:n_int], neighbour))
    assert {name: count for name, _, count, _ in patches} == {"inlet": 1, "outlet": 2, "walls": 4, "frontAndBack": 6}
    centre = np.column_stack([s.centroids, np.full(3, 0.25)])
    closure = np.zeros((3, 3))
    for f, nodes in enumerate(faces):
        area = _face_vector(points[nodes])
        mid = points[nodes].mean(axis=0)
        assert np.dot(area, mid - centre[owner[f]]) > 0            # out of the owner
        closure[owner[f]] += area
        if f < n_int:
            assert np.dot(area, centre[neighbour[f]] - mid) > 0     # into the neighbour
            closure[neighbour[f]] -= area
    assert np.allclose(closure, 0.0)


def test_polymesh_refuses_an_untagged_boundary_edge():
    s = small_section()
    s.edges["wall"] = s.edges["wall"][:-1]
    with pytest.raises(ValueError, match="carries no tag"):
        polymesh.build(s, 0.5)


def test_polymesh_files_name_the_patches(tmp_path):
    counts = polymesh.write_polymesh(small_section(), 0.5, tmp_path)
    text = (tmp_path / "constant/polyMesh/boundary").read_text()
    assert counts["frontAndBack"] == 6 and "type            empty;" in text and "type            wall;" in text


# ---- the orthogonal mesh of the scene --------------------------------------------------------------

def test_cartesian_mesh_of_zhao2008_slot_is_orthogonal_with_an_exact_orifice():
    sc = scene()
    s = cartesian.cartesian_section(sc)
    assert all(len(c) == 4 for c in s.cells)
    for c in s.cells:                                   # axis-aligned rectangles
        p = s.points[list(c)]
        assert np.isclose(p[0, 1], p[1, 1]) and np.isclose(p[1, 0], p[2, 0]) and np.isclose(p[2, 1], p[3, 1])
    inlet = s.points[s.edges["inlet"]]
    assert np.isclose(np.abs(inlet[:, 1, 0] - inlet[:, 0, 0]).sum(), sc.geometry.inlet_width)
    assert np.allclose(inlet[..., 1], 0.0) and len(inlet) == sc.numerics.inlet_cells
    assert abs(cartesian.area_ratio(sc, s) - 1.0) < 0.02
    assert 1000 < len(s.cells) < 2500
    width = np.diff(np.unique(s.points[:, 0]))
    assert width.max() <= sc.numerics.mesh_ratio * sc.particles.diameter * 1.2


def test_graded_edges_start_fine_end_on_the_stop():
    e = cartesian.graded(0.0, 0.1, 0.002, 0.008, 0.03)
    assert np.isclose(e[-1], 0.1) and np.isclose(e[1] - e[0], 0.002) and np.all(np.diff(e) > 0)
    assert np.diff(e).max() <= 0.008 * 1.25


# ---- closures ----------------------------------------------------------------------------------

def test_closures_of_zhao2008_slot_map_to_v1912_models():
    params = closures.params_of(scene())
    kt = closures.kinetic_theory(params)
    assert closures.drag_entry(params)["type"] == "GidaspowErgunWenYu"
    assert (kt["viscosityModel"], kt["conductivityModel"], kt["radialModel"], kt["granularPressureModel"],
            kt["frictionalStressModel"]) == ("Syamlal", "Syamlal", "SinclairJackson", "Lun", "JohnsonJacksonSchaeffer")
    assert kt["alphaMax"] == 0.65 and kt["alphaMinFriction"] == 0.5 and kt["e"] == 0.9 and kt["equilibrium"] is False
    assert kt["JohnsonJacksonSchaefferCoeffs"]["phi"] == 28.5
    wall = closures.solids_wall(params)   # the scene's Li & Benyahia wall, mu_w 0.5: its zero-slip value (below)
    assert wall["U"] == {"type": "JohnsonJacksonParticleSlip",
                         "specularityCoefficient": li_benyahia_phi0(3.5 * 0.5 * (1.0 + 0.9))}
    assert wall["Theta"]["restitutionCoefficient"] == 0.9
    constant = closures.params_of(scene("effects.wall-johnson-jackson-li-benyahia=off", "effects.wall-johnson-jackson=on"))
    assert closures.solids_wall(constant)["U"] == {"type": "JohnsonJacksonParticleSlip", "specularityCoefficient": 0.4}


def test_a_li_benyahia_wall_becomes_its_zero_slip_specularity():
    """v1912's specularity is constant: a Li & Benyahia wall (mu_w 0.2, e_w 0.9) is given its phi_0 (the
    fit itself is checked in tests/tfm against the paper's formula), and the departure is listed."""
    sc = scene("effects.wall-johnson-jackson-li-benyahia.friction_wall=0.2")
    params = closures.params_of(sc)
    phi0 = li_benyahia_phi0(3.5 * 0.2 * (1.0 + 0.9))
    assert closures.solids_wall(params)["U"] == {"type": "JohnsonJacksonParticleSlip", "specularityCoefficient": phi0}
    assert 0.08 < phi0 < 0.09
    assert "Li & Benyahia" in " ".join(closures.differences(sc, params))


def test_closure_departures_name_front_back_walls_and_the_ktgf_pressure():
    sc = scene()
    text = " ".join(closures.differences(sc, closures.params_of(sc)))
    assert "front/back walls" in text and "based-ktgf" in text and "energy" in text


def test_johnson_jackson_frictional_pressure_keeps_the_scene_coefficients():
    sc = scene("effects.frictional-pressure-ktgf=off", "effects.frictional-pressure.Fr=0.1",
               "effects.frictional-pressure.friction_packing_limit=0.5")
    coeffs, limit = closures.frictional(closures.params_of(sc))
    assert coeffs["Fr"] == 0.1 and limit == 0.5
    assert "based-ktgf" not in " ".join(closures.differences(sc, closures.params_of(sc)))


def test_a_drag_law_v1912_lacks_is_refused_naming_it():
    sc = scene("effects.drag-gidaspow=off", "effects.drag-beetstra=on")
    with pytest.raises(SceneError, match="effects.drag-beetstra"):
        closures.drag_entry(closures.params_of(sc))


# ---- the case folder ---------------------------------------------------------------------------

def test_case_folder_patches_the_bed_and_sets_the_inlet(tmp_path):
    sc = scene()
    info = case.write_case(sc, tmp_path, end_time=0.05)
    for rel in ("constant/phaseProperties", "constant/turbulenceProperties.particles", "system/controlDict",
                "system/fvSchemes", "system/fvSolution", "0/alpha.particles", "0/U.air", "0/Theta.particles"):
        assert (tmp_path / rel).is_file(), rel
    alpha = foam_text.internal_field(tmp_path / "0/alpha.particles", info.cells)
    assert np.array_equal(alpha > 0, info.centroids[:, 1] < 0.10) and alpha.max() == 0.65
    assert "uniform (0 26.68 0)" in (tmp_path / "0/U.air").read_text()
    assert "endTime          0.05;" in (tmp_path / "system/controlDict").read_text()
    assert "GidaspowErgunWenYu" in (tmp_path / "constant/phaseProperties").read_text()
    from studies.scene.meshing import geometry_of
    outline = 2 * geometry_of(sc).profile().half_area()
    assert np.isclose(info.volumes.sum(), outline * sc.geometry.depth, rtol=0.02)


def test_a_ramped_inlet_is_a_table():
    assert case.inlet_velocity(scene("operating.ramp_time=0.05"))["type"] == "uniformFixedValue"


# ---- averages ----------------------------------------------------------------------------------

def test_solids_velocity_is_phase_weighted_and_empty_cells_are_nan():
    a = [np.array([0.5, 0.0]), np.array([0.1, 0.0])]
    u = [np.array([[1.0, 2.0, 0], [5.0, 5.0, 0]]), np.array([[3.0, 0.0, 0], [5.0, 5.0, 0]])]
    snaps = [{"alpha": a[i], "u_s": u[i], "u_g": u[i], "p": np.ones(2), "theta": np.ones(2)} for i in range(2)]
    avg = of_results.averages(snaps)
    assert np.allclose(avg["u_s"][0], [(0.5 * 1 + 0.1 * 3) / 0.6, (0.5 * 2) / 0.6, 0])
    assert np.all(np.isnan(avg["u_s"][1])) and np.allclose(avg["alpha"], [0.3, 0.0])


# ---- bad input ---------------------------------------------------------------------------------

def test_bench_refuses_a_non_positive_end():
    from benchmarks.tfm_openfoam import window_overrides
    with pytest.raises(SceneError, match="--end"):
        window_overrides(scene(), 0.0)
    assert window_overrides(scene(), 0.2) == ["numerics.end_time=0.2", "numerics.average_start=0.1"]


def test_cli_bench_tfm_bad_end_is_one_line_and_exit_2():
    proc = subprocess.run([sys.executable, "-m", "studies.cli", "bench", "tfm", "zhao2008-slot", "--end", "-1"],
                          capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 2 and proc.stderr.strip().count("\n") == 0 and "--end" in proc.stderr


# ---- OpenFOAM itself (make validate) ---------------------------------------------------------------



@pytest.fixture(scope="module")
def five_steps(tmp_path_factory):
    """The peer case of zhao2008-slot run for 5e-5 s (a handful of steps), checked and read back."""
    from benchmarks.openfoam import runner
    sc = scene("numerics.end_time=5e-5", "numerics.average_start=2e-5")
    folder = tmp_path_factory.mktemp("openfoam") / "case"
    info = case.write_case(sc, folder, end_time=5e-5, write_interval=1e-5)
    return sc, info, runner.check_mesh(folder), runner.solve(folder)


@pytest.mark.validate
@needs_openfoam
def test_openfoam_accepts_the_mesh_and_runs_a_few_steps(five_steps):
    _, info, mesh, run = five_steps
    assert mesh["ok"] and mesh["cells"] == info.cells and mesh["max_non_orthogonality"] < 1e-6
    assert run["ok"], run["tail"]
    assert run["steps"] >= 3 and abs(run["last_time"] - 5e-5) < 1e-9


@pytest.mark.validate
@needs_openfoam
def test_the_run_is_read_back_into_the_results_schema(five_steps, tmp_path):
    from studies.outputs import results, runs
    sc, info, _, run = five_steps
    ds = of_results.build_result(sc, info)
    assert ds.attrs["model"] == "openfoam-tfm" and ds["solids_fraction"].shape == (125, 38)
    assert np.nanmax(ds["solids_fraction"].values) <= 0.66 and np.isfinite(ds["pressure_drop"].values).all()
    results.write_result(ds, tmp_path)
    info.max_courant = run["max_courant"]
    results.write_cost(of_results.cost_record(sc, info, {**run, "max_co": case.MAX_COURANT}, run["steps"], run["dts"]),
                       tmp_path)
    loaded = runs.load_run(tmp_path)
    assert loaded.model == "openfoam-tfm" and loaded.cost["cells"] == info.cells
    from studies.report.compare import compare
    written = compare([str(tmp_path)], [], str(tmp_path / "compare"), warn=lambda line: None)
    assert any(p.name == "table.csv" for p in written)
    assert "openfoam-tfm" in (tmp_path / "compare" / "table.csv").read_text()


def test_the_scenes_own_gmsh_mesh_reads_back_as_the_tfms_triangles():
    """The peer's section is the mesh the TFM runs on (studies.scene.meshing), cell for cell, with the
    scene's inlet facets, two faces (front and back) per cell."""
    from benchmarks.openfoam.section import scene_section
    import ufl
    from meshes import tags
    from meshes.build import build_mesh
    from studies.scene.meshing import geometry_of, mesh_spec_of
    sc = scene()
    bundle = build_mesh(geometry_of(sc), mesh_spec_of(sc))
    cells = bundle.mesh.topology.index_map(2).size_global
    inlet = len(bundle.facet_tags.find(tags.INLET))
    s = scene_section(sc)
    assert len(s.cells) == cells and all(len(c) == 3 for c in s.cells) and np.all(s.areas > 0)
    assert len(s.edges["inlet"]) == inlet and polymesh.build(s, 0.015)[4][-1][2] == 2 * cells
    from dolfinx import fem
    area = fem.assemble_scalar(fem.form(fem.Constant(bundle.mesh, 1.0) * ufl.dx(domain=bundle.mesh)))
    assert np.isclose(s.areas.sum(), area, rtol=1e-12)


def test_a_finished_run_of_another_end_is_refused_not_reused(tmp_path):
    import json
    from benchmarks.tfm_openfoam import kept
    (tmp_path / "result.nc").write_bytes(b"")
    (tmp_path / "run.json").write_text(json.dumps({"simulated_s": 0.1}))
    assert kept(tmp_path, 0.1, log=lambda m: None)["simulated_s"] == 0.1
    with pytest.raises(SceneError, match="--out"):
        kept(tmp_path, 0.2, log=lambda m: None)
    assert kept(tmp_path / "none", 0.2) is None
