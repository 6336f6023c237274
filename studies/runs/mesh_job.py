"""`spoutbed mesh`: build a scene's mesh and write it, its picture and its quality report."""
import time

from meshes.build import build_mesh
from meshes.export import plot_mesh, write_mesh
from meshes.quality import quality_report

from ..outputs import atomic
from ..scene.meshing import geometry_of, mesh_spec_of


def mesh_scene(scene, out_dir, stream=None):
    """Write mesh.xdmf/.h5, mesh.vtu, boundary.vtu, mesh.png and quality.json into out_dir."""
    t0 = time.perf_counter()
    bundle = build_mesh(geometry_of(scene), mesh_spec_of(scene))
    report = quality_report(bundle, scene.particles.diameter)
    report["build_s"] = round(time.perf_counter() - t0, 3)
    report["scene"] = scene.name
    report["units"] = {"h_min": "m", "h_max": "m", "domain_measure": "m2 or m3", "build_s": "s"}
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = dict(write_mesh(bundle, out_dir))
    paths["png"] = out_dir / "mesh.png"
    plot_mesh(bundle, paths["png"], title=f"{scene.name}: d_m/d_p = {scene.numerics.mesh_ratio:g}, "
              f"{report['cells']} cells")
    paths["quality"] = out_dir / "quality.json"
    atomic.write_json(paths["quality"], report)
    print(quality_text(report), file=stream)
    return paths


def quality_text(report) -> str:
    return (f"mesh: {report['cells']} cells, {report['vertices']} vertices ({report['kind']})\n"
            f"  worst quality {report['worst_quality']:.3f}, mean {report['mean_quality']:.3f}\n"
            f"  smallest cell {report['h_min'] * 1e3:.3f} mm = {report['h_min_over_dp']:.2f} d_p, "
            f"largest {report['h_max'] * 1e3:.3f} mm = {report['h_max_over_dp']:.2f} d_p\n"
            f"  domain {report['domain_measure']:.6g} (analytic {report['analytic_measure']:.6g})")
