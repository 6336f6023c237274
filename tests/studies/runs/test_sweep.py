"""`spoutbed sweep`: the plan, resume after an interruption or a failure (only what is missing runs
again), the index and the combined dataset. Runs are faked (a copy of a synthetic result), never
an engine: the runner is injectable."""
import json
import sys

import pytest
import xarray as xr
from synthetic_bed import synthetic_result, write_run

from studies.runs import sweep
from studies.cli import main
from studies.errors import SceneError

SCENE = "zhao2008-slot"
VARY = ["numerics.mesh_ratio=2,3,4,5"]


@pytest.fixture(scope="module")
def templates(tmp_path_factory):
    """A finished run folder per model, copied by the fake runners."""
    root = tmp_path_factory.mktemp("templates")
    return {m: write_run(root / m, synthetic_result(model=m)) for m in ("tfm", "dem")}


def _jobs(out):
    return sweep.plan(SCENE, [], sweep.parse_vary(VARY), ["tfm", "dem"], out)


class FakeRunner:
    """Writes a synthetic result of the job's scene into its folder; Ctrl-C at call `interrupt_at` (and in every
    later call: the signal reaches every run); jobs named in `fail` leave a checkpoint and no
    result, with exit 1."""

    def __init__(self, interrupt_at=None, fail=()):
        self.interrupt_at, self.fail, self.calls = interrupt_at, set(fail), []

    def __call__(self, job, argv, log_path):
        if argv[0] == "settle":   # the sweep's shared bed: a placeholder file, not counted in calls
            self.settles = getattr(self, "settles", []) + [argv]
            job.out.mkdir(parents=True, exist_ok=True)
            (job.out / "settled.npz").write_bytes(b"bed")
            return 0
        self.calls.append((job.name, argv))
        if self.interrupt_at is not None and len(self.calls) >= self.interrupt_at:
            raise KeyboardInterrupt
        job.out.mkdir(parents=True, exist_ok=True)
        if job.name in self.fail:
            (job.out / "checkpoint.npz").write_bytes(b"partial")
            return 1
        settings = [f"{k}={v}" for k, v in job.settings]
        write_run(job.out, synthetic_result(model=job.model, overrides=settings))
        return 0


def test_plan_names_and_arguments(tmp_path):
    jobs = _jobs(tmp_path)
    assert [j.name for j in jobs][:2] == ["tfm-numerics.mesh_ratio=2", "tfm-numerics.mesh_ratio=3"]
    assert len(jobs) == 8
    argv = jobs[5].argv(SCENE, ["numerics.end_time=1.5"])
    assert argv == ["run", SCENE, "--model", "dem", "--set", "numerics.end_time=1.5", "--set",
                    "numerics.mesh_ratio=3", "--out", str(tmp_path / "dem-numerics.mesh_ratio=3")]


def test_interrupted_and_failed_sweep_resumes_only_what_is_missing(tmp_path):
    """Pass 1 (one at a time): runs 1-3 finish, run 2 of them fails, Ctrl-C at run 4. Pass 2 runs
    the failed one (with --resume, it left a checkpoint) and the five never finished: 6 calls."""
    jobs = _jobs(tmp_path)
    first = FakeRunner(interrupt_at=4, fail={"tfm-numerics.mesh_ratio=3"})
    with pytest.raises(KeyboardInterrupt):
        sweep.run_sweep(jobs, SCENE, [], tmp_path, n_jobs=1, runner=first, log=lambda m: None)
    index = (tmp_path / sweep.INDEX).read_text().splitlines()
    assert index[0].startswith("run [-],model [-],numerics.mesh_ratio [-],status [-],exit code [-],wall time [s]")
    assert sum(",finished," in line for line in index) == 2 and sum(",failed," in line for line in index) == 1
    assert not (tmp_path / sweep.COMBINED).exists()

    second = FakeRunner()
    outcomes = sweep.run_sweep(jobs, SCENE, [], tmp_path, n_jobs=2, runner=second, log=lambda m: None)
    ran = {name for name, _ in second.calls}
    assert ran == {j.name for j in jobs} - {"tfm-numerics.mesh_ratio=2", "tfm-numerics.mesh_ratio=4"}
    resumed = [argv for name, argv in second.calls if name == "tfm-numerics.mesh_ratio=3"][0]
    assert resumed[-1] == "--resume"
    assert all(o.status == "finished" for o in outcomes)

    third = FakeRunner()
    sweep.run_sweep(jobs, SCENE, [], tmp_path, runner=third, log=lambda m: None)
    assert third.calls == []


