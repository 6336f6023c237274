"""Maps of a run's time-averaged fields on the shared grid (like seed 001 Figs. 7, 8 and 13): solids
fraction with the solids velocity as arrows, vertical solids velocity, gas speed and, when the run
carries it, the granular temperature. Spout (upward core), annulus (dense, downward) and fountain
(dilute cap above the bed) are what the eye should find in a spouting run."""
import numpy as np

from .figures import plt


def _grid_edges(c):
    h = c[1] - c[0] if c.size > 1 else 1.0
    return np.concatenate([c - 0.5 * h, [c[-1] + 0.5 * h]])


def field_maps(ds, title="", z_max=None):
    """A Figure of the averaged fields of one result Dataset (studies.outputs.results schema)."""
    x, z = ds["x"].values, ds["z"].values
    keep = z <= (z_max if z_max is not None else z[-1])
    xe, ze = _grid_edges(x) * 100, _grid_edges(z[keep]) * 100
    alpha = ds["solids_fraction"].values[keep]
    ux, uz = ds["solids_velocity_x"].values[keep], ds["solids_velocity_z"].values[keep]
    gas = np.hypot(ds["gas_velocity_x"].values[keep], ds["gas_velocity_z"].values[keep])
    maps = [("solids fraction\nalpha_s [-]", alpha, "viridis", (0.0, max(0.05, np.nanmax(alpha)))),
            ("solids velocity\nv_z [m/s]", uz, "RdBu_r", (-np.nanmax(np.abs(uz)), np.nanmax(np.abs(uz)))),
            ("gas speed\n|u_g| [m/s]", gas, "magma", (0.0, np.nanmax(gas)))]
    if "granular_temperature" in ds:
        th = ds["granular_temperature"].values[keep]
        maps.append(("granular temperature\nTheta [m2/s2]", th, "inferno", (0.0, np.nanmax(th))))
    aspect = (ze[-1] - ze[0]) / (xe[-1] - xe[0])
    fig, axes = plt.subplots(1, len(maps), figsize=(2.3 * len(maps) + 0.4, min(9.0, 2.0 * aspect + 2.0)),
                             squeeze=False)
    for ax, (label, values, cmap, (lo, hi)) in zip(axes[0], maps):
        im = ax.pcolormesh(xe, ze, values, cmap=cmap, vmin=lo, vmax=hi if hi > lo else lo + 1.0, shading="flat")
        ax.set_aspect("equal")
        ax.set_xlabel("x [cm]")
        ax.set_title(label, fontsize=9)
        bar = fig.colorbar(im, ax=ax, orientation="horizontal", pad=0.12, shrink=0.9)
        bar.ax.locator_params(nbins=4)
    axes[0, 0].set_ylabel("z [cm]")
    dense = np.nan_to_num(alpha) > 0.02
    step = max(1, x.size // 12)
    X, Z = np.meshgrid(x * 100, z[keep] * 100)
    sel = (slice(None, None, step), slice(None, None, step))
    mask = dense[sel]
    axes[0, 0].quiver(X[sel][mask], Z[sel][mask], np.nan_to_num(ux[sel][mask]), np.nan_to_num(uz[sel][mask]),
                      color="w", scale=None, width=0.006)
    window = ds.attrs.get("averaging_window_s")
    when = f", averaged {window[0]:g}-{window[1]:g} s" if window is not None else ""
    fig.suptitle(f"{title or ds.attrs.get('scene_name', '')} ({ds.attrs.get('model', '')}){when}", fontsize=10)
    fig.tight_layout()
    return fig
