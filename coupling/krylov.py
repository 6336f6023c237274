"""GMRES with symmetric Gauss-Seidel (Eisenstat's trick) for 2x2-block sparse matrices, in numba.

The gas predictor of coupling.gas_vans (P2 vector velocity, two components per node) is solved
here in serial runs instead of by PETSc: its matrix is stored by coupling.fem.fast_assembly in block
compressed rows (BSR) of 2x2 blocks, one block per pair of nodes, which halves the column indices
a sweep reads; on zhao2008-slot (10,090 unknowns, 56,837 blocks) a product with it takes a third
of the time of PETSc's AIJ product (0.11 against 0.35 ms, one core of a loaded machine).

The method is PETSc's KSPGMRES with PCEISENSTAT (default options, no inode sweeps), written out:

    A = L + D + U   (D the scalar diagonal; L, U the strictly lower and upper parts, within the
                     2x2 diagonal blocks too: the sweeps are point Gauss-Seidel)
    GMRES(restart) on   D (D + L)^{-1} A (D + U)^{-1} y = D (D + L)^{-1} b,   x = (D + U)^{-1} y,

the left and right factors of the SSOR preconditioner M = (D + L) D^{-1} (D + U) applied to A by
Eisenstat's trick: with t = (D + U)^{-1} y, (D + L)^{-1} A t = t + (D + L)^{-1} (y - D t), so one
product costs a backward and a forward sweep over half of A each (one product with A in all),
where applying M^{-1} A takes a product and two sweeps. The residual GMRES minimises and stops
on is therefore PETSc's: r~ = D (D + L)^{-1} (b - A x), relative to ||D (D + L)^{-1} b||_2;
iterations stop when ||r~|| <= rtol ||b~||, the initial guess is x (y = (D + U) x).
Gram-Schmidt is modified (PETSc's default is classical; same iterates up to round-off here),
the least-squares problem is updated by Givens rotations and every restart recomputes r~ from
x; as in PETSc the iteration stops on the residual norm of the recurrence (the true one agrees
to round-off). Exact breakdown (a Krylov space that holds the solution) ends the iteration.
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def _diagonal_positions(indptr, indices):
    """Position of the diagonal block of every block row (-1 if missing)."""
    nb = indptr.size - 1
    dpos = np.full(nb, -1, dtype=np.int32)
    for i in range(nb):
        for k in range(indptr[i], indptr[i + 1]):
            if indices[k] == i:
                dpos[i] = k
    return dpos


@njit(cache=True, inline="always")
def _blocks_times(indices, values, k0, k1, x, s0, s1, sign):
    """(s0, s1) + sign * sum over the blocks k0..k1-1 of a block row of block k times x at its
    column: the one inner loop of every product and sweep below (sign +-1, exact in IEEE)."""
    for k in range(k0, k1):
        j = 2 * indices[k]
        x0 = x[j]
        x1 = x[j + 1]
        s0 += sign * (values[k, 0] * x0 + values[k, 1] * x1)
        s1 += sign * (values[k, 2] * x0 + values[k, 3] * x1)
    return s0, s1


@njit(cache=True)
def bsr2_matvec(indptr, indices, values, x, y):
    """y = A x, A in BSR with 2x2 blocks (values (nnzb, 4), row-major blocks)."""
    for i in range(indptr.size - 1):
        s0, s1 = _blocks_times(indices, values, indptr[i], indptr[i + 1], x, 0.0, 0.0, 1.0)
        y[2 * i] = s0
        y[2 * i + 1] = s1


@njit(cache=True)
def _inverse_diagonal(values, dpos, inv):
    """inv[i] = 1 / the two diagonal entries of block row i (PETSc's SOR multiplies by them too)."""
    for i in range(dpos.size):
        d = dpos[i]
        inv[i, 0] = 1.0 / values[d, 0]
        inv[i, 1] = 1.0 / values[d, 3]


@njit(cache=True)
def _backward(indptr, indices, values, dpos, inv, r, out):
    """out = (D + U)^{-1} r (point backward Gauss-Seidel sweep)."""
    for i in range(indptr.size - 2, -1, -1):
        d = dpos[i]
        s0, s1 = _blocks_times(indices, values, d + 1, indptr[i + 1], out, r[2 * i], r[2 * i + 1], -1.0)
        x1 = s1 * inv[i, 1]
        out[2 * i + 1] = x1
        out[2 * i] = (s0 - values[d, 1] * x1) * inv[i, 0]


@njit(cache=True)
def _forward_scaled(indptr, indices, values, dpos, inv, r, t, z, out):
    """z = (D + L)^{-1} (r - D t) (point forward sweep) and out = D (z + t) (t = 0: the plain
    forward sweep of r, scaled by D)."""
    for i in range(indptr.size - 1):
        d = dpos[i]
        d0 = values[d, 0]
        d1 = values[d, 3]
        s0, s1 = _blocks_times(indices, values, indptr[i], d, z, r[2 * i] - d0 * t[2 * i],
                               r[2 * i + 1] - d1 * t[2 * i + 1], -1.0)
        x0 = s0 * inv[i, 0]
        x1 = (s1 - values[d, 2] * x0) * inv[i, 1]
        z[2 * i] = x0
        z[2 * i + 1] = x1
        out[2 * i] = d0 * (x0 + t[2 * i])
        out[2 * i + 1] = d1 * (x1 + t[2 * i + 1])


@njit(cache=True)
def _upper_product(indptr, indices, values, dpos, x, y):
    """y = (D + U) x."""
    for i in range(indptr.size - 1):
        d = dpos[i]
        s0, s1 = _blocks_times(indices, values, d + 1, indptr[i + 1], x,
                               values[d, 0] * x[2 * i] + values[d, 1] * x[2 * i + 1], values[d, 3] * x[2 * i + 1], 1.0)
        y[2 * i] = s0
        y[2 * i + 1] = s1


@njit(cache=True)
def _dot(a, b):
    s = 0.0
    for i in range(a.size):
        s += a[i] * b[i]
    return s


@njit(cache=True)
def _residual(indptr, indices, values, dpos, inv, b, x, zero, r, z, out):
    """out = D (D + L)^{-1} (b - A x) (r, z: work)."""
    bsr2_matvec(indptr, indices, values, x, r)
    for i in range(r.size):
        r[i] = b[i] - r[i]
    _forward_scaled(indptr, indices, values, dpos, inv, r, zero, z, out)


@njit(cache=True)
def _gmres(indptr, indices, values, dpos, b, x, rtol, maxit, V, H, work):
    """GMRES(restart = V.shape[0] - 1) on the Eisenstat system (module docstring); x in/out.
    Returns (iterations, ||r~|| / ||b~||)."""
    n = b.size
    m = V.shape[0] - 1
    zero, t, z, r, y, bt = work[0], work[1], work[2], work[3], work[4], work[5]
    cs, sn, g = np.empty(m), np.empty(m), np.empty(m + 1)
    dinv = np.empty((dpos.size, 2))
    _inverse_diagonal(values, dpos, dinv)
    zero[:] = 0.0
    _forward_scaled(indptr, indices, values, dpos, dinv, b, zero, z, bt)
    bnorm = np.sqrt(_dot(bt, bt))
    if bnorm == 0.0:
        x[:] = 0.0
        return 0, 0.0
    _upper_product(indptr, indices, values, dpos, x, y)
    _residual(indptr, indices, values, dpos, dinv, b, x, zero, r, z, V[0])
    beta = np.sqrt(_dot(V[0], V[0]))
    its = 0
    while beta > rtol * bnorm and its < maxit:
        inv = 1.0 / beta
        for i in range(n):
            V[0, i] *= inv
        g[:] = 0.0
        g[0] = beta
        k_done = 0
        for k in range(m):
            w = V[k + 1]
            _backward(indptr, indices, values, dpos, dinv, V[k], t)          # t = (D + U)^{-1} v
            _forward_scaled(indptr, indices, values, dpos, dinv, V[k], t, z, w)   # w = D [t + (D + L)^{-1} (v - D t)]
            h = _dot(w, V[0])                                          # modified Gram-Schmidt,
            for j in range(k + 1):                                     # each update fused with the
                H[j, k] = h                                            # next dot (then the norm)
                vj = V[j]
                vn = V[j + 1] if j < k else w
                acc = 0.0
                for i in range(n):
                    wi = w[i] - h * vj[i]
                    w[i] = wi
                    acc += wi * vn[i]
                h = acc
            h = np.sqrt(h)
            H[k + 1, k] = h
            for j in range(k):                                         # earlier rotations
                a = cs[j] * H[j, k] + sn[j] * H[j + 1, k]
                H[j + 1, k] = -sn[j] * H[j, k] + cs[j] * H[j + 1, k]
                H[j, k] = a
            den = np.sqrt(H[k, k] ** 2 + h ** 2)
            cs[k] = H[k, k] / den
            sn[k] = h / den
            H[k, k] = den
            H[k + 1, k] = 0.0
            g[k + 1] = -sn[k] * g[k]
            g[k] = cs[k] * g[k]
            its += 1
            k_done = k + 1
            if h == 0.0 or abs(g[k + 1]) <= rtol * bnorm or its >= maxit:
                break
            inv = 1.0 / h
            for i in range(n):
                w[i] *= inv
        estimate = abs(g[k_done])
        for i in range(k_done - 1, -1, -1):                          # back substitution into g
            s = g[i]
            for j in range(i + 1, k_done):
                s -= H[i, j] * g[j]
            g[i] = s / H[i, i]
        for i in range(n):
            s = y[i]
            for j in range(k_done):
                s += g[j] * V[j, i]
            y[i] = s
        _backward(indptr, indices, values, dpos, dinv, y, x)                 # x = (D + U)^{-1} y
        if estimate <= rtol * bnorm or its >= maxit:
            return its, estimate / bnorm                               # as PETSc: the recurrence's residual
        _residual(indptr, indices, values, dpos, dinv, b, x, zero, r, z, V[0])   # restart
        beta = np.sqrt(_dot(V[0], V[0]))
    return its, beta / bnorm


class Bsr2Gmres:
    """GMRES(restart) with Eisenstat-SSOR (module docstring) for the BSR pattern (indptr,
    indices) of 2x2 blocks, every block row holding its diagonal block; the workspace is kept
    between solves. ``solve(values, b, x)`` solves A x = b for the current block values (nnzb, 4)
    from the initial guess x (overwritten); the iterations and the relative residual of the last
    solve are ``iterations`` and ``residual``, ``converged`` whether it met ``rtol``."""

    def __init__(self, indptr, indices, rtol, restart=30, max_it=1000):
        self.indptr = np.ascontiguousarray(indptr, dtype=np.int32)
        self.indices = np.ascontiguousarray(indices, dtype=np.int32)
        self.dpos = _diagonal_positions(self.indptr, self.indices)
        if (self.dpos < 0).any():
            raise ValueError("krylov: a block row has no diagonal block")
        n = 2 * (self.indptr.size - 1)
        self.rtol, self.max_it = float(rtol), int(max_it)
        self.V = np.zeros((restart + 1, n))
        self.H = np.zeros((restart + 1, restart))
        self.work = np.zeros((6, n))
        self.iterations, self.residual, self.converged = 0, 0.0, True

    def solve(self, values, b, x):
        its, res = _gmres(self.indptr, self.indices, values, self.dpos, b, x, self.rtol, self.max_it,
                          self.V, self.H, self.work)
        self.iterations, self.residual = int(its), float(res)
        self.converged = bool(np.isfinite(res) and res <= self.rtol)
        return self.iterations


# ----------------------------------------------------------------------------- CG, two right-hand sides
@njit(cache=True)
def add_csr_pair_product(indptr, indices, values, X, Y):
    """Y += A X for the two columns of X, Y (n, 2), A in CSR."""
    for i in range(indptr.size - 1):
        s0 = Y[i, 0]
        s1 = Y[i, 1]
        for k in range(indptr[i], indptr[i + 1]):
            j, v = indices[k], values[k]
            s0 += v * X[j, 0]
            s1 += v * X[j, 1]
        Y[i, 0] = s0
        Y[i, 1] = s1


@njit(cache=True)
def _cg_pair(indptr, indices, values, dpos, B, X, rtol, maxit, W):
    """CG on E (D + L)^{-1} A (D + U)^{-1} E z = E (D + L)^{-1} b, x = (D + U)^{-1} E z, E = D^{1/2},
    for the two columns of B (n, 2) at once (A symmetric: the operator is SSOR-preconditioned A,
    symmetric positive definite); X (n, 2) in/out, W work (6, n, 2). Returns the iterations of
    each column."""
    n = B.shape[0]
    Z, R, P, T, Q, S = W[0], W[1], W[2], W[3], W[4], W[5]
    d = np.empty(n)
    e = np.empty(n)
    for i in range(n):
        d[i] = values[dpos[i]]
        e[i] = np.sqrt(d[i])
    # one forward sweep: T = (D + L)^{-1} b, R = (D + L)^{-1} (b - A x); and Z = E^{-1} (D + U) x
    for i in range(n):
        s0, s1 = B[i, 0], B[i, 1]
        u0, u1 = s0, s1
        z0 = z1 = 0.0
        for k in range(indptr[i], dpos[i]):
            j, v = indices[k], values[k]
            s0 -= v * T[j, 0]
            s1 -= v * T[j, 1]
            u0 -= v * (X[j, 0] + R[j, 0])
            u1 -= v * (X[j, 1] + R[j, 1])
        for k in range(dpos[i], indptr[i + 1]):
            j, v = indices[k], values[k]
            z0 += v * X[j, 0]
            z1 += v * X[j, 1]
        T[i, 0], T[i, 1] = s0 / d[i], s1 / d[i]
        R[i, 0], R[i, 1] = (u0 - z0) / d[i], (u1 - z1) / d[i]
        Z[i, 0], Z[i, 1] = z0 / e[i], z1 / e[i]
    bn0 = bn1 = r0 = r1 = 0.0
    for i in range(n):
        T[i, 0] *= e[i]
        T[i, 1] *= e[i]
        R[i, 0] *= e[i]
        R[i, 1] *= e[i]
        P[i, 0], P[i, 1] = R[i, 0], R[i, 1]
        bn0 += T[i, 0] ** 2
        bn1 += T[i, 1] ** 2
        r0 += R[i, 0] ** 2
        r1 += R[i, 1] ** 2
    tol0, tol1 = rtol * rtol * bn0, rtol * rtol * bn1
    its0 = its1 = 0
    beta0 = beta1 = 0.0
    first = True
    while (r0 > tol0 and its0 < maxit) or (r1 > tol1 and its1 < maxit):
        on0, on1 = r0 > tol0 and its0 < maxit, r1 > tol1 and its1 < maxit
        # backward sweep, P = R + beta P on the way: T = (D + U)^{-1} E P
        for i in range(n - 1, -1, -1):
            if not first:
                P[i, 0] = R[i, 0] + beta0 * P[i, 0]
                P[i, 1] = R[i, 1] + beta1 * P[i, 1]
            s0, s1 = e[i] * P[i, 0], e[i] * P[i, 1]
            for k in range(indptr[i + 1] - 1, dpos[i], -1):
                j, v = indices[k], values[k]
                s0 -= v * T[j, 0]
                s1 -= v * T[j, 1]
            T[i, 0], T[i, 1] = s0 / d[i], s1 / d[i]
        first = False
        # forward sweep: S = (D + L)^{-1} (E P - D T), Q = E (T + S) (Eisenstat), and p.q
        pq0 = pq1 = 0.0
        for i in range(n):
            s0 = e[i] * P[i, 0] - d[i] * T[i, 0]
            s1 = e[i] * P[i, 1] - d[i] * T[i, 1]
            for k in range(indptr[i], dpos[i]):
                j, v = indices[k], values[k]
                s0 -= v * S[j, 0]
                s1 -= v * S[j, 1]
            s0 /= d[i]
            s1 /= d[i]
            S[i, 0], S[i, 1] = s0, s1
            q0, q1 = e[i] * (T[i, 0] + s0), e[i] * (T[i, 1] + s1)
            Q[i, 0], Q[i, 1] = q0, q1
            pq0 += P[i, 0] * q0
            pq1 += P[i, 1] * q1
        a0 = r0 / pq0 if on0 else 0.0
        a1 = r1 / pq1 if on1 else 0.0
        n0 = n1 = 0.0
        for i in range(n):
            Z[i, 0] += a0 * P[i, 0]
            Z[i, 1] += a1 * P[i, 1]
            R[i, 0] -= a0 * Q[i, 0]
            R[i, 1] -= a1 * Q[i, 1]
            n0 += R[i, 0] ** 2
            n1 += R[i, 1] ** 2
        beta0 = beta1 = 0.0
        if on0:
            beta0, r0, its0 = n0 / r0, n0, its0 + 1
        if on1:
            beta1, r1, its1 = n1 / r1, n1, its1 + 1
    # X = (D + U)^{-1} E Z
    for i in range(n - 1, -1, -1):
        s0, s1 = e[i] * Z[i, 0], e[i] * Z[i, 1]
        for k in range(indptr[i + 1] - 1, dpos[i], -1):
            j, v = indices[k], values[k]
            s0 -= v * X[j, 0]
            s1 -= v * X[j, 1]
        X[i, 0], X[i, 1] = s0 / d[i], s1 / d[i]
    return its0, its1, np.sqrt(r0 / bn0) if bn0 > 0 else 0.0, np.sqrt(r1 / bn1) if bn1 > 0 else 0.0


class CsrPairCg:
    """Conjugate gradients with Eisenstat-SSOR (as PETSc's KSPCG + PCEISENSTAT, which splits the
    SSOR preconditioner symmetrically here: E (D + L)^{-1} A (D + U)^{-1} E, E = D^{1/2}) for a
    symmetric positive definite matrix in CSR (indptr, indices, sorted columns, every diagonal
    present) and two right-hand sides at once: the two velocity components of coupling.gas_vans'
    correction, whose matrix is the same scalar weighted mass matrix, so every sweep reads it once
    for both (PETSc: once per component). Stops each column when ||r~|| <= rtol ||b~||, r~ the
    residual of the split system (E (D + L)^{-1} (b - A x)). ``solve(values, B, X)``: B, X (n, 2),
    X the initial guess, overwritten; ``iterations`` (both columns), ``residual`` (the larger of the
    two relative residuals), ``converged``."""

    def __init__(self, indptr, indices, rtol, max_it=1000):
        self.indptr = np.ascontiguousarray(indptr, dtype=np.int32)
        self.indices = np.ascontiguousarray(indices, dtype=np.int32)
        self.dpos = _diagonal_positions(self.indptr, self.indices)
        if (self.dpos < 0).any():
            raise ValueError("krylov: a row has no diagonal entry")
        n = self.indptr.size - 1
        self.rtol, self.max_it = float(rtol), int(max_it)
        self.work = np.zeros((6, n, 2))
        self.iterations, self.residual, self.converged = 0, 0.0, True

    def solve(self, values, B, X):
        its0, its1, res0, res1 = _cg_pair(self.indptr, self.indices, values, self.dpos, B, X, self.rtol,
                                          self.max_it, self.work)
        self.iterations, self.residual = int(its0 + its1), float(max(res0, res1))
        self.converged = bool(np.isfinite(self.residual) and self.residual <= self.rtol)
        return self.iterations