def test_a_finished_run_of_other_settings_is_refused(tmp_path):
    """The same --out with another --set: the finished runs carry numerics.end_time 2.0, the sweep
    asks for 1.5; refused naming the key, nothing run."""
    jobs = _jobs(tmp_path)[:1]
    sweep.run_sweep(jobs, SCENE, [], tmp_path, runner=FakeRunner(), log=lambda m: None)
    other = sweep.plan(SCENE, ["numerics.end_time=1.5"], sweep.parse_vary(["numerics.mesh_ratio=2"]), ["tfm"],
                       tmp_path)
    runner = FakeRunner()
    with pytest.raises(SceneError, match="numerics.end_time is 2.0, the sweep asks for 1.5"):
        sweep.run_sweep(other, SCENE, ["numerics.end_time=1.5"], tmp_path, runner=runner, log=lambda m: None)
    assert runner.calls == []


def test_combined_dataset_has_a_run_dimension_with_units(tmp_path):
    jobs = _jobs(tmp_path)
    sweep.run_sweep(jobs, SCENE, [], tmp_path, n_jobs=2, runner=FakeRunner(), log=lambda m: None)
    ds = xr.load_dataset(tmp_path / sweep.COMBINED)
    assert ds.sizes["run"] == 8 and list(ds["model"].values).count("dem") == 4
    assert sorted(set(ds["numerics_mesh_ratio"].values)) == [2.0, 3.0, 4.0, 5.0]
    assert ds["solids_velocity_z"].dims == ("run", "z", "x") and ds["solids_velocity_z"].attrs["units"] == "m/s"
    assert ds["wall_s_per_simulated_s"].attrs["units"] == "s/s" and ds["z"].attrs["units"] == "m"
    assert "[geometry]" in str(ds["scene"].values[0])


FAKE = r'''
import json, shutil, sys, pathlib
args = sys.argv[1:]
out = pathlib.Path(args[args.index("--out") + 1]); model = args[args.index("--model") + 1]
with open(sys.argv[0] + ".calls", "a") as f:
    f.write(out.name + "\n")
out.mkdir(parents=True, exist_ok=True)
tpl = pathlib.Path(json.loads(open(sys.argv[0] + ".json").read())[model])
for n in ("result.nc", "run.json"):
    shutil.copy(tpl / n, out / n)
'''


def test_subprocess_runner_with_a_cheap_command(tmp_path, templates):
    """The real subprocess path, two at a time, with a fake `spoutbed run` that copies a template."""
    script = tmp_path / "fake_run.py"
    script.write_text(FAKE)
    (tmp_path / "fake_run.py.json").write_text(json.dumps({m: str(p) for m, p in templates.items()}))
    out = tmp_path / "sweep"
    jobs = sweep.plan(SCENE, [], sweep.parse_vary(["numerics.mesh_ratio=3,4"]), ["tfm", "dem"], out)
    runner = sweep.subprocess_runner([sys.executable, str(script)])
    outcomes = sweep.run_sweep(jobs, SCENE, [], out, n_jobs=2, runner=runner, log=lambda m: None)
    assert [o.status for o in outcomes] == ["finished"] * 4
    assert sorted((tmp_path / "fake_run.py.calls").read_text().split()) == sorted(j.name for j in jobs)
    assert (out / sweep.LOGS / f"{jobs[0].name}.log").exists()


