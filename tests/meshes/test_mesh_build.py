"""build_mesh as a process citizen: repeatable, recovers from gmsh failures, refuses huge meshes, runs under MPI."""

import os
import shutil
import subprocess
import sys
import textwrap

import pytest
from mesh_cases import sensitivity_spec, zhao_slot

import meshes.build
from meshes import MeshSpec, build_mesh


def _cells(bundle):
    return bundle.mesh.topology.index_map(bundle.mesh.topology.dim).size_global


def test_repeated_builds_give_the_same_mesh():
    """gmsh is set up and torn down per call, and the meshers used are deterministic:
    two identical builds in one process give identical cell counts and coordinates."""
    first, second = (build_mesh(zhao_slot("v"), sensitivity_spec(5)) for _ in range(2))
    assert _cells(first) == _cells(second)
    assert (first.mesh.geometry.x == second.mesh.geometry.x).all()


def test_gmsh_failure_is_reported_and_gmsh_recovers(monkeypatch):
    """A failure inside gmsh surfaces as RuntimeError naming the cause; the session is
    finalised, so the next build works."""
    def broken(gmsh, layout, spec):
        raise RuntimeError("boom")

    with monkeypatch.context() as patch:
        patch.setattr(meshes.build, "mesh_layout", broken)
        with pytest.raises(RuntimeError, match="boom"):
            build_mesh(zhao_slot("v"), sensitivity_spec(5))
    assert _cells(build_mesh(zhao_slot("v"), sensitivity_spec(5))) > 0


def test_absurd_resolution_is_refused_before_meshing():
    """1 micron cells in a 0.5 m bed (about 1e11 cells) are refused by the estimate, naming cell_size."""
    with pytest.raises(ValueError, match="^cell_size: about .* cells expected"):
        build_mesh(zhao_slot("v"), MeshSpec(1e-6, 1e-6, 0.03))


MPI_SCRIPT = textwrap.dedent("""
    from mpi4py import MPI
    from meshes import MeshSpec, SlotGeometry, build_mesh, quality_report
    bundle = build_mesh(SlotGeometry(0.152, 0.5, 0.015, 0.009, base="v"), MeshSpec(0.008, 0.003, 0.03))
    report = quality_report(bundle, 2.03e-3)
    if MPI.COMM_WORLD.rank == 0:
        print(MPI.COMM_WORLD.size, report["cells"], report["domain_measure"])
""")


@pytest.mark.skipif(shutil.which("mpirun") is None, reason="needs mpirun")
def test_two_ranks_build_the_serial_mesh(tmp_path):
    """Under mpirun -n 2 (gmsh on rank 0, gmshio distributes) the global cell count and
    the area equal the serial ones."""
    serial = build_mesh(zhao_slot("v"), MeshSpec(0.008, 0.003, 0.03))
    script = tmp_path / "two_ranks.py"
    script.write_text(MPI_SCRIPT)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    done = subprocess.run(["mpirun", "-n", "2", sys.executable, str(script)], env=env,
                          capture_output=True, text=True, timeout=120,
                          cwd=os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
    assert done.returncode == 0, done.stderr[-2000:]
    size, cells, area = done.stdout.split()[-3:]
    assert (int(size), int(cells)) == (2, _cells(serial))
    assert float(area) == pytest.approx(serial.geometry.area(), rel=1e-9)
