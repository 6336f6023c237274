"""Paper-style figures (matplotlib, Agg): profile panels with model lines and experimental symbols,
and the cost-against-error plot. Functions take plain arrays and return a Figure; `png_bytes`
renders and closes it. Conventions of the seeds' figures: full lines for simulations, empty
symbols for measurements (seed 001 Figs. 9 and 10 captions), one colour per run across panels.
"""
import io
import warnings
from dataclasses import dataclass, field

import matplotlib
import numpy as np

matplotlib.use("Agg")
# Debian's matplotlib beside the venv's makes pyplot warn about the 3D toolkit, which is not used here.
warnings.filterwarnings("ignore", message="Unable to import Axes3D")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = plt.rcParams["axes.prop_cycle"].by_key()["color"]
MARKERS = "osD^vP*Xh"


@dataclass
class Series:
    label: str
    x: object
    y: object
    colour: int | None = 0   # index into COLOURS; None for black (measurements)
    style: str = "-"
    band: object = None      # half-width of an uncertainty band about the line (same units as y)

    @property
    def rgb(self):
        return "k" if self.colour is None else COLOURS[self.colour % len(COLOURS)]


@dataclass
class Panel:
    title: str
    xlabel: str
    ylabel: str
    lines: list = field(default_factory=list)     # model results: Series drawn as lines
    points: list = field(default_factory=list)    # measurements: Series drawn as empty symbols
    bars: list = field(default_factory=list)      # histograms: Series with x = bin edges, y = fractions
    logx: bool = False
    logy: bool = False
    zero_line: bool = False
    legend: str = "best"


def _draw(ax, panel):
    for s in panel.lines:
        ax.plot(s.x, s.y, s.style, color=s.rgb, label=s.label, lw=1.5)
        if s.band is not None:
            y, b = np.asarray(s.y, float), np.asarray(s.band, float)
            ax.fill_between(np.asarray(s.x, float), y - b, y + b, color=s.rgb, alpha=0.18, lw=0)
    for k, s in enumerate(panel.points):
        ax.plot(s.x, s.y, MARKERS[k % len(MARKERS)], mfc="none", ms=5, color=s.rgb, label=s.label)
    for s in panel.bars:
        edges = s.x
        ax.bar(edges[:-1], s.y, width=edges[1:] - edges[:-1], align="edge", alpha=0.5,
               color=s.rgb, label=s.label)
    if panel.zero_line:
        ax.axhline(0.0, color="0.6", lw=0.8)
    ax.set_xscale("log" if panel.logx else "linear")
    ax.set_yscale("log" if panel.logy else "linear")
    ax.set(title=panel.title, xlabel=panel.xlabel, ylabel=panel.ylabel)
    ax.grid(alpha=0.3)
    if panel.lines or panel.points or panel.bars:
        ax.legend(fontsize=7, loc=panel.legend)


def panels(panel_list, ncols=2, suptitle=""):
    """A grid of panels, titled (a), (b), ... as in the seeds."""
    n = len(panel_list)
    ncols = min(ncols, n)
    nrows = (n + ncols - 1) // ncols
    width, height = 4.6 * ncols, 3.6 * nrows
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, height), squeeze=False)
    # margins fixed in inches (tight_layout was most of the rendering time)
    fig.subplots_adjust(left=0.8 / width, right=1 - 0.15 / width, bottom=0.5 / height, top=1 - 0.35 / height,
                        wspace=0.3, hspace=0.45)
    for k, (ax, panel) in enumerate(zip(axes.flat, panel_list)):
        panel.title = f"({chr(97 + k)}) {panel.title}"
        _draw(ax, panel)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    if suptitle:
        fig.suptitle(suptitle)
    return fig


@dataclass
class CostPanel:
    """One panel of the cost figure: the runs `runs` (indices into the figure's labels and costs) at
    `errors` (same order), the Pareto front `front` (run indices, cheapest first), y label `error_label`."""
    error_label: str
    runs: list
    errors: list
    front: list
    bars: list = None      # half-widths of error bars on the errors (same order), or None


def cost_error(labels, costs, panels, cost_label="wall time per simulated second [s/s]"):
    """Error against cost, one panel per CostPanel, one point per run (the same symbol and colour for
    a run in every panel); the Pareto front drawn as filled symbols joined by a step line, dominated
    runs as empty symbols."""
    fig, axes = plt.subplots(1, len(panels), figsize=(5.5 * len(panels), 4.2), squeeze=False)
    for n, (ax, p) in enumerate(zip(axes.flat, panels)):
        on = set(p.front)
        for k, e in zip(p.runs, p.errors):
            colour = COLOURS[k % len(COLOURS)]
            ax.plot([costs[k]], [e], MARKERS[k % len(MARKERS)], color=colour, ms=7, mfc=colour if k in on else "none",
                    label=labels[k] + (" (Pareto)" if k in on else ""))
            bar = p.bars[p.runs.index(k)] if p.bars is not None else float("nan")
            if np.isfinite(bar):
                ax.errorbar([costs[k]], [e], yerr=[bar], color=colour, capsize=3, lw=1)
        if p.front:
            ax.step([costs[k] for k in p.front], [p.errors[p.runs.index(k)] for k in p.front], where="post",
                    color="k", lw=1, label="Pareto front")
        ax.set_xscale("log")
        measure = p.error_label.rsplit(" [", 1)[0]
        ax.set(xlabel=cost_label, ylabel=p.error_label, title=f"({chr(97 + n)}) cost against {measure}")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def png_bytes(fig, dpi=120) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    plt.close(fig)
    return buf.getvalue()
