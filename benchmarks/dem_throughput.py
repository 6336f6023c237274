"""DEM throughput: settled beds of 2 mm spheres in the box of peers/liggghts_bed.sh, timed over 5000 steps.

Same case as the LIGGGHTS peer: N spheres, d = 2 mm, 2380 kg/m3, 0.15 m x 0.015 m slab with walls on
all six sides, gravity -z, linear spring-dashpot k_n = 1000 N/m (k_t = k_n as LIGGGHTS hooke), e = 0.9,
Coulomb history friction mu = 0.3, dt = 2e-5 s, skin 0.5 mm.

Phase 1 (untimed, cached in $SPOUTBED_BENCH_CACHE): random insertion at 30 % solids, then settling
with the benchmark parameters themselves (as the LIGGGHTS script does) in 1000-step chunks until the
mean translational kinetic energy per particle is below 5e-12 J (the script's criterion), at most
$SPOUTBED_BENCH_SETTLE_STEPS steps (default 150000, 3 s). ``settled=`` reports whether it got there;
an unsettled bed is timed anyway and says so. (Settling at e = 0.3 and dt = 4e-5 s, as an earlier
version did, never settles: with that much explicit damping on beads with five contacts the bed
keeps jittering at about 1e-10 J per particle.)
Phase 2 (timed): 5000 steps with the benchmark parameters from the settled bed; particle-steps/s =
N * steps / wall time, with the process CPU time and the load average of the machine before and
after. As the LIGGGHTS script, 2 timed runs up to 20000 spheres (else 1), the best reported and
every sample printed. The cost per particle-step of all sizes and its spread close the table.

    python benchmarks/dem_throughput.py                 # 16k and 64k, and LIGGGHTS if on PATH
    python benchmarks/dem_throughput.py --sizes 4000 16000 64000 128000 --steps 2000
    python benchmarks/dem_throughput.py --threads 1     # one core (NUMBA_NUM_THREADS is read at import)
    python benchmarks/dem_throughput.py --liggghts      # also run peers/liggghts_bed.sh, print the ratio
    python benchmarks/dem_throughput.py --liggghts --peer-np 1   # the peer on 1 process only
"""
from __future__ import annotations

import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

R, RHO, WX, WY = 1e-3, 2380.0, 0.15, 0.015
PEER = Path(os.environ.get("SPOUTBED_PEERS", str(ROOT / "benchmarks" / "peers"))) / "liggghts_bed.sh"


def box(n):
    from dem.walls import box_planes, make_walls
    hins = n * (4 / 3 * math.pi * R ** 3) / (WX * WY * 0.30)
    h = hins + 0.01
    walls = make_walls(box_planes((0, 0, 0), (WX, WY, h)), domain_min=(-0.01, -0.01, -0.01),
                       domain_max=(WX + 0.01, WY + 0.01, h + 0.01))
    return walls, hins


def config(n, walls, restitution=0.9, dt=2e-5):
    from dem.params import CoulombFriction, DEMConfig, LinearSpringDashpot
    law = LinearSpringDashpot(1000.0, restitution, tangential_stiffness_ratio=1.0, tangential_damping_ratio=1.0)
    return DEMConfig(radii=np.full(n, R), density=RHO, contact=law, dt=dt, friction=CoulombFriction(0.3),
                     walls=walls, skin=0.5e-3)


KE_SETTLED = 5e-12       # J per particle (the LIGGGHTS script's KETOL)
CACHE_VERSION = 2        # the settling procedure of this file (caches of older ones are not reused)


def settled_bed(n, log=print):
    """Positions/velocities of a settled bed of n spheres (cached .npz); (state, history, walls, settled)."""
    from dem.checkpoint import load_checkpoint, save_checkpoint
    from dem.engine import Simulation
    from dem.insertion import insert_random
    from dem.settle import settle
    cache = Path(os.environ.get("SPOUTBED_BENCH_CACHE", Path.home() / ".cache" / "spoutbed" / "bench"))
    path = cache / f"dem_box_bed_v{CACHE_VERSION}_{n}.npz"
    meta = path.with_suffix(".txt")
    walls, hins = box(n)
    if path.exists() and meta.exists():
        st, hist = load_checkpoint(path)
        return st, hist, walls, meta.read_text().strip()
    t0 = time.perf_counter()
    x = insert_random(np.full(n, R), (0, 0, 0), (WX, WY, hins), walls=walls, seed=1)
    sim = Simulation(config(n, walls), x)
    def show(s, steps, ke):
        if steps % 10000 == 0:
            log(f"    settling {n}: {steps} steps, KE/particle {ke:.2e} J, {time.perf_counter() - t0:.0f} s")
    steps, ok, ke = settle(sim, KE_SETTLED, chunk=1000,
                           max_steps=int(os.environ.get("SPOUTBED_BENCH_SETTLE_STEPS", 150_000)), progress=show)
    note = f"settled={ok} ({steps} steps, KE/particle {ke:.2e} J)"
    log(f"  settled {n} spheres: {steps} steps, KE/particle {ke:.2e} J (criterion {KE_SETTLED:g} J), "
        f"settled={ok}, {time.perf_counter() - t0:.0f} s wall")
    save_checkpoint(path, sim)
    meta.write_text(note + "\n")
    st, hist = load_checkpoint(path)
    return st, hist, walls, note


