"""Matrix assembly of the gas forms by their own FFCx kernels called from numba, into a PETSc
AIJ matrix whose value array numpy owns.

dolfinx 0.5 inserts every element matrix through MatSetValuesLocal: for the P2 vector systems of
coupling.gas_vans (10,090 dofs, 144 entries per cell) the insertion costs about as much as the
element kernels themselves. Here the sparsity pattern is dolfinx's (taken once from a matrix it
assembled), the position of every element entry in the CSR value array is computed once, and each
call only

1. packs the coefficients and constants (dolfinx's own packing, as its assembler does),
2. runs the FFCx element kernel of every cell (numba prange: both cores) and of every exterior
   facet of the form's ds integrals into a buffer,
3. adds the buffer into the value array at the stored positions (skipping the rows and columns of
   Dirichlet dofs, which then get 1 on the diagonal, exactly what dolfinx's assemble_matrix with
   ``bcs`` does), then calls MatAssemblyEnd so that solvers see a new operator.

Right-hand sides (``FastVector``) the same way, with the Dirichlet lifting b -= A[:, D] g taken
from the element matrices that the matrix assembly has just computed (dolfinx's apply_lifting
recomputes them for every cell touching a Dirichlet dof).

Same kernels, same geometry, same Dirichlet treatment: matrix and vector equal dolfinx's to
round-off (summation order; tests/coupling/test_fast_assembly.py). Serial (one MPI rank), affine cells,
elements without dof transformations (Lagrange on triangles), cell and exterior-facet integrals;
``supported(form)`` says whether a form qualifies, and the gas falls back to dolfinx otherwise.
"""
from __future__ import annotations

import ctypes

import cffi
import numpy as np
from dolfinx import cpp
from dolfinx.fem import set_bc
from dolfinx.fem.petsc import assemble_matrix
from numba import njit, prange
from petsc4py import PETSc

_ffi = cffi.FFI()
# void tabulate_tensor(double* A, const double* w, const double* c, const double* coordinate_dofs,
#                      const int* entity_local_index, const uint8_t* quadrature_permutation)
_KERNEL_TYPE = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p,
                                ctypes.c_void_p, ctypes.c_void_p)
_CELL, _EXTERIOR_FACET = cpp.fem.IntegralType.cell, cpp.fem.IntegralType.exterior_facet


def _supported(form, rank) -> bool:
    if form.mesh.comm.size != 1 or form.rank != rank:
        return False
    if not set(form.integral_types) <= {_CELL, _EXTERIOR_FACET}:
        return False
    if any(V.element.needs_dof_transformations for V in form.function_spaces):
        return False
    if form.needs_facet_permutations:
        return False
    # affine triangles: three geometry nodes per cell
    return form.mesh.geometry.dofmap.array.size == 3 * form.mesh.topology.index_map(2).size_local


def supported(form) -> bool:
    """Whether the bilinear form ``form`` (compiled dolfinx Form) can be assembled by FastMatrix."""
    return _supported(form, 2)


def supported_linear(form) -> bool:
    """Whether the linear form ``form`` can be assembled by FastVector."""
    return _supported(form, 1)


def _kernels(form, kind):
    """{integral id: ctypes kernel} of one integral type."""
    ufcx = form.ufcx_form
    t = 0 if kind == _CELL else 1
    ids = ufcx.integral_ids(t)
    integrals = ufcx.integrals(t)
    out = {}
    for i in range(ufcx.num_integrals(t)):
        out[int(ids[i])] = _KERNEL_TYPE(int(_ffi.cast("intptr_t", integrals[i].tabulate_tensor_float64)))
    return out


def _integrals(form, n_cells):
    """(integral type, id, kernel, cells, local facet index) of every integral of ``form``: all
    cells or the tagged ones for a cell integral (local index 0), (cell, local facet) pairs for an
    exterior-facet integral."""
    for kind in form.integral_types:
        for iid, kernel in _kernels(form, kind).items():
            if kind == _CELL:
                cells = np.arange(n_cells, dtype=np.int32) if iid == -1 else \
                    np.ascontiguousarray(form.domains(kind, iid), dtype=np.int32)
                local = np.zeros(cells.size, dtype=np.int32)
            else:
                pairs = np.asarray(form.domains(kind, iid)).reshape(-1, 2)
                cells = np.ascontiguousarray(pairs[:, 0], dtype=np.int32)
                local = np.ascontiguousarray(pairs[:, 1], dtype=np.int32)
            yield kind, iid, kernel, cells, local


