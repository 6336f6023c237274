"""Progress on long work: a one-line bar with simulated time, steps per second and ETA (stderr)."""
import sys
import time


class Progress:
    """``p = Progress(total_s, label); p.update(t, steps); p.close()``; quiet when not a terminal
    except for a line every `every_s` seconds of wall time."""

    def __init__(self, total, label="run", unit="s", stream=None, every_s=5.0, start=0.0):
        """`start`: where a resumed run starts (the bar shows done/total; rate and ETA count only the
        work of this process, from `start`)."""
        self.total, self.label, self.unit, self.start = total, label, unit, start
        self.stream = stream or sys.stderr
        self.t0 = self.last = time.perf_counter()
        self.every_s = every_s
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()

    def line(self, done, steps):
        wall = time.perf_counter() - self.t0
        frac = min(1.0, done / self.total) if self.total > 0 else 1.0
        span = self.total - self.start
        mine = min(1.0, (done - self.start) / span) if span > 0 else 1.0
        rate = steps / wall if wall > 0 else 0.0
        eta = wall * (1 - mine) / mine if mine > 0 else float("inf")
        bar = "#" * int(30 * frac) + "-" * (30 - int(30 * frac))
        return (f"{self.label} [{bar}] {done:.4g}/{self.total:.4g} {self.unit}  "
                f"{steps} steps  {rate:.1f} steps/s  ETA {eta:.0f} s")

    def update(self, done, steps=0):
        now = time.perf_counter()
        if self.tty:
            self.stream.write("\r" + self.line(done, steps))
            self.stream.flush()
        elif now - self.last >= self.every_s:
            self.stream.write(self.line(done, steps) + "\n")
            self.last = now

    def close(self, done, steps=0):
        self.stream.write(("\r" if self.tty else "") + self.line(done, steps) + "\n")
        self.stream.flush()


def step(n, total, text, stream=None):
    """A numbered step of a multi-step command, e.g. ``[2/3] meshing``."""
    stream = stream or sys.stderr
    stream.write(f"[{n}/{total}] {text}\n")
    stream.flush()
