"""Run by ParaView's Python (pvpython, Debian's python3-paraview), not by the project's: what
ParaView's own readers make of time series files, printed as one JSON line on stdout.

Usage: pvpython paraview_read.py FILE[:READER] ...  READER is a paraview.simple reader
(XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT, PVDReader); without it, the one ParaView picks for the
file (paraview.simple.OpenDataFile). Per file: the reader's name, its time steps, and at each
step the numbers of points and cells, the bounds and, per point array and per cell array, the range
of each component."""
import json
import sys

from paraview import simple


def reader_of(spec):
    """The reader proxy of FILE[:READER] (the XDMF (2) reader names its property FileNames)."""
    path, _, name = spec.partition(":")
    if not name:
        return simple.OpenDataFile(path)
    key = "FileNames" if name == "XDMFReader" else "FileName"
    return getattr(simple, name)(**{key: [path] if key == "FileNames" else path})


def times_of(reader):
    """The reader's time steps as a list (ParaView gives one step as a bare number, none as [])."""
    values = reader.TimestepValues
    return [values] if isinstance(values, (int, float)) else list(values)


def ranges(arrays):
    """{name: [(min, max) of each component]} of a reader's PointData or CellData."""
    return {name: [list(arrays[name].GetRange(c)) for c in range(arrays[name].GetNumberOfComponents())]
            for name in arrays.keys()}


def read(spec):
    reader = reader_of(spec)
    steps = []
    for t in times_of(reader):
        reader.UpdatePipeline(t)
        info = reader.GetDataInformation()
        steps.append({"t": t, "points": info.GetNumberOfPoints(), "cells": info.GetNumberOfCells(),
                      "bounds": list(info.GetBounds()), "point_arrays": ranges(reader.PointData),
                      "cell_arrays": ranges(reader.CellData)})
    return {"reader": reader.GetXMLName(), "times": times_of(reader), "steps": steps}


print(json.dumps({spec: read(spec) for spec in sys.argv[1:]}))
