"""The scene keys a settled DEM bed depends on (studies.runs.dem_bed), and their fingerprint.

A sweep settles one bed for all its CFD-DEM runs when none of them varies one of these keys
(studies.runs.sweep); a settling checkpoint resumes only the bed it was started for
(studies.runs.dem_bed): the same values of these keys and the same insertion seed.
"""
import hashlib
import json

BED_KEYS = ("geometry.", "particles.", "walls.", "effects.", "numerics.dt_dem")
"""Scene keys (or key prefixes, ending in a dot) on which the settled DEM bed depends."""


def shapes_bed(key):
    """Whether scene key 'section.key' shapes the settled DEM bed (BED_KEYS)."""
    return any(key == k or (k.endswith(".") and key.startswith(k)) for k in BED_KEYS)


def bed_fingerprint(scene) -> str:
    """Hash of the resolved scene's BED_KEYS values (a whole effect's table under effects.NAME)."""
    from ..scene.scene_text import resolved_table
    kept = {f"{section}.{key}": value for section, table in resolved_table(scene).items()
            for key, value in table.items() if shapes_bed(f"{section}.{key}")}
    return hashlib.sha256(json.dumps(kept, sort_keys=True, default=str).encode()).hexdigest()[:16]
