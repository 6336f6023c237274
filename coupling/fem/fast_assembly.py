"""Matrix assembly of dolfinx forms by their own FFCx kernels called from numba, into a PETSc AIJ
matrix whose value array numpy owns.

dolfinx 0.5 inserts every element matrix through MatSetValuesLocal: for the P2 vector systems of
coupling.gas_vans (10,090 dofs, 144 entries per cell) the insertion costs about as much as the
element kernels themselves. For the interior-facet integral of the TFM Jacobian (the DG0 upwind
flux of tfm.solids_continuity on the mixed space of tfm.solver) dolfinx inserts the whole
(2 x 16) x (2 x 16) mixed element tensor of every facet, and its sparsity pattern couples every
field of neighbouring cells: 553k nonzeros instead of 295k on zhao2008-slot, almost all structural
zeros, which the LU factorisation then carries. Here

1. the sparsity pattern is the union of the element entries of the cell and exterior-facet
   integrals (dolfinx's pattern of those integrals) and, for interior facets, of the declared
   (test sub-space, trial sub-space) blocks only (``facet_blocks``; all entries when not given),
   and the CSR position of every kept element entry is computed once;
2. each call packs the coefficients and constants (dolfinx's own packing, as its assembler does),
   runs the FFCx element kernel of every entity (numba) and keeps the entries of the declared
   blocks;
3. adds them into the value array at the stored positions (skipping the rows and columns of
   Dirichlet dofs, which then get 1 on the diagonal, exactly what dolfinx's assemble_matrix with
   ``bcs`` does), then calls MatAssemblyEnd so that solvers see a new operator. On one numba
   thread, and for small blocks, each element tensor is added as soon as it is computed; large
   blocks on several threads are tabulated in parallel (prange) into a buffer first, then added
   (same sums, same order). Only the element tensors of entities with a Dirichlet column are kept
   (for the lifting of the right-hand side).

The kernel arguments are those of dolfinx's assembler (dolfinx/fem/assemble_matrix_impl.h): for an
interior facet (cell0, facet0, cell1, facet1) of ``form.domains`` the coordinate dofs of both cells
one after the other, both local facet indices, both facet permutations (when the form needs them)
and the packed coefficients of both cells (``pack_coefficients`` rows 2f and 2f+1); the element
tensor has rows [cell0 test dofs, cell1 test dofs] and columns [cell0 trial dofs, cell1 trial dofs].

The first ``assemble()`` checks the result (once, at the coefficients of that call, which in the
TFM solver is a real Newton iterate and not the zero state at construction): the skipped facet
entries must be zero (else ValueError naming the block), and the matrix must equal dolfinx's
assemble_matrix of the same form to round-off on its pattern, dolfinx's extra entries all zero.

Right-hand sides (``FastVector``) the same way, with the Dirichlet lifting b -= A[:, D] g taken
from the element matrices that the matrix assembly has just computed (dolfinx's apply_lifting
recomputes them for every cell touching a Dirichlet dof).

Affine triangles, elements without dof transformations; cell, exterior- and (matrices only)
interior-facet integrals. ``supported(form)`` says whether a form qualifies, and the callers fall
back to dolfinx otherwise. Serial, or, for matrices in dof order (``supported(form,
distributed=True)``), under MPI: each rank then tabulates the entities dolfinx integrates there
(its owned cells and facets) into a local CSR matrix over its owned and ghost dofs, and adds it to a
distributed PETSc matrix (MatSetValuesLocal row by row, PETSc sending the ghost rows to their owners)
whose pattern is dolfinx's, or coupling.fem.facet_block_pattern's with ``facet_blocks``; the
Dirichlet diagonal is set by the owner of the dof only, and the first assembly is checked against
dolfinx by a product with a random vector.
"""
from __future__ import annotations

import ctypes

import cffi
import numba
import numpy as np
from dolfinx import cpp
from dolfinx.fem import set_bc
from dolfinx.fem.petsc import assemble_matrix, create_matrix
from numba import njit, prange
from petsc4py import PETSc

from coupling.fem.facet_block_pattern import facet_block_matrix, product_mismatch

_ffi = cffi.FFI()
# void tabulate_tensor(double* A, const double* w, const double* c, const double* coordinate_dofs,
#                      const int* entity_local_index, const uint8_t* quadrature_permutation)
_KERNEL_TYPE = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p,
                                ctypes.c_void_p, ctypes.c_void_p)
_CELL = cpp.fem.IntegralType.cell
_EXTERIOR_FACET = cpp.fem.IntegralType.exterior_facet
_INTERIOR_FACET = cpp.fem.IntegralType.interior_facet
_UFCX_TYPE = {_CELL: 0, _EXTERIOR_FACET: 1, _INTERIOR_FACET: 2}   # ufcx_integral_type

