"""Measurements to compare runs with: the shipped datasets and a user's CSV file.

Named datasets (package data in studies/data/, provenance and checksums in studies/data/README.md):
- ``yue2020``: Yue et al., Ind. Eng. Chem. Res. 59 (2020) 13810, PIV in the flat-bottomed rectangular
  bed of scene yue2020-rect: particle speed |v| (m/s) against x at H/H0 = 0.15 ... 0.80, H0 = 0.200 m.
- ``seed-reported``: numbers stated in the seeds' text (studies/data/seed_reported_values.csv):
  fountain heights and maximum spout velocity of zhao2008-slot (seed 001 section 4.2), wall times
  (seed 001 section 4.3, seed 002 section 3), seed 003 Table 1.

A user's CSV (`load_csv`) holds one profile; the format is documented in docs/data-format.md:

    # source: Zhao et al. 2008, digitized from their Fig. 5      (optional)
    # at: z/W = 0.2                                             (radial profiles only: z, z/W or H/H0)
    x [mm],v_z [m/s]
    0.0,1.02
    ...

The first column is the coordinate: ``x`` (radial profile at the height ``# at:``) or ``z`` (axial
profile on the spout axis), in m, cm or mm. The second is the quantity with its unit (QUANTITIES).
Anything else is refused with a SceneError naming the file and the rule (exit status 2).
"""
import csv
import importlib.resources
import io
import math
import pathlib
import re
from dataclasses import dataclass, field

import numpy as np

from ..errors import SceneError
from .profiles import LENGTH_UNITS, parse_height

# quantity key: (SI unit, long name, {accepted unit: factor to SI})
QUANTITIES = {
    "v_z": ("m/s", "vertical solids velocity", {"m/s": 1.0, "cm/s": 1e-2, "mm/s": 1e-3}),
    "speed": ("m/s", "solids speed |v|", {"m/s": 1.0, "cm/s": 1e-2, "mm/s": 1e-3}),
    "alpha_s": ("1", "solids volume fraction (hold-up)", {"1": 1.0, "-": 1.0, "%": 1e-2}),
}
COORDINATES = {"x": "horizontal position from the bed axis", "z": "height above the inlet plane"}
YUE_H0 = 0.200   # m, static bed height of the yue2020 measurements (studies/data/yue2020/README.md)
YUE_WIDTH = 0.280  # m, full column width (same README)


@dataclass(frozen=True)
class Profile:
    """One measured profile in SI units: `coord` (m) along `axis` ('x' radial at height `at`,
    'z' axial on x = 0), `values` of `quantity` (QUANTITIES) in `units`."""
    name: str
    quantity: str
    axis: str
    coord: np.ndarray
    values: np.ndarray
    at: tuple | None      # (kind, value) as profiles.parse_height returns, for radial profiles
    source: str

    @property
    def units(self) -> str:
        return QUANTITIES[self.quantity][0]


@dataclass(frozen=True)
class Reported:
    """One number stated in a source: `quantity` ('fountain_height', 'max_velocity', or None for
    the rest), `value` in `unit` (SI where it has one), `text` and `kind` as the source states them."""
    case: str
    quantity: str | None
    value: float
    unit: str
    text: str
    kind: str
    source: str


@dataclass(frozen=True)
class Measurements:
    """A dataset: profiles and reported numbers, with the bed they were measured in (`case`, the
    scene name, and the column `width` in m when known, to refuse comparisons in another bed)."""
    name: str
    profiles: list = field(default_factory=list)
    reported: list = field(default_factory=list)
    case: str | None = None
    width: float | None = None


def _data_file(*parts):
    return importlib.resources.files("studies").joinpath("data", *parts)


# ---- yue2020 -----------------------------------------------------------------------------------

def _read_yue(path_text: str, name: str) -> Profile:
    """One yue2020 file: header ``x,H/H0=0.15``; x in mm; |v_p| in m/s at z = (H/H0) H0."""
    rows = list(csv.reader(io.StringIO(path_text)))
    ratio = float(rows[0][1].split("=")[1])
    data = np.array([[float(a), float(b)] for a, b in rows[1:] if a.strip()])
    order = np.argsort(data[:, 0])
    return Profile(name=f"yue2020 H/H0={ratio:.2f}", quantity="speed", axis="x",
                   coord=data[order, 0] * 1e-3, values=data[order, 1], at=("z", ratio * YUE_H0),
                   source="Yue et al. (2020) Ind. Eng. Chem. Res. 59, 13810, PIV; digitized in the Lethe "
                          f"project ({name})")


def yue2020() -> Measurements:
    """The six yue2020 radial speed profiles, lowest first (z = 0.030 ... 0.160 m)."""
    folder = _data_file("yue2020")
    files = sorted(p for p in folder.iterdir() if p.name.endswith(".csv"))
    return Measurements("yue2020", [_read_yue(p.read_text(), p.name) for p in files],
                        case="yue2020-rect", width=YUE_WIDTH)


# ---- seed-reported -----------------------------------------------------------------------------

_TO_SI = {"mm": (1e-3, "m"), "cm": (1e-2, "m"), "m": (1.0, "m"), "m/s": (1.0, "m/s"),
          "min": (60.0, "s"), "h": (3600.0, "s"), "s": (1.0, "s")}


def _reported_key(text: str):
    if text.startswith("fountain height"):
        return "fountain_height"
    if text.startswith("max time-averaged vertical particle velocity"):
        return "max_velocity"
    return None