@njit(cache=True)
def _positions(cells_dofs0, cells_dofs1, bs0, bs1, indptr, indices, bc0, bc1):
    """CSR value positions (n, nd0 * nd1) of the element entries of the given cells; -1 for the
    entries in a Dirichlet row or column (bc0/bc1: 1 where a dof is constrained)."""
    n, nn0 = cells_dofs0.shape
    nn1 = cells_dofs1.shape[1]
    nd0, nd1 = nn0 * bs0, nn1 * bs1
    pos = np.empty((n, nd0 * nd1), dtype=np.int64)
    for c in range(n):
        for i in range(nn0):
            for k in range(bs0):
                row = cells_dofs0[c, i] * bs0 + k
                lo, hi = indptr[row], indptr[row + 1]
                for j in range(nn1):
                    for m in range(bs1):
                        col = cells_dofs1[c, j] * bs1 + m
                        e = (i * bs0 + k) * nd1 + j * bs1 + m
                        if bc0[row] or bc1[col]:
                            pos[c, e] = -1
                            continue
                        q = lo + np.searchsorted(indices[lo:hi], col)
                        if q >= hi or indices[q] != col:
                            pos[c, e] = -2   # not in the pattern: reported by the caller
                        else:
                            pos[c, e] = q
    return pos


def _tabulate_body(kernel, buf, coeffs, consts, coords, entity, local_index, e, perm):
    for k in range(buf.shape[1]):
        buf[e, k] = 0.0
    kernel(buf[e:e + 1].ctypes.data, coeffs[e:e + 1].ctypes.data, consts.ctypes.data,
           coords[entity[e]:entity[e] + 1].ctypes.data, local_index[e:e + 1].ctypes.data, perm.ctypes.data)


_body = njit(inline="always")(_tabulate_body)


@njit(parallel=True, cache=True)
def _tabulate_parallel(kernel, buf, coeffs, consts, coords, entity, local_index):
    """buf[e] = element tensor of entity e (a cell, or a facet of cell entity[e] with local
    index local_index[e]); coords (n_cells, 9) the cells' coordinate dofs. Threads over e."""
    perm = np.zeros(1, dtype=np.uint8)
    for e in prange(buf.shape[0]):
        _body(kernel, buf, coeffs, consts, coords, entity, local_index, e, perm)


@njit(cache=True)
def _tabulate_serial(kernel, buf, coeffs, consts, coords, entity, local_index):
    """_tabulate_parallel on one thread, for the small blocks (P1 forms, facets)."""
    perm = np.zeros(1, dtype=np.uint8)
    for e in range(buf.shape[0]):
        _body(kernel, buf, coeffs, consts, coords, entity, local_index, e, perm)


# Element-tensor entries of a block from which the kernels run on the numba threads: the P2
# vector cell blocks (2,444 x 144 on zhao2008-slot at 4 d_p). Below it (P1 pressure: 2,444 x 9,
# boundary facets: tens of facets) one thread is cheaper than waking the pool, and much cheaper
# when the other core is busy (a parallel region waits for its slowest thread).
PARALLEL_MIN_ENTRIES = 100_000


def _tabulate(kernel, buf, coeffs, consts, coords, entity, local_index):
    run = _tabulate_parallel if buf.size >= PARALLEL_MIN_ENTRIES else _tabulate_serial
    run(kernel, buf, coeffs, consts, coords, entity, local_index)


@njit(cache=True)
def _lifting_entries(pos_all, cells_dofs0, cells_dofs1, bs0, bs1, bc1):
    """(element, entry, row, col) of the element entries whose column is a Dirichlet dof."""
    n, size = pos_all.shape
    nn0, nn1 = cells_dofs0.shape[1], cells_dofs1.shape[1]
    nd1 = nn1 * bs1
    count = 0
    for c in range(n):
        for j in range(nn1):
            for m in range(bs1):
                if bc1[cells_dofs1[c, j] * bs1 + m]:
                    count += nn0 * bs0
    out = np.empty((count, 4), dtype=np.int64)
    q = 0
    for c in range(n):
        for i in range(nn0):
            for k in range(bs0):
                for j in range(nn1):
                    for m in range(bs1):
                        col = cells_dofs1[c, j] * bs1 + m
                        if bc1[col]:
                            out[q, 0] = c
                            out[q, 1] = (i * bs0 + k) * nd1 + j * bs1 + m
                            out[q, 2] = cells_dofs0[c, i] * bs0 + k
                            out[q, 3] = col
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


@njit(cache=True)
def _scatter(data, pos, buf):
    """data[pos] += buf for the entries that are not Dirichlet-constrained (pos >= 0)."""
    for e in range(pos.shape[0]):
        for k in range(pos.shape[1]):
            p = pos[e, k]
            if p >= 0:
                data[p] += buf[e, k]


