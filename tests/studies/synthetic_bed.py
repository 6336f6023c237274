"""Synthetic results with known answers, built with studies.outputs.results.make_result (never an engine).

On the zhao2008-slot averaging grid (4 mm cells: x = +-2, +-6, ... mm, z = 2, 6, ... mm):
- v_z(x, z) = V(z) f(x), f(x) = clip((R_s - |x|) / w, -1/2, 1), w = 8 mm: flat 1 on |x| <= R_s - w,
  linear through 0 at |x| = R_s (so linear interpolation finds R_s exactly), -1/2 in the annulus;
- V(z) = V_max min(z / z_peak, (H_f - z) / (H_f - z_peak)), clipped below at -0.2 V_max: zero at the
  fountain height H_f, peak V_max at z_peak;
- v_x = (3/4) v_z, so |v| = (5/4) |v_z|;
- alpha_s = 0.05 + 0.55 clip((|x| - 8 mm) / 12 mm, 0, 1) in the bed (z <= H0), 0.05 in the spout above
  it up to solids_top (0.16 m), 0 elsewhere (mid-value 0.325 is reached at |x| = 14 mm);
- Theta = 1e-3 (1 + z) m2/s2 when asked for;
- x_c: the whole pattern moved sideways, |x| read as |x - x_c| (a spout standing off the axis).
"""
import numpy as np

from studies.outputs import results
from studies.scene.scene import load_scene
from studies.scene.scene_text import resolved_toml

W_SPOUT = 0.008


def fields(x, z, v_max=1.0, h_f=0.135, z_peak=0.06, r_s=0.016, h0=0.10, solids_top=0.16, theta=False, x_c=0.0):
    X, Z = np.meshgrid(x, z)
    X = X - x_c
    r_s = r_s(Z) if callable(r_s) else r_s
    f = np.clip((r_s - np.abs(X)) / W_SPOUT, -0.5, 1.0)
    V = v_max * np.maximum(np.minimum(Z / z_peak, (h_f - Z) / (h_f - z_peak)), -0.2)
    vz = V * f
    alpha = np.where(Z <= h0, 0.05 + 0.55 * np.clip((np.abs(X) - 0.008) / 0.012, 0.0, 1.0),
                     np.where((np.abs(X) < 0.02) & (Z <= solids_top), 0.05, 0.0))
    out = {"solids_fraction": alpha, "solids_velocity_z": vz, "solids_velocity_x": 0.75 * vz,
           "gas_velocity_x": np.zeros_like(vz), "gas_velocity_z": 5.0 * vz, "pressure": 1000.0 * (1 - Z)}
    if theta:
        out["granular_temperature"] = 1e-3 * (1.0 + Z)
    return out


def synthetic_result(scene_name="zhao2008-slot", model="tfm", overrides=(), **kw):
    scene = load_scene(scene_name, list(overrides))
    x, z = results.averaging_grid(scene)
    t = np.linspace(0.0, 0.1, 5)
    series = {"pressure_drop": np.full(5, 1200.0), "bed_height": np.full(5, 0.1),
              "particle_kinetic_energy": np.zeros(5)}
    return results.make_result(scene, model, t, x, z, series, fields(x, z, **kw), resolved_toml(scene))


def write_run(out_dir, ds, wall_s_per_sim=100.0, cells=2952, particles=15950):
    """result.nc and run.json as `spoutbed run` leaves them."""
    results.write_result(ds, out_dir)
    results.write_cost({"wall_s": wall_s_per_sim * 0.1, "simulated_s": 0.1, "cells": cells,
                        "particles": particles if ds.attrs["model"] == "dem" else 0,
                        "wall_s_per_simulated_s": wall_s_per_sim}, out_dir)
    return out_dir