def test_bad_values_are_refused_before_anything_runs(tmp_path, capsys):
    """mesh_ratio 0.5 breaks the DEM rule d_m/d_p >= 1: exit 2, one line naming the key, no folder."""
    out = tmp_path / "out"
    code = main(["sweep", SCENE, "--vary", "numerics.mesh_ratio=0.5,3", "--models", "tfm,dem", "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "numerics.mesh_ratio" in err[0]
    assert not out.exists()
    for bad in (["--vary", "mesh_ratio=2"], ["--vary", "numerics.mesh_ratio="], ["--models", "tfm,lbm"]):
        argv = ["sweep", SCENE, "--vary", "numerics.mesh_ratio=2", "--models", "tfm", "--out", str(out)] + bad
        assert main(argv) == 2 and len(capsys.readouterr().err.strip().splitlines()) == 1
    assert not out.exists()
    with pytest.raises(SceneError, match="twice"):
        sweep.parse_vary(["numerics.mesh_ratio=2", "numerics.mesh_ratio=3"])


def test_the_dem_runs_of_a_mesh_sweep_share_one_settled_bed(tmp_path):
    """A sweep over the gas mesh settles the DEM bed once (with the sweep's --set) and hands it to
    every CFD-DEM run, TFM runs untouched; a second call keeps that bed. A sweep over a key that
    shapes the bed (particles.diameter) lets each run settle its own."""
    runner = FakeRunner()
    sweep.run_sweep(_jobs(tmp_path), SCENE, ["numerics.end_time=1.5"], tmp_path, runner=runner, log=lambda m: None)
    bed = tmp_path / "settle" / "settled.npz"
    assert runner.settles == [["settle", SCENE, "--set", "numerics.end_time=1.5", "--out", str(tmp_path / "settle")]]
    dem = [argv for name, argv in runner.calls if name.startswith("dem-")]
    tfm = [argv for name, argv in runner.calls if name.startswith("tfm-")]
    assert len(dem) == 4 and all(argv[-2:] == ["--settled", str(bed)] for argv in dem)
    assert len(tfm) == 4 and not any("--settled" in argv for argv in tfm)
    again = FakeRunner()
    for run in tmp_path.glob("dem-*"):
        (run / "result.nc").unlink()
    sweep.run_sweep(_jobs(tmp_path), SCENE, ["numerics.end_time=1.5"], tmp_path, runner=again, log=lambda m: None)
    assert not hasattr(again, "settles") and all("--settled" in argv for _, argv in again.calls)
    # the same folder asked for a bed of other particles: refused, nothing run
    other = FakeRunner()
    index = (tmp_path / "sweep.csv").read_text()
    with pytest.raises(SceneError, match="particles.count"):
        sweep.run_sweep(sweep.plan(SCENE, ["particles.count=9000"], sweep.parse_vary(VARY), ["dem"], tmp_path / "x"),
                        SCENE, ["particles.count=9000"], tmp_path, runner=other, log=lambda m: None)
    assert other.calls == [] and (tmp_path / "sweep.csv").read_text() == index
    own = FakeRunner()
    out3 = tmp_path / "own"
    sweep.run_sweep(sweep.plan(SCENE, [], sweep.parse_vary(["particles.diameter=2e-3,2.5e-3"]), ["dem"], out3),
                    SCENE, [], out3, runner=own, log=lambda m: None)
    assert not hasattr(own, "settles") and not any("--settled" in argv for _, argv in own.calls)


def test_a_shared_settle_interrupted_is_said_so_and_resumed(tmp_path):
    """SIGTERM while the sweep settles its shared bed: the settle stops at its checkpoint (exit 143),
    the sweep says so (it said 'failed ...; each CFD-DEM run settles its own bed'), starts no run
    and exits 143; the same command settles again with --resume."""
    import os
    import signal
    import time
    lines, runs = [], []

    def interrupted_settle(job, argv, log_path):
        if argv[0] != "settle":
            runs.append(job.name)
            return 0
        job.out.mkdir(parents=True, exist_ok=True)
        (job.out / "checkpoint.npz").write_bytes(b"settling")
        os.kill(os.getpid(), signal.SIGTERM)       # the sweep's handler takes it (and would pass it on)
        deadline = time.time() + 10
        while not sweep.STOPPING.is_set() and time.time() < deadline:
            time.sleep(0.01)
        return 143
    jobs = sweep.plan(SCENE, [], sweep.parse_vary(VARY), ["dem"], tmp_path)
    with pytest.raises(SystemExit) as exc:
        sweep.run_sweep(jobs, SCENE, [], tmp_path, runner=interrupted_settle, log=lines.append)
    assert exc.value.code == 143 and runs == []
    assert "settle: interrupted at its checkpoint (exit 143); the same command resumes it" in lines
    assert not any("each CFD-DEM run settles its own bed" in line for line in lines)
    again = FakeRunner()
    sweep.run_sweep(jobs, SCENE, [], tmp_path, runner=again, log=lambda m: None)
    assert again.settles == [["settle", SCENE, "--out", str(tmp_path / "settle"), "--resume"]]


def test_no_queued_run_starts_after_a_signal(tmp_path):
    """issue 21: SIGTERM while the first of four runs (one at a time) is running: the run gets it and
    stops (exit 143); the pool thread that takes the next job off the queue before the sweep can
    cancel it starts nothing, so the sweep stops at once (exit 143) with one run tried, and the index
    lists the other three as not run."""
    import os
    import signal
    import time
    calls = []

    def runner(job, argv, log_path):
        calls.append(job.name)
        os.kill(os.getpid(), signal.SIGTERM)      # reaches the sweep's handler, which passes it on
        deadline = time.time() + 10
        while not sweep.STOPPING.is_set() and time.time() < deadline:
            time.sleep(0.01)
        return 143                               # the run stopped at its checkpoint
    jobs = _jobs(tmp_path)[:4]
    with pytest.raises(SystemExit) as exc:
        sweep.run_sweep(jobs, SCENE, [], tmp_path, n_jobs=1, runner=runner, log=lambda m: None)
    assert exc.value.code == 143 and calls == [jobs[0].name]
    index = (tmp_path / sweep.INDEX).read_text()
    assert index.count(",interrupted,143,") == 1 and index.count(",not run,") == 3
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL


def test_the_cost_of_a_resumed_run_is_that_of_the_whole_run(tmp_path):
    """issue 21 item 5: the index's wall time and rate of a run resumed once are run.json's totals
    (total_*: both parts), not those of its last part."""
    job = _jobs(tmp_path)[0]
    job.out.mkdir(parents=True)
    (job.out / "run.json").write_text(json.dumps({"wall_s": 6.3, "wall_s_per_simulated_s": 631.0, "resumed": True,
                                                  "total_wall_s": 578.0, "total_wall_s_per_simulated_s": 289.0}))
    cost = sweep._read_cost(job)
    assert cost["wall_s"] == 578.0 and cost["wall_s_per_simulated_s"] == 289.0


def test_a_finished_run_from_before_a_new_key_is_kept_when_the_sweep_asks_for_its_default(tmp_path):
    """A key added to the schema after a run was made (absent from its stored scene) does not make
    it "another scene" when the sweep asks for the key's default; any other difference still does."""
    import re
    from studies.runs.sweep import Job, check_finished
    from studies.scene.scene import load_scene
    from studies.scene.scene_text import resolved_toml
    ds = synthetic_result()
    old_toml = re.sub(r"(?m)^inlet_schedule = .*\n", "", ds.attrs["scene"])   # as written before the key
    assert "inlet_schedule" not in old_toml and "inlet_schedule" in ds.attrs["scene"]
    ds.attrs["scene"] = old_toml
    write_run(tmp_path / "run", ds)
    same = resolved_toml(load_scene("zhao2008-slot"))
    check_finished(Job("run", "tfm", (), tmp_path / "run", same))          # kept: no error
    other = resolved_toml(load_scene("zhao2008-slot", ["operating.inlet_velocity=20"]))
    with pytest.raises(SceneError, match="operating.inlet_velocity"):
        check_finished(Job("run", "tfm", (), tmp_path / "run", other))
    staircase = resolved_toml(load_scene("zhao2008-slot", ["operating.inlet_schedule=[[0, 0], [1, 1]]"]))
    with pytest.raises(SceneError, match="operating.inlet_schedule"):
        check_finished(Job("run", "tfm", (), tmp_path / "run", staircase))