CHECK_RTOL = 1e-11
"""First-assembly check: |fast - dolfinx| <= CHECK_RTOL max|dolfinx| entry by entry (summation order);
under MPI the same bound on the product with a random vector."""


def _supported(form, rank, kinds, distributed=False) -> bool:
    if (form.mesh.comm.size != 1 and not distributed) or form.rank != rank:
        return False
    if not set(form.integral_types) <= kinds:
        return False
    if any(V.element.needs_dof_transformations for V in form.function_spaces):
        return False
    # affine triangles: three geometry nodes per cell
    return form.mesh.geometry.dofmap.array.size == 3 * _local_cells(form.mesh)


def _local_cells(mesh):
    """Number of the rank's cells, owned and ghost (all cells in serial)."""
    cells = mesh.topology.index_map(mesh.topology.dim)
    return cells.size_local + cells.num_ghosts


def supported(form, distributed=False) -> bool:
    """Whether the bilinear form ``form`` (compiled dolfinx Form) can be assembled by FastMatrix;
    ``distributed``: also under MPI (FastMatrix without ``order`` and ``block``)."""
    return _supported_matrix(form, distributed)


def _supported_matrix(form, distributed):
    """supported(), for FastMatrix itself (tests may replace ``supported`` to force the fallback)."""
    return _supported(form, 2, {_CELL, _EXTERIOR_FACET, _INTERIOR_FACET}, distributed)


def supported_linear(form) -> bool:
    """Whether the linear form ``form`` can be assembled by FastVector (no interior facets)."""
    return _supported(form, 1, {_CELL, _EXTERIOR_FACET})


def _kernels(form, kind):
    """{integral id: ctypes kernel} of one integral type."""
    ufcx = form.ufcx_form
    t = _UFCX_TYPE[kind]
    ids = ufcx.integral_ids(t)
    integrals = ufcx.integrals(t)
    out = {}
    for i in range(ufcx.num_integrals(t)):
        out[int(ids[i])] = _KERNEL_TYPE(int(_ffi.cast("intptr_t", integrals[i].tabulate_tensor_float64)))
    return out


class _Entities:
    """The entities of one integral and the geometric kernel arguments of each (row e): ``cells``
    (n, k) with k = 1 (cell, exterior facet) or 2 (interior facet: both cells), ``local`` (n, k)
    local facet indices (0 for cells), ``perm`` (n, k) facet permutations, ``coords`` (n, 9 k)
    coordinate dofs of the k cells one after the other."""

    def __init__(self, form, kind, iid, kernel, cell_coords):
        self.kind, self.iid, self.kernel = kind, iid, kernel
        if kind == _CELL:   # the owned cells (all in serial) for the integral over the whole mesh
            owned = form.mesh.topology.index_map(form.mesh.topology.dim).size_local
            cells = np.arange(owned) if iid == -1 else np.asarray(form.domains(kind, iid))
            pairs = np.stack([cells, np.zeros_like(cells)], axis=1).reshape(-1, 1, 2)
            k = 1
        else:
            k = 1 if kind == _EXTERIOR_FACET else 2
            pairs = np.asarray(form.domains(kind, iid)).reshape(-1, k, 2)
        self.cells = np.ascontiguousarray(pairs[:, :, 0], dtype=np.int32)
        self.local = np.ascontiguousarray(pairs[:, :, 1], dtype=np.int32)
        self.perm = np.zeros(self.cells.shape, dtype=np.uint8)
        if kind != _CELL and form.needs_facet_permutations:
            topology = form.mesh.topology
            topology.create_entity_permutations()
            perms = np.asarray(topology.get_facet_permutations())
            self.perm[:] = perms[self.cells * 3 + self.local]   # 3 facets per triangle
        self.coords = np.ascontiguousarray(cell_coords[self.cells].reshape(self.cells.shape[0], 9 * k))

    @property
    def size(self):
        return self.cells.shape[0]

    def coefficients(self, packed):
        """The packed coefficients of the entities, one row each (both cells of a facet side by side)."""
        w = np.asarray(packed[(self.kind, self.iid)])
        if w.size == 0:
            return np.zeros((self.size, 1))
        return np.ascontiguousarray(w.reshape(self.size, -1))


def _integrals(form):
    """_Entities of every integral of ``form``."""
    msh = form.mesh
    gdm = msh.geometry.dofmap.array.reshape(-1, 3)
    cell_coords = np.ascontiguousarray(msh.geometry.x[gdm].reshape(-1, 9))
    return [_Entities(form, kind, iid, kernel, cell_coords)
            for kind in sorted(form.integral_types, key=_UFCX_TYPE.get)
            for iid, kernel in _kernels(form, kind).items()]


