"""A linear system a(u, v) = L(v) with Dirichlet conditions whose forms are compiled once and whose
matrix and right-hand side are assembled again at every call: the shape of every implicit step of
the project's gases (the CFD-DEM gas's predictor, pressure and correction, coupling.gas_vans; the
k and epsilon equations of both models' k-epsilon gas, coupling.turbulence.k_epsilon_step).

``assemble()`` leaves in ``A`` and ``b`` what dolfinx's sequence gives (assemble_matrix with the
conditions' rows and columns replaced by the identity, assemble_vector, apply_lifting b -= A[:, D] g,
ghost accumulation, set_bc), assembled by coupling.fem.fast_assembly (the forms' own FFCx kernels
called from numba into the matrix's value array; the right-hand side's lifting from the element
matrices the matrix assembly has just computed) where the forms allow it, by dolfinx otherwise.
Both are equal to round-off (fast_assembly checks its first matrix against dolfinx's).
"""
from __future__ import annotations

from dolfinx import fem
from dolfinx.fem.petsc import apply_lifting, assemble_matrix, assemble_vector, create_matrix, create_vector, set_bc
from petsc4py import PETSc

from coupling.fem import fast_assembly
from coupling.fem.jit import JIT_OPTIONS


def compiled(form):
    """fem.form with the project's compiler flags (coupling.fem.jit.JIT_OPTIONS); a compiled Form as is."""
    return form if isinstance(form, fem.FormMetaClass) else fem.form(form, jit_params=JIT_OPTIONS)


class LinearSystem:
    """A and b of the forms ``a``, ``L`` (UFL or compiled) with the DirichletBCs ``bcs``.

    ``fast``: assemble by coupling.fem.fast_assembly when ``supported`` says the forms qualify
    (serial runs; ``fast_matrix`` holds the FastMatrix keywords, e.g. ``order`` and ``block`` of a
    node-blocked matrix); ``self.fast`` is then that FastMatrix, else None. ``matrix_type``: the PETSc type of
    dolfinx's matrix when dolfinx assembles (None: AIJ; "baij" for a blocked vector space)."""

    def __init__(self, a, L, bcs=(), fast=True, matrix_type=None, **fast_matrix):
        self.a, self.L, self.bcs = compiled(a), compiled(L), list(bcs)
        if fast and fast_assembly.supported(self.a):
            self.fast = fast_assembly.FastMatrix(self.a, self.bcs, **fast_matrix)
            self.A = self.fast.A
        else:
            self.fast = None
            self.A = create_matrix(self.a, matrix_type)
        self.fast_b = (fast_assembly.FastVector(self.L, self.fast, self.bcs)
                       if self.fast is not None and fast_assembly.supported_linear(self.L) else None)
        self.b = create_vector(self.L)

    def assemble(self):
        """A and b at the forms' current coefficients (module docstring)."""
        if self.fast is not None:
            self.fast.assemble()
        else:
            self.A.zeroEntries()
            assemble_matrix(self.A, self.a, bcs=self.bcs)
            self.A.assemble()
        if self.fast_b is not None:
            with self.b.localForm() as local:
                self.fast_b.assemble(local.array_w)   # with the lifting of self.fast's element matrices
        else:
            with self.b.localForm() as local:
                local.set(0.0)
            assemble_vector(self.b, self.L)
            apply_lifting(self.b, [self.a], [self.bcs])
        self.b.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        set_bc(self.b, self.bcs)
        return self.A, self.b
