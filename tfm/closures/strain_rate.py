"""Strain rate D(u) and its deviatoric second invariant, planar or axisymmetric."""
import ufl


def strain_rate(u, grad=ufl.grad):
    """D = 1/2 (grad u + grad u^T); ``grad`` the gradient of the coordinates (tfm.form_geometry: 3x3
    with D_thth = u_r/r in axisymmetric forms)."""
    return ufl.sym(grad(u))


def second_invariant_deviatoric(D, trace=None):
    """I_2D = 1/2 dev(D):dev(D) = 1/2 (D:D - (tr D)^2 / 3).

    For a planar 2x2 D the out-of-plane component is zero, so D:D and tr D of the 2x2 tensor are
    those of the 3D tensor; for axisymmetric flow pass the 3x3 tensor (with D_thth = u_r/r).
    ``trace`` overrides tr D (for a D whose trace is known separately)."""
    tr = ufl.tr(D) if trace is None else trace
    return 0.5 * (ufl.inner(D, D) - tr ** 2 / 3.0)