def _unrolled_dofs(V):
    """(n_cells, dofs per cell x block size) local dofs of V in element order (block-unrolled), for
    the rank's owned and ghost cells."""
    n_cells = _local_cells(V.mesh)
    bs = V.dofmap.index_map_bs
    dm = V.dofmap.list().array.reshape(n_cells, -1).astype(np.int64)
    return (dm[:, :, None] * bs + np.arange(bs)[None, None, :]).reshape(n_cells, -1)


def _subspace_of_dofs(V):
    """Sub-space index of each element dof of the mixed space V (same on every cell, checked)."""
    n_sub = V.element.num_sub_elements
    if n_sub == 0 or V.dofmap.index_map_bs != 1:
        raise ValueError("fast_assembly: facet_blocks needs a mixed function space")
    n_cells = _local_cells(V.mesh)
    dm = V.dofmap.list().array.reshape(n_cells, -1)
    sub = np.full(dm.shape[1], -1)
    for i in range(n_sub):
        sdm = V.sub([i]).dofmap.list().array.reshape(n_cells, -1)
        local = np.array([int(np.flatnonzero(dm[0] == d)[0]) for d in sdm[0]])
        if not np.array_equal(dm[:, local], sdm):
            raise ValueError(f"fast_assembly: sub-space {i} has no fixed place in the element dofs")
        sub[local] = i
    return sub


def _kept_entries(ents, spaces, nd, facet_blocks):
    """Flat indices of the inserted entries of the (nd[0], nd[1]) element tensors: all for cell
    and exterior-facet integrals, and for interior facets those whose (test, trial) sub-spaces are
    declared in ``facet_blocks`` (all when it is None). Also the (test, trial) sub-space of every
    entry (None when all are kept)."""
    if ents.kind != _INTERIOR_FACET or facet_blocks is None:
        return np.arange(nd[0] * nd[1]), None
    sub0, sub1 = (np.tile(_subspace_of_dofs(V), 2) for V in spaces)   # cell0 dofs, then cell1's
    keep = np.zeros((nd[0], nd[1]), dtype=bool)
    for a, b in facet_blocks:
        keep |= (sub0[:, None] == a) & (sub1[None, :] == b)
    blocks = np.stack(np.broadcast_arrays(sub0[:, None], sub1[None, :]), axis=-1).reshape(-1, 2)
    return np.flatnonzero(keep.ravel()), blocks