class FastMatrix:
    """The PETSc matrix ``A`` of the bilinear form ``form`` with Dirichlet conditions ``bcs``,
    reassembled in place by ``assemble()``."""

    def __init__(self, form, bcs):
        if not supported(form):
            raise ValueError("fast_assembly: form not supported (parallel, interior facets, "
                             "dof transformations or non-affine cells); use dolfinx's assembler")
        self.form, self.bcs = form, bcs
        msh = form.mesh
        V0, V1 = form.function_spaces
        ref = assemble_matrix(form, bcs=bcs)   # dolfinx's matrix: the pattern (and a check)
        ref.assemble()
        indptr, indices, _ = ref.getValuesCSR()
        self.indptr = np.ascontiguousarray(indptr, dtype=PETSc.IntType)
        self.indices = np.ascontiguousarray(indices, dtype=PETSc.IntType)
        self.data = np.zeros(self.indices.size, dtype=PETSc.ScalarType)
        nrow, ncol = ref.getSize()
        ref.destroy()
        bc0, bc1 = np.zeros(nrow, dtype=np.int8), np.zeros(ncol, dtype=np.int8)
        diag = []
        for bc in bcs:
            dofs = bc.dof_indices()[0]
            if V0.contains(bc.function_space):
                bc0[dofs] = 1
            if V1.contains(bc.function_space):
                bc1[dofs] = 1
        if V0.contains(V1) and V1.contains(V0):
            rows = np.flatnonzero(bc0)
            for r in rows:
                lo, hi = self.indptr[r], self.indptr[r + 1]
                q = lo + np.searchsorted(self.indices[lo:hi], r)
                if q >= hi or self.indices[q] != r:
                    raise ValueError(f"fast_assembly: no diagonal entry in row {r}")
                diag.append(q)
        self.diag = np.asarray(diag, dtype=np.int64)
        gdm = msh.geometry.dofmap.array.reshape(-1, 3)
        self.coords = np.ascontiguousarray(msh.geometry.x[gdm].reshape(-1, 9))
        n_cells = gdm.shape[0]
        dm0 = V0.dofmap.list().array.reshape(n_cells, -1)
        dm1 = V1.dofmap.list().array.reshape(n_cells, -1)
        bs0, bs1 = V0.dofmap.index_map_bs, V1.dofmap.index_map_bs
        self.blocks = []   # (integral type, id, kernel, cells, local index, positions, buffer)
        self.lifting = []  # (entries with a Dirichlet column, buffer) per block
        for kind, iid, kernel, cells, local in _integrals(form, n_cells):
            d0, d1 = np.ascontiguousarray(dm0[cells]), np.ascontiguousarray(dm1[cells])
            pos = _positions(d0, d1, bs0, bs1, self.indptr, self.indices, bc0, bc1)
            if (pos == -2).any():
                raise ValueError("fast_assembly: an element entry is outside dolfinx's sparsity pattern")
            buf = np.empty(pos.shape, dtype=PETSc.ScalarType)
            self.blocks.append((kind, iid, kernel, cells, local, pos, buf))
            self.lifting.append((_lifting_entries(pos, d0, d1, bs0, bs1, bc1), buf))
        self.A = PETSc.Mat().createAIJWithArrays((nrow, ncol), (self.indptr, self.indices, self.data),
                                                 comm=PETSc.COMM_SELF)
        self.A.assemble()
        self._check_shared()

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
        """Reassemble ``A`` from the current coefficients and constants."""
        form = self.form
        coeffs = cpp.fem.pack_coefficients(form)
        consts = np.ascontiguousarray(cpp.fem.pack_constants(form))
        self.data[:] = 0.0
        for kind, iid, kernel, cells, local, pos, buf in self.blocks:
            w = np.ascontiguousarray(coeffs[(kind, iid)])
            if w.shape[1] == 0:
                w = np.zeros((buf.shape[0], 1))
            _tabulate(kernel, buf, w, consts, self.coords, cells, local)
            _scatter(self.data, pos, buf)
        self.data[self.diag] = 1.0
        self.A.assemble()   # MatAssemblyEnd: a new state, so the preconditioner is rebuilt
        return self.A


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
        msh = form.mesh
        (V,) = form.function_spaces
        gdm = msh.geometry.dofmap.array.reshape(-1, 3)
        self.coords = np.ascontiguousarray(msh.geometry.x[gdm].reshape(-1, 9))
        n_cells = gdm.shape[0]
        bs = V.dofmap.index_map_bs
        dm = V.dofmap.list().array.reshape(n_cells, -1)
        unrolled = (dm[:, :, None] * bs + np.arange(bs)[None, None, :]).reshape(n_cells, -1)
        self.size = bs * (V.dofmap.index_map.size_local + V.dofmap.index_map.num_ghosts)
        self.blocks = []
        for kind, iid, kernel, cells, local in _integrals(form, n_cells):
            dofs = np.ascontiguousarray(unrolled[cells], dtype=np.int64)
            buf = np.empty(dofs.shape, dtype=PETSc.ScalarType)
            self.blocks.append((kind, iid, kernel, cells, local, dofs, buf))
        self.g = np.zeros(self.size, dtype=PETSc.ScalarType)

    def assemble(self, b):
        """b[:] = the assembled vector, lifted when a matrix was given."""
        form = self.form
        coeffs = cpp.fem.pack_coefficients(form)
        consts = np.ascontiguousarray(cpp.fem.pack_constants(form))
        b[:] = 0.0
        for kind, iid, kernel, cells, local, dofs, buf in self.blocks:
            w = np.ascontiguousarray(coeffs[(kind, iid)])
            if w.shape[1] == 0:
                w = np.zeros((buf.shape[0], 1))
            _tabulate(kernel, buf, w, consts, self.coords, cells, local)
            _scatter_vector(b, dofs, buf)
        if self.matrix is not None and self.bcs:
            self.g[:] = 0.0
            set_bc(self.g, self.bcs)
            for entries, buf in self.matrix.lifting:
                _lift(b, entries, buf, self.g)
        return b

