"""The jackknife error of quantities derived from a result (studies.analysis.result_jackknife) on synthetic
batched results (tests/studies/synthetic_bed.py): batch k has the synthetic fields with peak spout
velocity V_k. The maximum axial velocity is V c (c: the peak of the shape on the grid, V = 1), linear
in V, so its jackknife error must equal c times the batch-means error of the V_k (Eq. 1 of
studies.outputs.uncertainty, computed here by hand); `compare` then tells two runs whose V differ by many
errors apart ("differ") and two that differ by a fraction of one ("no difference")."""
import numpy as np
import pytest

from studies.analysis import profiles
from studies.outputs import results
from studies.report.compare import difference_rows, summary
from studies.analysis.result_jackknife import derived_with_error
from studies.outputs.runs import load_run
from synthetic_bed import fields, synthetic_result, write_run


def batched(v_batches, weights, model="tfm"):
    """A synthetic result whose fields are the weighted mean of batches of peak velocity v_batches."""
    ds = synthetic_result(model=model)
    x, z = ds["x"].values, ds["z"].values
    batch_fields = {}
    for v in v_batches:
        for name, value in fields(x, z, v_max=v).items():
            batch_fields.setdefault(name, []).append(value)
    w = np.asarray(weights, float)
    mean = {k: np.tensordot(w, np.asarray(v), axes=1) / w.sum() for k, v in batch_fields.items()}
    for k, v in mean.items():
        ds[k] = (ds[k].dims, v, ds[k].attrs)
    ends = np.cumsum(w)
    return results.with_uncertainty(ds, {k: np.asarray(v) for k, v in batch_fields.items()}, w, ends, 0.1)


def by_hand_error(v, w):
    v, w = np.asarray(v, float), np.asarray(w, float)
    mean = np.sum(w * v) / w.sum()
    return np.sqrt(v.size / (v.size - 1) * np.sum(w ** 2 * (v - mean) ** 2)) / w.sum()


@pytest.mark.parametrize("last, rel", [(0.1, 1e-4), (0.05, 0.01)])
def test_jackknife_of_a_linear_quantity_is_the_batch_error(last, rel):
    """Equal batches: the jackknife is Eq. (1) exactly (to the float32 of the stored batches); a
    last batch of half the length: within 1 % of it (the jackknife of a weighted mean is not (1))."""
    rng = np.random.default_rng(0)
    v = 1.0 + 0.05 * rng.normal(size=12)
    w = np.r_[np.full(11, 0.1), last]
    ds = batched(v, w)
    c = profiles.max_spout_velocity(synthetic_result())[0]          # the shape's peak for V = 1
    value, err = derived_with_error(ds, lambda view: {"v": profiles.max_spout_velocity(view)[0]})
    assert value["v"] == pytest.approx(c * np.sum(w * v) / w.sum(), rel=1e-6)
    assert err["v"] == pytest.approx(c * by_hand_error(v, w), rel=rel)
    # the field's own error (result.nc) is the same Eq. (1), point by point
    se = profiles.on_axis(ds, "solids_velocity_z_standard_error").values
    vz = profiles.on_axis(synthetic_result(), "solids_velocity_z").values
    np.testing.assert_allclose(se, np.abs(vz) * by_hand_error(v, w), rtol=1e-9, atol=1e-12)


def test_too_few_batches_give_no_error():
    ds = batched([1.0, 1.1, 0.9], [0.1, 0.1, 0.1])
    _, err = derived_with_error(ds, lambda view: {"v": profiles.max_spout_velocity(view)[0]})
    assert np.isnan(err["v"])


def test_compare_tells_differences_from_noise(tmp_path):
    rng = np.random.default_rng(1)
    noise = 0.02 * rng.normal(size=10)
    w = np.full(10, 0.1)
    runs = {name: load_run(write_run(tmp_path / name, batched(v0 + noise + 0.01 * rng.normal(size=10), w)))
            for name, v0 in (("a", 1.0), ("b", 1.004), ("c", 1.3))}
    rows = [summary(r, []) for r in runs.values()]
    assert all(np.isfinite(r["max_velocity_se"]) and r["max_velocity_se"] > 0 for r in rows)
    verdicts = {(d["run_a"], d["run_b"]): d["verdict"] for d in difference_rows(list(runs), rows)
                if d["quantity"] == "maximum spout velocity"}
    assert verdicts[("a", "b")] == "no difference"
    assert verdicts[("a", "c")] == "differ" and verdicts[("b", "c")] == "differ"
    # a run without batches has no error, and the table says so instead of guessing
    plain = load_run(write_run(tmp_path / "plain", synthetic_result()))
    d = difference_rows(["a", "plain"], [rows[0], summary(plain, [])])
    assert {x["verdict"] for x in d if x["quantity"] == "maximum spout velocity"} == {"no error"}
