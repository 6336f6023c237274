"""The record every verification case returns (dem.verification, coupling.verification,
tfm.verification; shown by studies.runs.verify)."""


def record(name, measured, expected, unit="", note="", tolerance=None):
    """One verification record; rel_error = |measured - expected| / |expected|; tolerance: the
    largest rel_error accepted (None: reported only)."""
    measured, expected = float(measured), float(expected)
    rel = abs(measured - expected) / abs(expected) if expected != 0 else abs(measured)
    return {"name": name, "measured": measured, "expected": expected, "rel_error": rel, "unit": unit,
            "note": note, "tolerance": tolerance}
