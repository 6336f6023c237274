"""A PETSc matrix for dolfinx's own assembler (serial or MPI) whose sparsity pattern holds, for the
interior-facet integrals of a form on a mixed space, only the declared (test sub-space, trial
sub-space) blocks.

dolfinx 0.5 builds the pattern of an interior-facet integral on a mixed space from the whole mixed
element tensor of the two cells: for the TFM Jacobian (tfm.solver) every field of a cell is coupled
to every field of its neighbours, though the only facet integral (the upwind flux of the solids
continuity) couples alpha_s rows to alpha_s and u_s columns (553k nonzeros instead of 295k on
zhao2008-slot at d_m/d_p = 4, structural zeros that the LU factorisation then carries). Here the
pattern is

- every (row, column) pair of the dofs of each local cell (owned and ghost: the cell and
  exterior-facet integrals, and the diagonal of every dof), and
- for each interior facet with both cells local, the dofs of the declared sub-spaces of both cells
  (rows of sub-space a, columns of sub-space b, for each (a, b) in ``facet_blocks``);

the matrix ignores insertions outside it (PETSc's MAT_NEW_NONZERO_LOCATIONS false), so dolfinx's
assemble_matrix drops the other facet entries, which the form makes zero. ``check_dropped`` compares
one assembly with dolfinx's full pattern (the serial fast assembly, coupling.fem.fast_assembly,
checks the same entries on its first assembly).
"""
from __future__ import annotations

import numpy as np
from dolfinx import cpp
from dolfinx.fem.petsc import assemble_matrix, create_matrix
from petsc4py import PETSc

CHECK_RTOL = 1e-11
"""check_dropped: max |A_full x - A x| <= CHECK_RTOL max |A_full x| for a random x."""


def facet_block_matrix(form, facet_blocks):
    """The PETSc matrix of the square bilinear ``form`` (compiled, on a mixed space with block size 1)
    with the pattern of the module docstring."""
    V = form.function_spaces[0]
    if V.dofmap.index_map_bs != 1 or form.function_spaces[1] != V:
        raise ValueError("facet_block_matrix: needs a square form on a space of block size 1 (a mixed space)")
    mesh = V.mesh
    tdim = mesh.topology.dim
    index_map = V.dofmap.index_map
    pattern = cpp.la.SparsityPattern(mesh.comm, [index_map, index_map], [1, 1])
    cells = mesh.topology.index_map(tdim)
    n_cells = cells.size_local + cells.num_ghosts
    for k in range(n_cells):
        dofs = V.dofmap.cell_dofs(k)
        pattern.insert(dofs, dofs)
    mesh.topology.create_connectivity(tdim - 1, tdim)
    f2c = mesh.topology.connectivity(tdim - 1, tdim)
    sub_dofs = {i: V.sub([i]).dofmap for i in {s for block in facet_blocks for s in block}}
    for f in range(mesh.topology.index_map(tdim - 1).size_local + mesh.topology.index_map(tdim - 1).num_ghosts):
        pair = f2c.links(f)
        if pair.size != 2:
            continue
        for a, b in facet_blocks:
            rows = np.concatenate([sub_dofs[a].cell_dofs(c) for c in pair]).astype(np.int32)
            cols = np.concatenate([sub_dofs[b].cell_dofs(c) for c in pair]).astype(np.int32)
            pattern.insert(rows, cols)
    pattern.assemble()
    A = cpp.la.petsc.create_matrix(mesh.comm, pattern)   # preallocated, its pattern not yet inserted
    graph = pattern.graph       # local rows (owned first); columns local to the pattern's column map
    offsets = graph.offsets[:index_map.size_local + 1]
    columns = pattern.column_index_map().local_to_global(graph.array[:offsets[-1]].astype(np.int32))
    A.setValuesCSR(offsets.astype(PETSc.IntType), columns.astype(PETSc.IntType),
                   np.zeros(columns.size, dtype=PETSc.ScalarType))   # owned rows, from the ownership start
    A.assemble()
    A.setOption(PETSc.Mat.Option.NEW_NONZERO_LOCATIONS, False)
    return A


def product_mismatch(A, form, bcs):
    """(max |A_ref x - A x|, max |A_ref x|) for a random x, A_ref dolfinx's assemble_matrix of ``form``
    with ``bcs`` on dolfinx's own pattern: how far the assembled ``A`` is from dolfinx's matrix."""
    ref = create_matrix(form)
    assemble_matrix(ref, form, bcs=bcs)
    ref.assemble()
    x = ref.createVecRight()
    x.setRandom(PETSc.Random().create(ref.comm))
    y_ref, y = ref.createVecLeft(), A.createVecLeft()
    ref.mult(x, y_ref)
    A.mult(x, y)
    y.axpy(-1.0, y_ref)
    ref.destroy()
    return y.norm(PETSc.NormType.INFINITY), y_ref.norm(PETSc.NormType.INFINITY)


def check_dropped(A, form, bcs):
    """Raise ValueError unless the assembled ``A`` (this module's pattern) acts as dolfinx's matrix of
    ``form`` on its full pattern: the dropped facet entries were zero (CHECK_RTOL, a random vector)."""
    mismatch, scale = product_mismatch(A, form, bcs)
    if not mismatch <= CHECK_RTOL * max(scale, 1e-300):
        raise ValueError(f"facet_block_matrix: the dropped facet entries are not zero (|A_full x - A x| = "
                         f"{mismatch:.3e}, |A_full x| = {scale:.3e}): the form couples other blocks")
