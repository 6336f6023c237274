"""What a run cost: wall and CPU time, peak memory, and the work done (steps, cells, particles).

`CostMeter` wraps a run; its record is written as ``run.json`` beside ``result.nc``:
wall_s, cpu_s, peak_rss_mb, steps, cells, particles, simulated_s, plus derived rates
(wall per simulated second, cell-steps and particle-steps per second) and the machine.
"""
import os
import platform
import resource
import time
from dataclasses import asdict, dataclass, field


def _cpu_seconds():
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def _peak_rss_mb():
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    kids = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return max(own, kids) / 1024.0  # ru_maxrss is in KiB on Linux


@dataclass
class Cost:
    wall_s: float = 0.0
    cpu_s: float = 0.0
    peak_rss_mb: float = 0.0
    steps: int = 0
    cells: int = 0
    particles: int = 0
    simulated_s: float = 0.0
    extra: dict = field(default_factory=dict)

    def record(self, **context) -> dict:
        rec = asdict(self)
        extra = rec.pop("extra")
        sim = self.simulated_s
        rec["wall_s_per_simulated_s"] = self.wall_s / sim if sim > 0 else None
        rec["cell_steps_per_s"] = self.cells * self.steps / self.wall_s if self.wall_s > 0 else None
        rec["particle_steps_per_s"] = self.particles * self.steps / self.wall_s if self.wall_s > 0 else None
        rec["units"] = {"wall_s": "s", "cpu_s": "s", "peak_rss_mb": "MiB", "simulated_s": "s",
                        "wall_s_per_simulated_s": "s/s", "cell_steps_per_s": "1/s", "particle_steps_per_s": "1/s"}
        rec["machine"] = {"cpus": os.cpu_count(), "platform": platform.platform(),
                          "processor": platform.processor() or platform.machine()}
        rec.update(extra)
        rec.update(context)
        return rec


class CostMeter:
    """``with CostMeter() as cost: ...`` fills cost.wall_s, cpu_s and peak_rss_mb on exit."""

    def __enter__(self) -> Cost:
        self.cost = Cost()
        self._t0, self._c0 = time.perf_counter(), _cpu_seconds()
        return self.cost

    def __exit__(self, *exc):
        self.cost.wall_s = time.perf_counter() - self._t0
        self.cost.cpu_s = _cpu_seconds() - self._c0
        self.cost.peak_rss_mb = _peak_rss_mb()
        return False
