"""The vectorised kernels behind ``exp3`` and ``log3`` on many matrices at once.

Why this module looks the way it does: a stack of 3x3 matrices, shape
``(N, 3, 3)``, is the worst layout for numpy -- every entry ``R[:, i, j]`` is
a strided column, and a ufunc on it streams the whole stack through memory.
So the kernels

* work in chunks of ``CHUNK`` matrices, small enough that every temporary
  stays in the CPU's cache;
* move a chunk into *component-major* layout (nine contiguous rows, one per
  entry) with a single matrix product against a 0/1 selection matrix, and
  back with a product against a 0/+-1/+-2 assembly matrix.  Each output of
  those products has at most two non-zero terms, so BLAS computes it exactly
  (sums of one term, or of two terms in either order, round the same way)
  and the results are bit for bit those of the scalar paths in
  :mod:`rigidbody.so3`;
* do every other step as an elementwise ufunc on whole ``(k, CHUNK)`` blocks,
  in the same order of operations as the scalar path.

Validation is folded in: a chunk that holds NaN, infinity or a matrix that
is not skew-symmetric (or not a rotation) fails one cheap global test per
chunk, and only then is the chunk checked entry by entry for the message.

Speed (``bench/bench_so3.py``; 2 shared cores): ``exp3`` of 100000 matrices
takes about 5-6 ms against scipy's 3 ms.  Timed op by op, the two products
with the selection and assembly matrices take about 40 % of it, ``np.sin``
and ``np.cos`` of the half angle about 25 %, the two dozen elementwise ops
the rest -- scipy's compiled loop spends about 30 ns a rotation in all.  Two
threads (GIL contention on small ufunc calls) and a component-major output
with one transposed copy were tried and were slower.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from . import numerics

#: Matrices per chunk: 8192 keeps the working set (about 1 MB) in L2 cache.
CHUNK = 8192


def _selection(rows: list[list[int]]) -> np.ndarray:
    """A ``(len(rows), 9)`` 0/1 matrix: row ``k`` sums the flat entries ``rows[k]``."""
    select = np.zeros((len(rows), 9))
    for k, entries in enumerate(rows):
        select[k, entries] = 1.0
    return select


# Flat index of entry (i, j) is 3 i + j.
#: exp3 input rows: w = (W_21, W_02, W_10), then what must vanish for W to be
#: skew: W_00, W_11, W_22, W_01 + W_10, W_02 + W_20, W_12 + W_21.
_EXP3_IN = _selection([[7], [2], [3], [0], [4], [8], [1, 3], [2, 6], [5, 7]])

#: exp3 output: R = assembly of the rows (d0, d1, d2, xy, xz, yz, xw, yw, zw),
#: where d_i is a diagonal entry and R_01 = 2 xy - 2 zw, and so on.
_EXP3_OUT = np.zeros((9, 9))
_EXP3_OUT[0, 0] = _EXP3_OUT[1, 4] = _EXP3_OUT[2, 8] = 1.0
for _entry, _plus, _minus in (
    (1, 3, 8),  # R_01 = 2 (xy - zw)
    (3, 3, -8),  # R_10 = 2 (xy + zw)
    (2, 4, -7),  # R_02 = 2 (xz + yw)
    (6, 4, 7),  # R_20 = 2 (xz - yw)
    (5, 5, 6),  # R_12 = 2 (yz - xw)
    (7, 5, -6),  # R_21 = 2 (yz + xw)
):
    _EXP3_OUT[_plus, _entry] = 2.0
    if _minus > 0:
        _EXP3_OUT[_minus, _entry] = -2.0
    else:
        _EXP3_OUT[-_minus, _entry] = 2.0

#: log3 input: all nine entries, component-major.
_LOG3_IN = np.eye(9)

#: log3 output: [r] from r = (r_1, r_2, r_3) (the rows of ``skew``).
_SKEW_OUT = np.zeros((3, 9))
_SKEW_OUT[2, 1], _SKEW_OUT[1, 2], _SKEW_OUT[2, 3] = -1.0, 1.0, 1.0
_SKEW_OUT[0, 5], _SKEW_OUT[1, 6], _SKEW_OUT[0, 7] = -1.0, -1.0, 1.0


def _chunks(n: int):
    for start in range(0, n, CHUNK):
        yield start, min(n, start + CHUNK)


def exp3_many(W9: np.ndarray, on_invalid: Callable[[int, int], None]) -> np.ndarray:
    """``exp3`` of the flattened matrices ``W9`` (shape ``(N, 9)``), as ``(N, 9)``.

    Same formula and order of operations as ``so3._exp3_single``:
    ``q0 = cos(theta/2)``, ``q = (sin(theta/2)/theta) w`` and
    ``R = (q0^2 - |q|^2) I + 2 q q^T + 2 q0 [q]``.  ``on_invalid(start, stop)`` is
    called on a chunk that fails the cheap validity test; it must raise if the
    chunk is really invalid.
    """
    n = len(W9)
    out = np.empty((n, 9))
    width = min(n, CHUNK)
    rows = np.empty((9, width))
    feature = np.empty((9, width))
    scratch = np.empty((5, width))
    tol = numerics.SKEW_TOL
    for start, stop in _chunks(n):
        m = stop - start
        g = rows[:, :m]
        with np.errstate(invalid="ignore"):  # 0 * inf in the product: caught just below
            np.matmul(_EXP3_IN, W9[start:stop].T, out=g)
        residue = g[3:]
        if not (residue.max() <= tol and residue.min() >= -tol):  # NaN fails too
            on_invalid(start, stop)
        q = g[:3]  # w = (x, y, z) now, q = k w after the scaling below
        x, y, z = q
        f = feature[:, :m]
        xx, yy, zz = f[0], f[1], f[2]  # scratch for the squares, overwritten by d_i later
        theta, k, q0, ww, pair = (scratch[i, :m] for i in range(5))
        np.multiply(x, x, out=xx)
        np.multiply(y, y, out=yy)
        np.multiply(z, z, out=zz)
        np.add(xx, yy, out=theta)
        theta += zz
        np.sqrt(theta, out=theta)
        np.multiply(theta, 0.5, out=k)
        np.cos(k, out=q0)
        np.sin(k, out=k)
        with np.errstate(invalid="ignore"):
            k /= theta
        if not theta.all():  # W = 0: sin(theta/2)/theta -> 1/2
            k[theta == 0.0] = 0.5
        q *= k
        np.multiply(q0, q0, out=ww)
        # the three diagonal entries, in the scalar path's order:
        # d_0 = (ww + xx) - (yy + zz), d_1 = (ww + yy) - (xx + zz), d_2 = (ww + zz) - (xx + yy)
        sq = feature[6:9, :m]  # free until the products xw, yw, zw are written
        np.multiply(q, q, out=sq)
        qxx, qyy, qzz = sq
        np.add(qyy, qzz, out=pair)
        np.add(ww, qxx, out=f[0])
        f[0] -= pair
        np.add(qxx, qzz, out=pair)
        np.add(ww, qyy, out=f[1])
        f[1] -= pair
        np.add(qxx, qyy, out=pair)
        np.add(ww, qzz, out=f[2])
        f[2] -= pair
        np.multiply(x, y, out=f[3])  # xy, xz, yz (x, y, z are q's rows now)
        np.multiply(x, z, out=f[4])
        np.multiply(y, z, out=f[5])
        np.multiply(q, q0, out=f[6:9])  # xw, yw, zw
        np.matmul(f.T, _EXP3_OUT, out=out[start:stop])
    return out


def log3_many(
    R9: np.ndarray, on_invalid: Callable[[int, int], None]
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The logarithm of the flattened rotations ``R9`` (shape ``(N, 9)``).

    Returns ``(u, n, theta)`` of shapes ``(3, N)``, ``(N,)``, ``(N,)`` with
    ``omega_hat = u / n`` and ``omega_hat theta = u (theta / n)``: the same
    quantities, formulas, branches and order of operations as
    ``so3._log3_single``.  ``on_invalid(start, stop)`` is called on a chunk that
    fails the cheap rotation test (``R^T R = I``, ``det R > 0``); it must raise
    if the chunk is really invalid.
    """
    n_total = len(R9)
    u_all = np.empty((3, n_total))
    n_all = np.empty(n_total)
    theta_all = np.empty(n_total)
    width = min(n_total, CHUNK)
    rows = np.empty((9, width))
    gram = np.empty((6, width))
    work = np.empty((6, 3, width))
    scratch = np.empty((4, width))
    tol = numerics.ROTATION_TOL
    threshold = numerics.LOG3_SYMMETRIC_BRANCH_COS
    for start, stop in _chunks(n_total):
        m = stop - start
        g = rows[:, :m]
        with np.errstate(invalid="ignore"):  # 0 * inf in the product: caught below
            np.matmul(_LOG3_IN, R9[start:stop].T, out=g)
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = g
        columns = (g[0::3], g[1::3], g[2::3])  # each (3, m): the columns of R
        prod, a, b, sym, diag, v = (work[i, :, :m] for i in range(6))
        det, cos_theta, norm_v, dot = (scratch[i, :m] for i in range(4))

        # --- is it a rotation?  max|R^T R - I| <= tol and det R > 0
        for k, (i, j) in enumerate(((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))):
            np.multiply(columns[i], columns[j], out=prod)
            np.add.reduce(prod, axis=0, out=gram[k, :m])
        gram[:3, :m] -= 1.0
        # det R = c0 . (c1 x c2), with c1 x c2 = (r11 r22 - r21 r12, r21 r02 - r01 r22, r01 r12 - r11 r02)
        np.multiply(g[[4, 7, 1]], g[[8, 2, 5]], out=a)
        np.multiply(g[[7, 1, 4]], g[[5, 8, 2]], out=b)
        a -= b
        a *= columns[0]
        np.add.reduce(a, axis=0, out=det)
        deviation = gram[:, :m]
        if not (deviation.max() <= tol and deviation.min() >= -tol and det.min() > 0.0):  # NaN fails too
            on_invalid(start, stop)

        # --- (R - R^T) / 2 = sin(theta) [omega_hat];  tr R = 1 + 2 cos(theta)
        u = u_all[:, start:stop]
        np.subtract(g[[7, 2, 3]], g[[5, 6, 1]], out=u)
        u *= 0.5
        np.add(r00, r11, out=cos_theta)
        cos_theta += r22
        cos_theta -= 1.0
        cos_theta *= 0.5
        norm = n_all[start:stop]
        np.multiply(u, u, out=prod)
        np.add(prod[0], prod[1], out=norm)
        norm += prod[2]
        np.sqrt(norm, out=norm)
        np.arctan2(norm, cos_theta, out=theta_all[start:stop])

        general = cos_theta >= threshold
        identity = general & (norm == 0.0)
        if identity.any():  # R = I: theta = 0, any axis
            np.copyto(u, np.array([[1.0], [0.0], [0.0]]), where=identity)
            norm[identity] = 1.0
        if general.all():
            continue
        # --- near theta = pi: the column of (R + R^T)/2 - cos(theta) I with the
        # largest diagonal entry (the first of equal ones), its sign from (R - R^T)
        np.add(g[[3, 6, 7]], g[[1, 2, 5]], out=sym)
        sym *= 0.5
        a01, a02, a12 = sym
        np.subtract(g[0::4], cos_theta, out=diag)  # rows 0, 4, 8: the diagonal
        first = (r00 >= r11) & (r00 >= r22)
        second = ~first & (r11 >= r22)
        # column 2 unless second, column 1 unless first: (a02, a12, d2) -> (a01, d1, a12) -> (d0, a01, a02)
        np.copyto(v[0], a02), np.copyto(v[1], a12), np.copyto(v[2], diag[2])
        np.copyto(v[0], a01, where=second), np.copyto(v[1], diag[1], where=second)
        np.copyto(v[2], a12, where=second)
        np.copyto(v[0], diag[0], where=first), np.copyto(v[1], a01, where=first)
        np.copyto(v[2], a02, where=first)
        np.multiply(v, v, out=prod)
        np.add(prod[0], prod[1], out=norm_v)
        norm_v += prod[2]
        np.sqrt(norm_v, out=norm_v)
        np.multiply(v, u, out=prod)
        np.add(prod[0], prod[1], out=dot)
        dot += prod[2]
        np.negative(norm_v, out=norm_v, where=dot < 0.0)
        near_pi = ~general
        np.copyto(u, v, where=near_pi)
        np.copyto(norm, norm_v, where=near_pi)
    return u_all, n_all, theta_all


def skew_many(r: np.ndarray) -> np.ndarray:
    """``[r]`` for ``r`` of shape ``(3, N)``, as ``(N, 9)`` (exact)."""
    return np.matmul(r.T, _SKEW_OUT)