def _entry_rows_cols(rows, cols, take):
    """Global (row, col) of the kept entries: arrays (n, n_kept)."""
    nc = cols.shape[1]
    return rows[:, take // nc], cols[:, take % nc]


def _pattern(entries, nrow, ncol):
    """CSR (indptr, indices) of the union of the (row, col) entries of all blocks."""
    keys = np.unique(np.concatenate([(r * ncol + c).ravel() for r, c in entries]))
    row, col = keys // ncol, keys % ncol
    return np.searchsorted(row, np.arange(nrow + 1)), col


@njit(cache=True)
def _positions(rows, cols, indptr, indices, bc0, bc1):
    """CSR value positions of the entries (rows[e, k], cols[e, k]); -1 in a Dirichlet row or column
    (bc0/bc1: 1 where a dof is constrained), -2 if not in the pattern (reported by the caller)."""
    pos = np.empty(rows.shape, dtype=np.int64)
    for e in range(rows.shape[0]):
        for k in range(rows.shape[1]):
            row, col = rows[e, k], cols[e, k]
            if bc0[row] or bc1[col]:
                pos[e, k] = -1
                continue
            lo, hi = indptr[row], indptr[row + 1]
            q = lo + np.searchsorted(indices[lo:hi], col)
            pos[e, k] = q if q < hi and indices[q] == col else -2
    return pos


def _tabulate_body(kernel, buf, take, scratch, coeffs, consts, coords, local, perm, e):
    """buf[e] = the kept entries ``take`` of the element tensor of entity e (computed in scratch;
    straight into buf[e] when every entry is kept)."""
    full = take.size == scratch.size
    out = buf[e] if full else scratch
    for k in range(out.size):
        out[k] = 0.0   # the FFCx kernels add to A
    kernel(out.ctypes.data, coeffs[e:e + 1].ctypes.data, consts.ctypes.data, coords[e:e + 1].ctypes.data,
           local[e:e + 1].ctypes.data, perm[e:e + 1].ctypes.data)
    if not full:
        for k in range(take.size):
            buf[e, k] = scratch[take[k]]


_body = njit(inline="always")(_tabulate_body)


_CHUNK = 64
"""Entities per prange iteration of _tabulate_parallel (one scratch tensor allocated per chunk)."""


@njit(parallel=True, cache=True)
def _tabulate_parallel(kernel, buf, take, size, coeffs, consts, coords, local, perm):
    """buf[e] = kept entries of the element tensor (``size`` entries) of entity e, threads over
    chunks of _CHUNK entities."""
    n = buf.shape[0]
    for c in prange((n + _CHUNK - 1) // _CHUNK):
        scratch = np.empty(size)
        for e in range(c * _CHUNK, min(n, (c + 1) * _CHUNK)):
            _body(kernel, buf, take, scratch, coeffs, consts, coords, local, perm, e)


@njit(cache=True)
def _tabulate_serial(kernel, buf, take, size, coeffs, consts, coords, local, perm):
    """_tabulate_parallel on one thread, for the small blocks (P1 forms, facets)."""
    scratch = np.empty(size)
    for e in range(buf.shape[0]):
        _body(kernel, buf, take, scratch, coeffs, consts, coords, local, perm, e)


# Element-tensor entries of a block from which the kernels run on the numba threads: the P2
# vector cell blocks (2,444 x 144 on zhao2008-slot at 4 d_p). Below it (P1 pressure: 2,444 x 9,
# boundary facets: tens of facets) one thread is cheaper than waking the pool, and much cheaper
# when the other core is busy (a parallel region waits for its slowest thread).
PARALLEL_MIN_ENTRIES = 100_000


def _tabulate(ents, buf, take, size, coeffs, consts):
    """Kept element entries of every entity of ``ents`` into buf (n, take.size)."""
    run = _tabulate_parallel if _threaded(buf.shape[0] * size) else _tabulate_serial
    run(ents.kernel, buf, take, size, coeffs, consts, ents.coords, ents.local, ents.perm)


def _threaded(entries):
    """Whether a block of ``entries`` element-tensor entries is tabulated on the numba threads
    (into a buffer, then scattered); otherwise each element tensor is scattered as soon as it is
    computed (_tabulate_scatter: no buffer of all element tensors written and read back, which on
    the P2 predictor of zhao2008-slot is 2.8 MB per assembly)."""
    return entries >= PARALLEL_MIN_ENTRIES and numba.get_num_threads() > 1


@njit(cache=True)
def _tabulate_scatter(kernel, data, pos, take, size, coeffs, consts, coords, local, perm, slot, keep):
    """One thread: for every entity e, its element tensor (kept entries ``take``) added into
    the value array ``data`` at pos[e] (_add_at: the first contribution to a value is assigned)
    and, when slot[e] >= 0, also stored in keep[slot[e]] (the element tensors the Dirichlet
    lifting of the right-hand side needs). The same sums in the same order as _tabulate then
    _scatter."""
    scratch = np.empty(size)
    nnz = data.size
    for e in range(pos.shape[0]):
        for k in range(size):
            scratch[k] = 0.0   # the FFCx kernels add to A
        kernel(scratch.ctypes.data, coeffs[e:e + 1].ctypes.data, consts.ctypes.data, coords[e:e + 1].ctypes.data,
               local[e:e + 1].ctypes.data, perm[e:e + 1].ctypes.data)
        for k in range(take.size):
            _add_at(data, nnz, pos[e, k], scratch[take[k]])
        r = slot[e]
        if r >= 0:
            for k in range(take.size):
                keep[r, k] = scratch[take[k]]


@njit(cache=True)
def _tabulate_scatter_vector(kernel, b, dofs, size, coeffs, consts, coords, local, perm):
    """One thread: b[dofs[e]] += the element vector of entity e, for every entity."""
    scratch = np.empty(size)
    for e in range(dofs.shape[0]):
        for k in range(size):
            scratch[k] = 0.0
        kernel(scratch.ctypes.data, coeffs[e:e + 1].ctypes.data, consts.ctypes.data, coords[e:e + 1].ctypes.data,
               local[e:e + 1].ctypes.data, perm[e:e + 1].ctypes.data)
        for k in range(size):
            b[dofs[e, k]] += scratch[k]


def _lifting(rows, cols, bc1, n_kept):
    """The Dirichlet lifting of one block: (entries, slot, keep, kept) with entries (entity slot,
    kept entry, row, col) of the entries whose column is a Dirichlet dof, slot[e] the row of
    entity e in ``keep`` (-1 when it has no such entry), keep the buffer of those entities'
    element tensors and kept the entities."""
    entries = _lifting_entries(rows, cols, bc1)
    kept = np.unique(entries[:, 0])
    slot = np.full(rows.shape[0], -1, dtype=np.int64)
    slot[kept] = np.arange(kept.size)
    entries[:, 0] = slot[entries[:, 0]]
    return entries, slot, np.zeros((kept.size, n_kept), dtype=PETSc.ScalarType), kept


@njit(cache=True)
def _lifting_entries(rows, cols, bc1):
    """(entity, kept entry, row, col) of the entries whose column is a Dirichlet dof."""
    count = 0
    for e in range(rows.shape[0]):
        for k in range(rows.shape[1]):
            if bc1[cols[e, k]]:
                count += 1
    out = np.empty((count, 4), dtype=np.int64)
    q = 0
    for e in range(rows.shape[0]):
        for k in range(rows.shape[1]):
            if bc1[cols[e, k]]:
                out[q, 0], out[q, 1], out[q, 2], out[q, 3] = e, k, rows[e, k], cols[e, k]
                q += 1
    return out


@njit(cache=True)
def _lift(b, entries, buf, g):
    """b[row] -= A_e[entry] g[col] over the stored entries (dolfinx's apply_lifting, x0 = 0)."""
    for q in range(entries.shape[0]):
        b[entries[q, 2]] -= buf[entries[q, 0], entries[q, 1]] * g[entries[q, 3]]


@njit(cache=True)
def _scatter_vector(b, dofs, buf):
    """b[dofs] += buf (element vectors)."""
    for e in range(dofs.shape[0]):
        for k in range(dofs.shape[1]):
            b[dofs[e, k]] += buf[e, k]


@njit(inline="always")
def _add_at(data, nnz, q, value):
    """The encoded position q of an element entry (FastMatrix._first_contributions): q < 0 a
    Dirichlet row or column (skipped), q >= nnz the first contribution to data[q - nnz] in the
    assembly order (assigned: the value array needs no zeroing pass), else data[q] += value."""
    if q >= nnz:
        data[q - nnz] = value
    elif q >= 0:
        data[q] += value


@njit(cache=True)
def _scatter(data, pos, buf):
    """data[pos] += buf (encoded positions, _add_at)."""
    nnz = data.size
    for e in range(pos.shape[0]):
        for k in range(pos.shape[1]):
            _add_at(data, nnz, pos[e, k], buf[e, k])


class _MatrixBlock:
    """One integral of a bilinear form: its entities, kept entries, their CSR positions and buffer."""

    def __init__(self, ents, take, blocks, rows, cols, size):
        self.ents, self.take, self.blocks, self.size = ents, take, blocks, size
        self.rows, self.cols = rows, cols       # global (row, col) of the kept entries
        self.pos = self.buf = self.lifting = self.slot = self.keep = self.kept = None


class FastMatrix:
    """The PETSc matrix ``A`` of the bilinear form ``form`` with Dirichlet conditions ``bcs``,
    reassembled in place by ``assemble()``.

    ``facet_blocks``: the (test sub-space, trial sub-space) pairs of a mixed space that the
    interior-facet integrals couple, e.g. [(3, 3), (3, 1)]; only these blocks of the facet element
    tensors enter the pattern and the matrix (the first assemble() checks that the others are 0).

    ``order`` (square forms): row and column i of ``A`` is dof order[i] (a permutation), so that a
    solver sees the unknowns in that order (coupling.gas_vans numbers the predictor's from the
    inlet upwards for its Gauss-Seidel sweeps); right-hand sides and solutions stay in dof order
    (gather b[order], scatter x back). None: dof order.

    ``block=2``: the values are stored in block compressed rows of 2x2 blocks (rows and columns
    2I, 2I+1 of the ordered numbering: the two components of a node of a blocked vector space, whose
    pattern is then made of full blocks, checked) for coupling.krylov: ``bsr`` = (indptr,
    indices, values (nnzb, 4) row-major blocks) instead of a PETSc matrix (``A`` is None;
    ``csr_values()`` and ``dof_ordered()`` give the same matrix in CSR form)."""

    def __init__(self, form, bcs, facet_blocks=None, order=None, block=1):
        self.distributed = form.mesh.comm.size > 1
        if not _supported_matrix(form, distributed=order is None and block == 1):
            raise ValueError("fast_assembly: form not supported (parallel with order or block, dof "
                             "transformations or non-affine cells); use dolfinx's assembler")
        self.form, self.bcs = form, bcs
        self.facet_blocks = None if facet_blocks is None else [tuple(b) for b in facet_blocks]
        V0, V1 = form.function_spaces
        dofs0, dofs1 = _unrolled_dofs(V0), _unrolled_dofs(V1)
        self.blocks = []
        for ents in _integrals(form):
            rows, cols = (d[ents.cells].reshape(ents.size, d.shape[1] * ents.cells.shape[1]) for d in (dofs0, dofs1))
            size = rows.shape[1] * cols.shape[1]
            take, blocks = _kept_entries(ents, (V0, V1), (rows.shape[1], cols.shape[1]), self.facet_blocks)
            self.blocks.append(_MatrixBlock(ents, take, blocks, *_entry_rows_cols(rows, cols, take), size))
        nrow, ncol = (V.dofmap.index_map_bs * (V.dofmap.index_map.size_local + V.dofmap.index_map.num_ghosts)
                      for V in (V0, V1))    # the rank's owned and ghost dofs (all in serial)
        self.order, self.rank = self._numbering(order, nrow, ncol)
        self._build_pattern(nrow, ncol)
        self.block = block
        self._to_data = self._block_layout(nrow, ncol) if block != 1 else None
        bc0, bc1 = self._dirichlet_flags(nrow, ncol)
        flags0, flags1 = (bc0, bc1) if order is None else (bc0[self.order], bc1[self.order])
        for blk in self.blocks:
            blk.pos = _positions(self.rank[blk.rows], self.rank[blk.cols], self.indptr, self.indices, flags0, flags1)
            if (blk.pos == -2).any():
                raise RuntimeError("fast_assembly: an element entry is outside the sparsity pattern")
            if self._to_data is not None:
                blk.pos = np.where(blk.pos >= 0, self._to_data[np.maximum(blk.pos, 0)], blk.pos)
            # in dof numbering: the right-hand side is
            blk.lifting, blk.slot, blk.keep, blk.kept = _lifting(blk.rows, blk.cols, bc1, blk.take.size)
        self._first_contributions()
        self.lifting = [(blk.lifting, blk.keep) for blk in self.blocks]
        if self._to_data is not None:
            self.diag = self._to_data[self.diag]
            self.A = None
        elif self.distributed:
            self.A = (create_matrix(form) if self.facet_blocks is None
                      else facet_block_matrix(form, self.facet_blocks))
        else:
            self.A = PETSc.Mat().createAIJWithArrays((nrow, ncol), (self.indptr, self.indices, self.data),
                                                     comm=PETSc.COMM_SELF)
            self.A.assemble()
            self._check_shared()
        self._checked = False

    def _first_contributions(self):
        """Encode the positions so that an assembly needs no zeroing pass over the values: the
        first contribution (in assembly order: blocks, entities, kept entries) to each value is
        marked by + nnz and assigned (_add_at); the values no entry reaches (rows and columns of
        Dirichlet dofs) are listed in ``untouched`` and zeroed. int32 when 2 nnz fits."""
        nnz = self.data.size
        flat = np.concatenate([blk.pos.ravel() for blk in self.blocks]).astype(np.int64)
        live = np.flatnonzero(flat >= 0)
        reached, first = np.unique(flat[live], return_index=True)
        flat[live[first]] += nnz
        self.untouched = np.setdiff1d(np.arange(nnz), reached)
        dtype = np.int32 if 2 * nnz < 2 ** 31 else np.int64   # half the bytes read per assembly
        start = 0
        for blk in self.blocks:
            blk.pos = flat[start:start + blk.pos.size].reshape(blk.pos.shape).astype(dtype)
            start += blk.pos.size

    def _block_layout(self, nrow, ncol):
        """BSR pattern of 2x2 blocks (self.bsr) and the value position of every CSR entry in it."""
        if self.block != 2 or nrow != ncol or nrow % 2:
            raise ValueError("fast_assembly: block layout needs block=2 and a square form of even size")
        rows = np.repeat(np.arange(nrow, dtype=np.int64), np.diff(self.indptr))
        cols = self.indices.astype(np.int64)
        nb = nrow // 2
        keys = (rows // 2) * nb + cols // 2
        unique = np.unique(keys)
        if unique.size * 4 != cols.size:
            raise ValueError("fast_assembly: the pattern is not made of full 2x2 node blocks (block=2 needs "
                             "the two components of a node next to each other in the ordered numbering)")
        bindptr = np.searchsorted(unique // nb, np.arange(nb + 1)).astype(np.int64)
        bindices = (unique % nb).astype(np.int64)
        to_data = 4 * np.searchsorted(unique, keys) + 2 * (rows % 2) + cols % 2
        self.bsr = (bindptr, bindices, self.data.reshape(-1, 4))
        return to_data

    def csr_values(self):
        """The values in CSR order of (indptr, indices) (the ordered numbering)."""
        return self.data if self._to_data is None else self.data[self._to_data]

    @staticmethod
    def _numbering(order, nrow, ncol):
        """(order, rank): row and column i of ``A`` is dof order[i], dof d is row rank[d]."""
        if order is None:
            ident = np.arange(max(nrow, ncol), dtype=np.int64)
            return ident, ident
        order = np.asarray(order, dtype=np.int64)
        if nrow != ncol or order.shape != (nrow,) or not np.array_equal(np.sort(order), np.arange(nrow)):
            raise ValueError("fast_assembly: order must be a permutation of the dofs of a square form")
        rank = np.empty_like(order)
        rank[order] = np.arange(nrow)
        return order, rank

    def dof_ordered(self):
        """The matrix as a PETSc AIJ matrix in dof numbering (``A`` itself without ``order`` and
        ``block``, else a new matrix)."""
        A = self.A
        if A is None:
            n = self.indptr.size - 1
            A = PETSc.Mat().createAIJWithArrays((n, n), (self.indptr, self.indices, self.csr_values().copy()),
                                                comm=PETSc.COMM_SELF)
            A.assemble()
        if np.array_equal(self.rank, np.arange(self.rank.size)):
            return A
        rank = PETSc.IS().createGeneral(self.rank.astype(PETSc.IntType), comm=PETSc.COMM_SELF)
        return A.createSubMatrix(rank, rank)

    def _build_pattern(self, nrow, ncol):
        """CSR pattern: every kept element entry (dolfinx builds its pattern from the same dofs),
        in the rows and columns of ``order``."""
        indptr, col = _pattern([(self.rank[blk.rows], self.rank[blk.cols]) for blk in self.blocks], nrow, ncol)
        self.indptr = np.ascontiguousarray(indptr, dtype=PETSc.IntType)
        self.indices = np.ascontiguousarray(col, dtype=PETSc.IntType)
        self.data = np.zeros(self.indices.size, dtype=PETSc.ScalarType)

    def _dirichlet_flags(self, nrow, ncol):
        """1 on the constrained rows/cols; the positions of the diagonal of the constrained rows."""
        V0, V1 = self.form.function_spaces
        bc0, bc1 = np.zeros(nrow, dtype=np.int8), np.zeros(ncol, dtype=np.int8)
        for bc in self.bcs:
            dofs = bc.dof_indices()[0]
            if V0.contains(bc.function_space):
                bc0[dofs] = 1
            if V1.contains(bc.function_space):
                bc1[dofs] = 1
        diag = []
        owned = V0.dofmap.index_map.size_local * V0.dofmap.index_map_bs   # the owner sets a diagonal
        if V0.contains(V1) and V1.contains(V0):
            for r in self.rank[np.flatnonzero(bc0[:owned])]:
                lo, hi = self.indptr[r], self.indptr[r + 1]
                q = lo + np.searchsorted(self.indices[lo:hi], r)
                if q >= hi or self.indices[q] != r:
                    raise ValueError(f"fast_assembly: no diagonal entry in row {r}")
                diag.append(q)
        self.diag = np.asarray(diag, dtype=np.int64)
        return bc0, bc1

    def _check_shared(self):
        """The matrix must read ``self.data`` (no copy made by petsc4py)."""
        self.data[:] = 0.0
        if self.data.size:
            self.data[0] = 1.0
            self.A.assemble()
            shared = self.A.getValuesCSR()[2][0] == 1.0
            self.data[0] = 0.0
            self.A.assemble()
            if not shared:
                raise RuntimeError("fast_assembly: PETSc copied the value array")

    def assemble(self):
        """Reassemble ``A`` from the current coefficients and constants (checked the first time)."""
        form = self.form
        coeffs = cpp.fem.pack_coefficients(form)
        consts = np.ascontiguousarray(cpp.fem.pack_constants(form))
        if not self._checked:
            self._check_skipped(coeffs, consts)
        self.data[self.untouched] = 0.0   # every other value is assigned by its first contribution
        for blk in self.blocks:
            coefficients, ents = blk.ents.coefficients(coeffs), blk.ents
            if _threaded(ents.size * blk.size):
                if blk.buf is None:
                    blk.buf = np.empty(blk.pos.shape, dtype=PETSc.ScalarType)
                _tabulate(ents, blk.buf, blk.take, blk.size, coefficients, consts)
                _scatter(self.data, blk.pos, blk.buf)
                blk.keep[:] = blk.buf[blk.kept]
            else:
                _tabulate_scatter(ents.kernel, self.data, blk.pos, blk.take, blk.size, coefficients, consts,
                                  ents.coords, ents.local, ents.perm, blk.slot, blk.keep)
        self.data[self.diag] = 1.0
        if self.distributed:
            self.A.zeroEntries()
            self.A.setValuesLocalCSR(self.indptr, self.indices, self.data, addv=PETSc.InsertMode.ADD_VALUES)
        if self.A is not None:
            self.A.assemble()   # MatAssemblyEnd: a new state, so the preconditioner is rebuilt
        if not self._checked:
            self._check_product() if self.distributed else self._check_against_dolfinx()
            self._checked = True
        return self.A

    def _check_product(self):
        """Under MPI: RuntimeError unless A x = A_dolfinx x to CHECK_RTOL for a random x (dolfinx's
        assemble_matrix of the form, its own pattern)."""
        mismatch, scale = product_mismatch(self.A, self.form, self.bcs)
        if not mismatch <= CHECK_RTOL * max(scale, 1e-300):
            raise RuntimeError(f"fast_assembly: A x differs from dolfinx's by {mismatch:.3e} (max |A x| {scale:.3e})")

    def _check_skipped(self, coeffs, consts):
        """ValueError if an undeclared (test, trial) block of a facet tensor has a nonzero entry."""
        for blk in self.blocks:
            if blk.blocks is None:
                continue
            full = np.empty((blk.ents.size, blk.size), dtype=PETSc.ScalarType)
            _tabulate(blk.ents, full, np.arange(blk.size), blk.size, blk.ents.coefficients(coeffs), consts)
            skipped = np.ones(blk.size, dtype=bool)
            skipped[blk.take] = False
            for a, b in sorted({tuple(x) for x in blk.blocks[skipped]}):
                where = skipped & (blk.blocks[:, 0] == a) & (blk.blocks[:, 1] == b)
                worst = float(np.abs(full[:, where]).max(initial=0.0))
                if worst != 0.0:
                    raise ValueError(f"fast_assembly: the interior-facet integral couples test sub-space {a} "
                                     f"to trial sub-space {b} (|entry| up to {worst:.3e}), a block not in "
                                     f"facet_blocks={self.facet_blocks}")

    def _check_against_dolfinx(self):
        """RuntimeError unless A equals dolfinx's assemble_matrix of the form on A's pattern to
        CHECK_RTOL, with dolfinx's entries outside that pattern all zero."""
        ref = assemble_matrix(self.form, bcs=self.bcs)
        ref.assemble()
        rp, rj, rv = ref.getValuesCSR()
        ref.destroy()
        ncol = self.indptr.size - 1 if self.A is None else self.A.getSize()[1]
        ref_keys = self.rank[np.repeat(np.arange(rp.size - 1), np.diff(rp))] * ncol + self.rank[rj]
        sort = np.argsort(ref_keys)
        ref_keys, rv = ref_keys[sort], rv[sort]
        keys = np.repeat(np.arange(self.indptr.size - 1), np.diff(self.indptr)) * ncol + self.indices
        at = np.searchsorted(ref_keys, keys)
        scale = max(float(np.abs(rv).max()), 1e-300) if rv.size else 1.0
        if np.any(at >= ref_keys.size) or np.any(ref_keys[np.minimum(at, ref_keys.size - 1)] != keys):
            mismatch = np.inf
        else:
            extra = np.ones(rv.size, dtype=bool)
            extra[at] = False
            values = self.csr_values() if self.A is None else self.A.getValuesCSR()[2]
            mismatch = max(float(np.abs(values - rv[at]).max(initial=0.0)),
                           float(np.abs(rv[extra]).max(initial=0.0)))
        if not mismatch <= CHECK_RTOL * scale:
            raise RuntimeError(f"fast_assembly: matrix differs from dolfinx's by {mismatch:.3e} "
                               f"(max |entry| {scale:.3e})")


class FastVector:
    """The right-hand side of the linear form ``form``: ``assemble(b)`` writes it into the numpy
    array ``b`` (the local values of a PETSc Vec) and, when ``matrix`` (the FastMatrix of the
    bilinear form, assembled just before) is given, applies its Dirichlet lifting b -= A[:, D] g
    with g the values of ``bcs`` on their dofs. The rows of the Dirichlet dofs are left to
    dolfinx's set_bc, as in dolfinx's own sequence."""

    def __init__(self, form, matrix=None, bcs=()):
        if not supported_linear(form):
            raise ValueError("fast_assembly: linear form not supported; use dolfinx's assembler")
        self.form, self.matrix, self.bcs = form, matrix, list(bcs)
        (V,) = form.function_spaces
        unrolled = _unrolled_dofs(V)
        self.size = V.dofmap.index_map_bs * (V.dofmap.index_map.size_local + V.dofmap.index_map.num_ghosts)
        self.blocks = []
        for ents in _integrals(form):
            dofs = np.ascontiguousarray(unrolled[ents.cells].reshape(ents.size, unrolled.shape[1]))
            buf = np.empty(dofs.shape, dtype=PETSc.ScalarType)
            self.blocks.append((ents, np.arange(dofs.shape[1]), dofs, buf))
        self.g = np.zeros(self.size, dtype=PETSc.ScalarType)

    def assemble(self, b):
        """b[:] = the assembled vector, lifted when a matrix was given."""
        form = self.form
        coeffs = cpp.fem.pack_coefficients(form)
        consts = np.ascontiguousarray(cpp.fem.pack_constants(form))
        b[:] = 0.0
        for ents, take, dofs, buf in self.blocks:
            if _threaded(buf.size):
                _tabulate(ents, buf, take, take.size, ents.coefficients(coeffs), consts)
                _scatter_vector(b, dofs, buf)
            else:
                _tabulate_scatter_vector(ents.kernel, b, dofs, take.size, ents.coefficients(coeffs), consts,
                                         ents.coords, ents.local, ents.perm)
        if self.matrix is not None and self.bcs:
            self.g[:] = 0.0
            set_bc(self.g, self.bcs)
            for entries, buf in self.matrix.lifting:
                _lift(b, entries, buf, self.g)
        return b