def seed_reported() -> Measurements:
    """Rows of seed_reported_values.csv; numeric values converted to SI (mm -> m, min and h -> s).
    Rows holding two numbers (seed 003 Table 1, 'a / b') keep value NaN and their text."""
    rows = csv.DictReader(io.StringIO(_data_file("seed_reported_values.csv").read_text()))
    out = []
    for row in rows:
        factor, unit = _TO_SI.get(row["unit"], (1.0, row["unit"]))
        try:
            value = float(row["value"]) * factor
        except ValueError:
            value, unit = float("nan"), row["unit"]
        out.append(Reported(row["case"], _reported_key(row["quantity"]), value, unit,
                            row["quantity"] + (f" = {row['value']}" if value != value else ""),
                            row["kind"], row["source"]))
    return Measurements("seed-reported", reported=out)


def experimental_reference(measurements: Measurements, case: str, quantity: str):
    """The measured (kind starting 'experiment') value of `quantity` for scene `case`, or None."""
    for r in measurements.reported:
        if r.case == case and r.quantity == quantity and r.kind.startswith("experiment"):
            return r
    return None


NAMED = {"yue2020": yue2020, "seed-reported": seed_reported}


# ---- a user's CSV --------------------------------------------------------------------------------

_HEADER = re.compile(r"\s*([A-Za-z_/|]+)\s*\[\s*([^\]]*?)\s*\]\s*")


def _column(key, cell, allowed):
    """(name, unit) of a header cell ``name [unit]``; `allowed` maps names to accepted units."""
    m = _HEADER.fullmatch(cell)
    if not m or m.group(1) not in allowed:
        names = ", ".join(f"{n} [{'|'.join(u)}]" for n, u in allowed.items())
        raise SceneError(key, f"must be one of {names}", cell.strip())
    name, unit = m.groups()
    if unit not in allowed[name]:
        raise SceneError(key, f"unit of {name} must be one of {', '.join(allowed[name])}", unit)
    return name, unit


def _meta_and_rows(path, text):
    meta, rows = {}, []
    for n, line in enumerate(text.splitlines(), 1):
        if line.startswith("#"):
            k, sep, v = line[1:].partition(":")
            if sep:
                meta[k.strip().lower()] = (n, v.strip())
        elif line.strip():
            rows.append((n, line))
    if not rows:
        raise SceneError(str(path), "holds no header line such as 'x [mm],v_z [m/s]'")
    return meta, rows


def load_csv(path) -> Measurements:
    """One profile from a user's CSV file (format in the module docstring and docs/data-format.md)."""
    path = pathlib.Path(path)
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise SceneError(str(path), f"cannot be read ({exc.__class__.__name__})") from None
    meta, rows = _meta_and_rows(path, text)
    (hline, header), body = rows[0], rows[1:]
    cells = next(csv.reader([header]))
    if len(cells) != 2:
        raise SceneError(f"{path}:{hline}", "header must have two columns, coordinate and quantity, "
                         "e.g. 'x [mm],v_z [m/s]'", header)
    axis, cunit = _column(f"{path}: column 1", cells[0], {c: tuple(LENGTH_UNITS) for c in COORDINATES})
    qty, qunit = _column(f"{path}: column 2", cells[1], {q: tuple(v[2]) for q, v in QUANTITIES.items()})
    values = []
    for n, line in body:
        parts = next(csv.reader([line]))
        try:
            if len(parts) != 2:
                raise ValueError
            pair = (float(parts[0]), float(parts[1]))
        except ValueError:
            raise SceneError(f"{path}:{n}", "must hold two numbers", line) from None
        if not all(math.isfinite(v) for v in pair):
            raise SceneError(f"{path}:{n}", "must hold two finite numbers (nan or inf is no measurement; "
                             "leave the row out)", line)
        values.append(pair)
    if len(values) < 2:
        raise SceneError(str(path), "must hold at least two data rows")
    at = _at(path, meta, axis)
    data = np.array(values)
    order = np.argsort(data[:, 0])
    prof = Profile(name=meta.get("name", (0, path.stem))[1], quantity=qty, axis=axis,
                   coord=data[order, 0] * LENGTH_UNITS[cunit], values=data[order, 1] * QUANTITIES[qty][2][qunit],
                   at=at, source=meta.get("source", (0, str(path)))[1])
    return Measurements(path.stem, [prof])


def _at(path, meta, axis):
    if axis == "z":
        if "at" in meta:
            raise SceneError(f"{path}:{meta['at'][0]}", "an axial profile (first column z) lies on x = 0 "
                             "and takes no '# at:' line")
        return None
    if "at" not in meta:
        raise SceneError(str(path), "a radial profile (first column x) needs a line '# at: z = 0.03 m' "
                         "(or z/W = 0.2, H/H0 = 0.3)")
    n, text = meta["at"]
    try:
        return parse_height(text.replace(" ", ""))
    except SceneError as exc:
        raise SceneError(f"{path}:{n}", exc.rule, text) from None


def load(ref: str) -> Measurements:
    """A named dataset (NAMED) or the path of a user's CSV file."""
    if ref in NAMED:
        return NAMED[ref]()
    if pathlib.Path(ref).is_file():
        return load_csv(ref)
    raise SceneError("--data", f"must be a dataset name ({', '.join(NAMED)}) or a CSV file", ref)
