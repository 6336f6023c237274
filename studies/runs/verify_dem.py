"""Cases of the ``dem`` verification suite that need a bed of a reference case, not the engine alone:
studies/runs/verify.py adds them to the cases of dem/verification.py (shown as ``dem.NAME``).
Same contract as the engines' modules: ``CASES`` {name: function}, ``SLOW`` (run only when named).
"""
import time

from meshes.verification_record import record


def packing_fraction(n=15950, diameter=2.03e-3, density=2380.0, stiffness=1000.0, restitution=0.9, seed=1):
    """Settled zhao2008-slot bed (15950 spheres of 2.03 mm, V base): bulk packing fraction; the
    acceptance band 0.55-0.64 is its middle 0.595 with a tolerance of 0.045/0.595. Slow (minutes)."""
    from .dem_bed import settle_slot_bed
    t0 = time.perf_counter()
    res = settle_slot_bed(n=n, diameter=diameter, density=density, stiffness=stiffness, restitution=restitution,
                          seed=seed)
    wall = time.perf_counter() - t0
    return [record("packing_fraction_slot", res.packing_fraction, 0.595, "-",
                   f"bulk packing between z = {res.z_range[0]:.3g} and {res.z_range[1]:.3g} m, "
                   f"{res.n} particles, bed height {res.bed_height:.4g} m, settled in {res.steps} steps, "
                   f"{wall:.0f} s wall; band 0.55-0.64", tolerance=0.045 / 0.595),
            record("slot_bed_height", res.bed_height, 0.10, "m", "static bed height (seed 001: 0.10 m)")]


CASES = {"packing_fraction": packing_fraction}
SLOW = {"packing_fraction"}   # run only when named: minutes of settling
