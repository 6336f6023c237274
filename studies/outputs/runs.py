"""A finished run on disk: ``DIR/result.nc`` (studies/outputs/results.py) and ``DIR/run.json`` (studies/outputs/cost.py).

`load_run` reads both and refuses, as a one-line SceneError naming the file, a folder without a
readable result; `is_finished` is the test a sweep uses to skip a run. The scene a run was made
with is the TOML in the result's ``scene`` attribute; `scene_table` parses it, and the helpers
below read the few keys the studies need (geometry, mesh ratio, bed height H0, column width W).
"""
import json
import pathlib
import tomllib
from dataclasses import dataclass

from ..errors import SceneError
from .results import read_result

RESULT, COST = "result.nc", "run.json"


@dataclass
class Run:
    path: pathlib.Path
    ds: object          # xarray.Dataset following studies/outputs/results.py
    cost: dict          # run.json, {} when the run has none

    @property
    def model(self) -> str:
        return self.ds.attrs["model"]

    @property
    def table(self) -> dict:
        return scene_table(self.ds)

    @property
    def label(self) -> str:
        """Short legend text: model and mesh ratio, e.g. ``DEM d_m/d_p=3``."""
        return f"{self.model.upper()} d_m/d_p={mesh_ratio(self.ds):g}"


def is_finished(out_dir) -> bool:
    """A run is finished when both of its files exist (each is written atomically, so existing
    means complete)."""
    out_dir = pathlib.Path(out_dir)
    return (out_dir / RESULT).is_file() and (out_dir / COST).is_file()


def load_run(out_dir) -> Run:
    """Read a run folder; a missing or unreadable result.nc, or a corrupt run.json, is a SceneError."""
    out_dir = pathlib.Path(out_dir)
    path = out_dir / RESULT
    if not path.is_file():
        raise SceneError(str(path), "is missing: give the folder of a finished `spoutbed run`")
    try:
        ds = read_result(path)
        scene_table(ds)
    except Exception as exc:   # any failure to read a user's file is a refusal, not a traceback
        raise SceneError(str(path), f"is not a readable spoutbed result ({_first_line(exc)})") from None
    cost = {}
    if (out_dir / COST).is_file():
        try:
            cost = json.loads((out_dir / COST).read_text())
        except (ValueError, OSError) as exc:
            raise SceneError(str(out_dir / COST), f"is not valid JSON ({_first_line(exc)})") from None
    return Run(out_dir, ds, cost)


def _first_line(exc) -> str:
    text = str(exc).strip().splitlines()
    return text[0] if text else type(exc).__name__


def scene_table(ds) -> dict:
    """The resolved scene of a result as a TOML table (parsed from ``ds.attrs['scene']``)."""
    return tomllib.loads(ds.attrs["scene"])


def mesh_ratio(ds) -> float:
    """numerics.mesh_ratio d_m/d_p of the run (-)."""
    return float(scene_table(ds).get("numerics", {}).get("mesh_ratio", float("nan")))


def column_width(ds) -> float:
    """W (m): geometry.width of a slot bed, geometry.column_diameter of a conical one."""
    g = scene_table(ds)["geometry"]
    return float(g["width"] if g["family"] == "slot" else g["column_diameter"])


def bed_height(ds) -> float:
    """Static bed height H0 (m): particles.bed_height, or derived from particles.count at
    particles.static_fraction (studies.scene.derived.bed_height_for) when the scene gives only the count."""
    table = scene_table(ds)
    h0 = table.get("particles", {}).get("bed_height")
    if h0 is not None:
        return float(h0)
    from ..scene.derived import bed_height_for
    from ..scene.scene import scene_from_table
    scene = scene_from_table(table)
    return bed_height_for(scene, scene.particles.count, scene.particles.static_fraction)


def is_axisymmetric(ds) -> bool:
    return scene_table(ds)["geometry"]["kind"] == "axisymmetric"
