"""The snapshots of a run as time series ParaView opens in one go: DIR/snapshots/index.json lists
each snapshot (its number, simulated time and files), and per kind of file:

- VTU (particles, fields, gas): one ParaView collection DIR/snapshots/STEM.pvd lists those files
  with their times (the VTK collection format: <VTKFile type="Collection"><Collection><DataSet
  timestep file/>);
- XDMF (the fields of the TFM, the gas of CFD-DEM): one XDMF file DIR/snapshots/STEM.xdmf holds
  every snapshot as one temporal collection (a Uniform grid per step with its mesh, <Time> and every
  field as an <Attribute>, the layout meshio.xdmf.TimeSeriesReader and ParaView's XDMF readers
  read; each HDF5 dataset's number type and precision declared, so that ParaView reads the doubles
  as doubles). Its data stay in the steps' own HDF5 files (NNNN/STEM.h5, written by dolfinx through
  meshes.export.write_fields_xdmf): the series is XML pointing at them, built anew from the steps
  the index lists, so nothing is appended to a file in place.

All are rewritten, atomically, after every snapshot; on --resume the entries after the
checkpoint's time (snapshots of the interrupted part, written again as the run passes them) go,
from the index and so from every series.
"""
from __future__ import annotations

import copy
import json
import pathlib
import xml.etree.ElementTree as ET
from xml.sax.saxutils import quoteattr

from ..outputs.atomic import write_text

INDEX = "index.json"


class SnapshotIndex:
    def __init__(self, root: pathlib.Path, resumed_at=None):
        self.root = root
        self._parsed = {}   # the steps' XDMF files read so far (xdmf_series)
        path = root / INDEX
        self.entries = json.loads(path.read_text())["snapshots"] if path.exists() else []
        before = len(self.entries)
        if resumed_at is not None:
            self.entries = [e for e in self.entries if e["t"] <= resumed_at * (1 + 1e-12)]
        self.dropped = before - len(self.entries)   # of an interrupted part: the driver rewrites the files

    def add(self, number: int, t: float, files):
        """Record snapshot ``number`` at time ``t`` with its ``files`` (paths under root) and rewrite."""
        names = sorted(str(pathlib.Path(f).relative_to(self.root)) for f in files)
        self.entries = [e for e in self.entries if e["number"] != number]
        self.entries.append({"number": number, "t": float(t), "files": names})
        self.entries.sort(key=lambda e: e["number"])
        self.write()

    def write(self):
        write_text(self.root / INDEX, json.dumps({"units": {"t": "s"}, "snapshots": self.entries}, indent=1) + "\n")
        for stem in sorted({pathlib.Path(f).stem for e in self.entries for f in e["files"] if f.endswith(".xdmf")}):
            steps = [(e["t"], f) for e in self.entries for f in e["files"] if pathlib.Path(f).name == stem + ".xdmf"]
            write_text(self.root / f"{stem}.xdmf", xdmf_series(self.root, stem, steps, self._parsed))
        stems = sorted({pathlib.Path(f).stem for e in self.entries for f in e["files"] if f.endswith(".vtu")})
        for stem in stems:
            rows = [f'    <DataSet timestep="{e["t"]!r}" part="0" file={quoteattr(f)}/>'
                    for e in self.entries for f in e["files"] if pathlib.Path(f).name == stem + ".vtu"]
            write_text(self.root / f"{stem}.pvd", '<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                       "  <Collection>\n" + "\n".join(rows) + "\n  </Collection>\n</VTKFile>\n")


def xdmf_series(root: pathlib.Path, name: str, steps, parsed=None) -> str:
    """The text of one XDMF file holding ``steps`` [(t, path under root of a one-step XDMF file as
    meshes.export.write_fields_xdmf writes it)] as a temporal collection named ``name``: per step
    a Uniform grid with that step's Topology and Geometry, <Time Value=t> and the Attributes of all
    its fields, each HDF5 reference made relative to root (NNNN/STEM.h5:/Function/...). The mesh is
    taken with every step, not once: a run resumed on another number of MPI ranks writes its nodes
    in another order. ``parsed``: a dict kept between calls, {(path, mtime): parsed step}, so that
    each step's file is read once."""
    xdmf = ET.Element("Xdmf", Version="3.0")
    series = ET.SubElement(ET.SubElement(xdmf, "Domain"), "Grid", Name=name, GridType="Collection",
                           CollectionType="Temporal")
    for t, rel in steps:
        if not (root / rel).exists():      # a step's file removed by hand: the series lists the others
            continue
        grid = ET.SubElement(series, "Grid", Name=name, GridType="Uniform")
        mesh, attributes = _one_step(root / rel, {} if parsed is None else parsed)
        grid.extend(mesh)
        ET.SubElement(grid, "Time", Value=repr(float(t)))
        grid.extend(attributes)
        folder = pathlib.PurePosixPath(pathlib.Path(rel).parent.as_posix())
        for item in grid.iter("DataItem"):
            if item.get("Format") == "HDF" and not item.text.strip().startswith("/"):
                item.text = str(folder / item.text.strip())
    ET.indent(xdmf, space="  ")
    return '<?xml version="1.0"?>\n<!DOCTYPE Xdmf SYSTEM "Xdmf.dtd" []>\n' + ET.tostring(xdmf, encoding="unicode") + "\n"


def _one_step(path: pathlib.Path, parsed: dict):
    """([Topology, Geometry], [Attribute of each field]) of a one-step XDMF file of dolfinx (a
    Uniform mesh grid, then one temporal collection per function), copied, with the type of each
    HDF5 dataset declared (read once per file)."""
    key = (str(path), path.stat().st_mtime_ns)
    if key not in parsed:
        parsed[key] = ET.parse(path).getroot().find("Domain")
        _declare_precision(path.parent, parsed[key])
    domain = parsed[key]
    mesh = next(g for g in domain.findall("Grid") if g.get("GridType") == "Uniform")
    parts = [copy.deepcopy(mesh.find(tag)) for tag in ("Topology", "Geometry")]
    attributes = [copy.deepcopy(g.findall("Grid")[-1].find("Attribute"))
                  for g in domain.findall("Grid") if g.get("GridType") == "Collection"]
    return parts, attributes


def _declare_precision(folder: pathlib.Path, element):
    """Declare on every HDF DataItem under ``element`` the number type and precision (bytes per
    number) of its HDF5 dataset. dolfinx writes doubles without saying so, and an XDMF reader must
    then take the XDMF model's defaults, NumberType Float of Precision 4 (xdmf.org, "XDMF Model and
    Format": DataItem): ParaView's readers would turn the fields into single precision (7 digits;
    its Xdmf3 readers keep that unless both attributes are given), while meshio reads the doubles."""
    import h5py
    kinds = {"f": "Float", "i": "Int", "u": "UInt"}
    for item in element.iter("DataItem"):
        file, _, dataset = (item.text or "").strip().partition(":")
        if item.get("Format") == "HDF" and (folder / file).is_file():   # a removed .h5: left as written
            with h5py.File(folder / file, "r") as h5:
                dtype = h5[dataset].dtype
            item.set("NumberType", kinds[dtype.kind])
            item.set("Precision", str(dtype.itemsize))