def time_bed(n, steps, repeat=None, log=print):
    """Best particle-steps/s of `repeat` timed runs of `steps` steps from the settled bed (default:
    2 runs up to 20000 spheres, else 1, as the LIGGGHTS script); every sample is printed."""
    from dem.engine import Simulation
    st, hist, walls, note = settled_bed(n, log)
    repeat = repeat or (2 if n <= 20000 else 1)
    best = 0.0
    for rep in range(repeat):
        sim = Simulation.from_state(config(n, walls), st, history={k: np.copy(v) for k, v in hist.items()})
        sim.run(50)                               # warm-up (kernels compiled/loaded, first rebuild)
        b0 = sim.nlist.builds
        load0 = os.getloadavg()[0]
        t0 = time.perf_counter()
        c0 = time.process_time()
        sim.run(steps)
        wall = time.perf_counter() - t0
        cpu = time.process_time() - c0
        rate = n * steps / wall
        contacts = sim.contacts_per_particle()
        log(f"  dem N={n} rep {rep + 1}: {steps} steps in {wall:.2f} s -> {rate:.3e} particle-steps/s, "
            f"{1e9 / rate:.1f} ns per particle-step ({1e9 / rate / max(contacts, 1e-9):.1f} ns per contact; "
            f"process cpu {1e9 * cpu / (n * steps):.1f} ns per particle-step), contacts/particle {contacts:.2f}, "
            f"neighbour builds {sim.nlist.builds - b0}; bed {note}; load {load0:.2f} -> {os.getloadavg()[0]:.2f}")
        best = max(best, rate)
    if repeat > 1:
        log(f"  dem N={n}: best {best:.3e} particle-steps/s ({1e9 / best:.1f} ns per particle-step)")
    return best


def install_liggghts(log=print):
    """apt-get install liggghts openmpi-bin (only as root, only from this benchmark)."""
    if shutil.which("liggghts") is not None or os.geteuid() != 0:
        return
    log("  installing liggghts openmpi-bin with apt-get ...")
    subprocess.run(["apt-get", "install", "-y", "-q", "liggghts", "openmpi-bin"], check=False,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def run_liggghts(n, steps, log=print, np_list=None):
    """Run the peer script; returns {np: rate} parsed from its summary lines."""
    install_liggghts(log)
    if shutil.which("liggghts") is None:
        log("  liggghts not on PATH (as root: apt-get install -y liggghts openmpi-bin); ratio skipped")
        return {}
    env = dict(os.environ, N=str(n), NSTEPS=str(steps))
    if np_list:
        env["NP_LIST"] = " ".join(str(p) for p in np_list)
    log(f"  liggghts N={n}: running {PEER.name} (load {os.getloadavg()[0]:.2f}) ...")
    out = subprocess.run(["bash", str(PEER)], env=env, capture_output=True, text=True)
    for line in out.stdout.splitlines():
        if line.startswith(("settled on", "rep ", "np=")):
            log("    " + line)
    rates = {}
    for line in out.stdout.splitlines():
        m = re.search(r"liggghts_hooke_\S+: ([0-9.e+]+) particle-steps/s \((\d+) (?:processes|core)", line)
        if m:
            rates[int(m.group(2))] = float(m.group(1))
    if not rates:
        log("  liggghts run failed:\n" + out.stdout[-2000:] + out.stderr[-2000:])
    return rates


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[16000, 64000])
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--threads", type=int, default=None, help="numba threads (default: all cores)")
    ap.add_argument("--repeat", type=int, default=None,
                    help="timed runs per size, the best reported (default 2 up to 20000 spheres, else 1)")
    ap.add_argument("--liggghts", action="store_true", help="also run the LIGGGHTS peer and print ratios")
    ap.add_argument("--peer-np", type=int, nargs="+", default=None, metavar="NP",
                    help="LIGGGHTS process counts (default: the script's, 1 and 2)")
    ap.add_argument("--peer-sizes", type=int, nargs="+", default=None, metavar="N",
                    help="sizes to run the peer on (default: all --sizes)")
    args = ap.parse_args(argv)
    import dem.threading_layer  # noqa: F401  (the kernels' OpenMP pool, before numba starts any thread)
    if args.threads:
        import numba
        numba.set_num_threads(args.threads)
    import numba
    print(f"DEM throughput, numba {numba.__version__}, {numba.get_num_threads()} threads "
          f"({numba.config.THREADING_LAYER} layer), {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.2f}")
    rates = {}
    for n in args.sizes:
        rates[n] = time_bed(n, args.steps, args.repeat)
    if len(rates) > 1:
        costs = {n: 1e9 / r for n, r in rates.items()}
        lo, hi = min(costs.values()), max(costs.values())
        print("cost per particle-step (ns): " + ", ".join(f"{n}: {c:.1f}" for n, c in costs.items())
              + f"; spread {100 * (hi - lo) / lo:.0f} % (goal: within 20 %)")
    if args.liggghts:
        for n in (args.peer_sizes or args.sizes):
            peer = run_liggghts(n, args.steps, np_list=args.peer_np)
            for np_, r in sorted(peer.items()):
                mine = f"{rates[n] / r:.2f}" if n in rates else "n/a (not timed here)"
                print(f"  liggghts N={n} np={np_}: {r:.3e} particle-steps/s; ratio dem/liggghts = {mine}")
    return 0


if __name__ == "__main__":
    main()
