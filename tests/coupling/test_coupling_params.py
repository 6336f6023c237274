"""coupling.params refusals name the field, on the error as well as in its words."""
import pytest

from coupling.params import CouplingParams, GasParams, VoidFractionParams
from meshes.parameter_fields import ParameterError


@pytest.mark.parametrize("make, owner, field", [
    (lambda: VoidFractionParams(clip_min=1.0), "VoidFractionParams", "clip_min"),
    (lambda: VoidFractionParams(filter_length=0.0), "VoidFractionParams", "filter_length"),
    (lambda: VoidFractionParams(method="cells"), "VoidFractionParams", "method"),
    (lambda: GasParams(rho_g=0.0), "GasParams", "rho_g"),
    (lambda: GasParams(dt_min=1e-2, dt_max=1e-3), "GasParams", "dt_min"),
    (lambda: CouplingParams(substeps=0), "CouplingParams", "substeps"),
])
def test_refusal_names_the_field(make, owner, field):
    with pytest.raises(ParameterError, match=f"{owner}.{field} ") as caught:
        make()
    assert (caught.value.owner, caught.value.field) == (owner, field)


def test_void_fraction_rules_are_the_declared_ones():
    """clip_min in (0, 1) open at both ends, filter_length > 0: the ends themselves are refused, inside is kept."""
    assert VoidFractionParams(clip_min=1e-9).clip_min == 1e-9
    for bad in (0.0, 1.0):
        with pytest.raises(ParameterError, match=r"must lie in \(0.0, 1.0\)"):
            VoidFractionParams(clip_min=bad)
