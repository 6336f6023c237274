"""`spoutbed spouting`'s files from a finished staircase run (studies/report/spouting.py)."""
import json
import math

import pytest
from synthetic_bed import synthetic_result, write_run

from studies.errors import SceneError
from studies.report.spouting import analyse, spouting_overrides


def test_files_of_a_staircase_run(tmp_path):
    overrides = [o for o in spouting_overrides([0.1, 0.2, 0.3], hold=0.02, ramp=0.005)
                 if o.startswith("operating.")]
    out = write_run(tmp_path / "run", synthetic_result(overrides=overrides))
    lines = analyse(out)
    for name in ("spouting.csv", "spouting.json", "spouting.png"):
        assert (out / name).stat().st_size > 0
    summary = json.loads((out / "spouting.json").read_text())
    # zhao2008-slot by hand: Mathur & Gishler (1955), and 15,950 glass beads over 152 mm x 15 mm
    d, dc, di, h, rs, rg = 2.03e-3, 0.152, 9e-3, 0.1, 2380.0, 1.225
    mg = d / dc * (di / dc) ** (1 / 3) * math.sqrt(2 * 9.81 * h * (rs - rg) / rg)
    assert summary["mathur_gishler_minimum_spouting_velocity_m_s"] == pytest.approx(mg, rel=1e-12)
    weight = 15950 * rs * math.pi * d ** 3 / 6 * 9.81 / (dc * 0.015)
    assert summary["bed_weight_per_column_area_Pa"] == pytest.approx(weight, rel=1e-12)
    assert summary["holds"] == 5 and "Mathur-Gishler" in lines[1]


def test_a_run_without_a_schedule_is_refused(tmp_path):
    out = write_run(tmp_path / "run", synthetic_result())
    with pytest.raises(SceneError, match="operating.inlet_schedule"):
        analyse(out)


def test_a_tfm_run_weighs_its_own_solids(tmp_path):
    """A TFM run's bed weight is that of the solids it patched (run.json's solids volume), not the
    scene's DEM particle count: 1e-4 m2 per metre of depth over the 15 mm deep, 152 mm wide slot."""
    overrides = [o for o in spouting_overrides([0.1, 0.2, 0.3], hold=0.02, ramp=0.005)
                 if o.startswith("operating.")]
    out = write_run(tmp_path / "run", synthetic_result(overrides=overrides))
    (out / "run.json").write_text(json.dumps({"solids_volume_m2_per_m": {"initial": 1e-4}}))
    analyse(out)
    summary = json.loads((out / "spouting.json").read_text())
    assert summary["bed_weight_per_column_area_Pa"] == pytest.approx(1e-4 * 0.015 * 2380.0 * 9.81 / (0.152 * 0.015),
                                                                     rel=1e-12)
