"""The vectorised kernels behind ``exp3`` and ``log3`` on many matrices at once.

Why this module looks the way it does: a stack of 3x3 matrices, shape
``(N, 3, 3)``, is the worst layout for numpy -- every entry ``R[:, i, j]`` is
a strided column, and a ufunc on it streams the whole stack through memory.
So the kernels

* work in chunks of ``CHUNK`` matrices, small enough that every temporary
  stays in the CPU's cache;
* read a chunk's entries as strided columns, or gather them into
  *component-major* layout (one contiguous row per quantity) with a single
  matrix product against a constant matrix of coefficients 0, +-1/2 and
  +-1, and write the result back with a product against one of coefficients
  0, +-1 and +-2.  Each such coefficient is a power of two, so every
  product term is exact, and an output with at most two non-zero terms is
  one correctly rounded sum whatever order BLAS adds in;
* do every other step as an elementwise ufunc on whole ``(k, CHUNK)`` blocks
  whose rows start on a 64-byte boundary (``_aligned_rows``: numpy aligns
  to 16 bytes, and a misaligned pass takes twice as long here); a choice
  between two branches is a sum of both weighted by exact 0/1 factors
  (``np.copyto(..., where=...)`` is five times slower on a random mask);
* make their views and enter ``np.errstate`` once, not in every chunk: a
  chunk of ``exp3`` is about thirty numpy calls, and their Python overhead
  was a tenth of its time;
* make every quantity in place where they can, inside as few rows as they
  can (``exp3``: eleven rows of 5000, where it was twenty-two): a pass in
  place moves three cache lines where one into a fresh row moves four, and a
  smaller block is evicted less;
* keep every BLAS call below the size at which numpy's OpenBLAS goes
  multi-threaded (``_SERIAL_DOT``, ``_SERIAL_GEMM``), so that they run on one
  core.  OpenBLAS's worker thread otherwise spins on the other core between
  calls, as long as the caller runs, which was both unfair to scipy's
  single-threaded baseline and slower here.

Validation is folded in: a chunk passes one cheap, *sufficient* test (a sum
of squared residues, three ``np.dot``; NaN and infinity fail it too), and
only a chunk that fails it is checked entry by entry by the caller, which
raises the precise error or lets the chunk through.

Speed (``bench/bench_so3.py``; 2 shared cores, one of them used), per 100000
matrices: ``log3`` about 10 ms against scipy's ``from_matrix(R).as_rotvec()``
65 ms.  ``exp3`` about 2.45 ms alone and 2.6-2.85 ms in the benchmark (whose
baseline runs between ours and evicts the input from the cache) against
scipy's ``from_rotvec(w).as_matrix()`` 2.75-2.85 ms.  Where it goes:
checking the input (one product, which is also where the input is first
read) 0.47 ms, 0.73 when the input comes from memory; gathering ``u`` 0.22;
``np.tan``, ``np.sqrt``, the two divisions and the other scalar steps 0.64;
the ten features 0.33; the output product 0.59 (a product with nine output
columns costs half as much again as one with eight, and a ninth column
written apart costs as much as it saves).  scipy's whole compiled loop
spends about 28 ns a rotation.  Tried and slower or no faster: two threads
(the GIL is held for every call's set-up, and it would compare two cores
against scipy's one), a component-major output with one transposed copy,
the output product the other way round (``(9, 10) @ F`` into the transposed
output), ``np.dot`` for ``np.matmul`` (20 % slower), ``np.sin`` and
``np.cos`` (the C library's, 6 ns an element each, where numpy's ``np.tan``
is vectorised at 1.4 ns), gathering the input with a ``(9, 9) @ (9, m)``
product or a matrix-vector product, reading it as strided columns in every
pass, computing the residues with ufuncs on strided views (four times
slower than the product), fewer but broadcasting calls (``g * [x, y]``),
``np.einsum`` for ``|u|^2``, an aligned output, chunks of 2500 to 12288.
Tried and not kept: an 8-column product plus one strided column (1 %
faster, a third way to round ``R_22``), ``c = k a`` with ``k = T / theta``
(one pass fewer, but 5 eps near pi).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from . import numerics

#: numpy's BLAS (OpenBLAS) computes a dot product of more than ``_SERIAL_DOT``
#: elements, and a matrix product whose M N K reaches ``_SERIAL_GEMM``, on
#: several threads -- and its worker threads then spin between calls and keep
#: the machine's other core busy (measured: as much CPU time as the caller's
#: own).  Every BLAS call in these kernels stays below both, so they run on one
#: core, like scipy's compiled loops they are measured against, and leave the
#: other core to whoever needs it (``tests/test_one_core.py`` checks this).
_SERIAL_DOT = 10_000
_SERIAL_GEMM = 2 * 4 * 65_536  # OpenBLAS: threads = M N K / (GEMM_MULTITHREAD_THRESHOLD * 65536)

#: Matrices per chunk: small enough that a chunk and its temporaries (about
#: 1.2 MB for exp3) stay in L2 cache and every BLAS call is single-threaded:
#: exp3's output product is 5000 x 10 x 9, the sums of squared residues are
#: three dot products of 2 x 5000 elements.  Measured on one core: 5120 no
#: faster, 6144 and 8192 3-5 % slower, 4000 and below 5-10 % slower.
CHUNK = 5000
assert 10 * 9 * CHUNK < _SERIAL_GEMM and 9 * 9 * CHUNK < _SERIAL_GEMM and 2 * CHUNK <= _SERIAL_DOT


def _sum_of_squares(pieces: list[np.ndarray]) -> float:
    """``sum(x * x)`` over the pieces of ``np.array_split(flat, 3)``, three single-threaded dot products."""
    p, q, r = pieces
    return np.dot(p, p) + np.dot(q, q) + np.dot(r, r)


def _aligned(size: int) -> np.ndarray:
    """An uninitialised float64 vector of ``size`` elements starting on a 64-byte boundary.

    numpy aligns its allocations to 16 bytes only, and an elementwise ufunc
    on data that is not aligned to a cache line (the width of an AVX-512
    register) takes about twice as long here: 3.6 against 1.6 us for a
    product of 6144 elements.
    """
    raw = np.empty(size + 8)
    first = (-raw.ctypes.data % 64) // 8  # numpy's data is 8-aligned at least
    return raw[first : first + size]


def _padded(width: int) -> int:
    """``width`` rounded up to a whole number of cache lines (8 floats)."""
    return -(-width // 8) * 8


def _aligned_rows(k: int, width: int) -> np.ndarray:
    """An uninitialised ``(k, width)`` float64 block whose every row starts on a 64-byte boundary."""
    stride = _padded(width)
    return _aligned(k * stride).reshape(k, stride)[:, :width]


def _coefficients(rows: list[dict[int, float]]) -> np.ndarray:
    """A ``(len(rows), 9)`` matrix: row ``k`` is ``sum(c * W.flat[j] for j, c in rows[k].items())``."""
    matrix = np.zeros((len(rows), 9))
    for k, terms in enumerate(rows):
        for j, c in terms.items():
            matrix[k, j] = c
    return matrix


def _at(i: int, j: int) -> int:
    """Flat index of entry ``(i, j)`` of a 3x3 matrix."""
    return 3 * i + j


def _chunks(n: int):
    for start in range(0, n, CHUNK):
        yield start, min(n, start + CHUNK)


# --------------------------------------------------------------------------
# exp3
# --------------------------------------------------------------------------

#: exp3 input check: the six entries of each W that vanish when it is
#: skew-symmetric (one product row per matrix: it reads the chunk once).
_EXP3_RESIDUES = _coefficients(
    [{_at(0, 0): 1}, {_at(1, 1): 1}, {_at(2, 2): 1}]
    + [{_at(0, 1): 1, _at(1, 0): 1}, {_at(0, 2): 1, _at(2, 0): 1}, {_at(1, 2): 1, _at(2, 1): 1}]
).T.copy()

#: exp3 output: R = I + 2 a [u] + 2 g [u]^2 from the features (e_x, g y^2,
#: g z^2, e_y, g x y, g x z, g y z, a x, a y, a z) of u = w / 2 = (x, y, z),
#: where e_i = 1/2 - g u_i^2: R_00 = 2 e_y - 2 g z^2 = (1 - 2 g y^2) - 2 g z^2,
#: R_01 = 2 g x y - 2 a z, and so on -- two terms at most, so the order in
#: which BLAS adds cannot matter, and the diagonal is rounded as the scalar
#: path's ``(1 - c y^2) - c z^2``.  (The order of the features is the order
#: in which ``exp3_many`` makes them in place.)
_EXP3_OUT = np.zeros((10, 9))
for _i, (_e, _square) in enumerate(((3, 2), (0, 2), (0, 1))):  # R_00, R_11, R_22
    _EXP3_OUT[_e, _at(_i, _i)] = 2.0
    _EXP3_OUT[_square, _at(_i, _i)] = -2.0
for (_i, _j), _product, _axis, _sign in (
    ((0, 1), 4, 9, -1.0),  # R_01 = 2 g x y - 2 a z
    ((1, 0), 4, 9, 1.0),  # R_10 = 2 g x y + 2 a z
    ((0, 2), 5, 8, 1.0),  # R_02 = 2 g x z + 2 a y
    ((2, 0), 5, 8, -1.0),  # R_20 = 2 g x z - 2 a y
    ((1, 2), 6, 7, -1.0),  # R_12 = 2 g y z - 2 a x
    ((2, 1), 6, 7, 1.0),  # R_21 = 2 g y z + 2 a x
):
    _EXP3_OUT[_product, _at(_i, _j)] = 2.0
    _EXP3_OUT[_axis, _at(_i, _j)] = 2.0 * _sign


def exp3_many(W9: np.ndarray, on_invalid: Callable[[int, int], None]) -> np.ndarray:
    """``exp3`` of the flattened matrices ``W9`` (shape ``(N, 9)``, C-contiguous), as ``(N, 9)``.

    Rodrigues' formula ``R = I + (sin(theta) / theta) W + ((1 - cos(theta)) /
    theta^2) W^2`` in the half vector ``u = w / 2 = (W_21, W_02, W_10) / 2``,
    ``h = |u| = theta / 2``, through ``T = tan(h)`` alone (``sin(theta) = 2 T
    / (1 + T^2)``, ``1 - cos(theta) = 2 T^2 / (1 + T^2)``)::

        a = sin(theta) / theta    = T / ((1 + T^2) h)
        g = sin^2(h) / h^2        = T^2 / ((1 + T^2) h^2)
        R = I + 2 a [u] + 2 g [u]^2

    the scalar path of ``so3.exp3`` in ``w`` instead of ``u``: the two differ
    by exact powers of two only, so every rounding is the same.  The chunk is
    checked by one product with the input as it lies (``(m, 9) @ (9, 6)``,
    which also brings it into cache), and ``u`` is copied out of it;
    ``on_invalid(start, stop)`` is called on a chunk that fails the cheap
    test and must raise if the chunk is really invalid.
    """
    n = len(W9)
    out = np.empty((n, 9))
    width = min(n, CHUNK)
    # Every quantity is made in place where it can be, inside one block of ten
    # rows that stays in L2 cache: the features.  u is gathered into their
    # last three rows and its squares into the first three; the check's
    # residues use their memory before that, and the scalars (h^2, h, T, T^2)
    # the four rows whose features come last.  One more row holds D and then
    # a.  In place, a pass moves three cache lines where a pass into a fresh
    # row moves four, and the smaller the block, the less of it is evicted.
    memory = _aligned(10 * _padded(width))
    features = memory.reshape(10, -1)[:, :width]
    extra = _aligned(width)
    tol2 = numerics.SKEW_TOL**2
    mul, add, sub, div, dot, matmul = np.multiply, np.add, np.subtract, np.divide, np.dot, np.matmul
    isfinite = math.isfinite  # on a numpy scalar: a tenth of np.isfinite's time
    sum_of_squares = _sum_of_squares
    m = 0
    # One errstate for the whole loop (entering one costs a microsecond): the
    # products may overflow or make NaN, and every such case is caught below.
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        for start, stop in _chunks(n):
            if stop - start != m:  # the views, once for all full chunks (a chunk is ~40 calls)
                m = stop - start
                residue = memory[: 6 * m].reshape(m, 6)
                pieces = np.array_split(residue.reshape(-1), 3)  # 2 m elements each
                f = features[:, :m]
                f_T = f.T
                sq, u = f[0:3], f[7:10]
                x, y, z = u
                sq_x, sq_y, sq_z = sq
                e_x, gy2 = f[0], f[1]  # where x^2 and y^2 were
                h2, h, T, T2 = f[3:7]
                e_y, gxy, gxz, gyz = f[3:7]  # where h^2, h, T and T^2 were
                D = a = extra[:m]
                g = T2
            W = W9[start:stop]
            # --- skew-symmetric?  The diagonal, W_01 + W_10, W_02 + W_20, W_12 + W_21 vanish
            matmul(W, _EXP3_RESIDUES, residue)
            if not sum_of_squares(pieces) <= tol2:
                on_invalid(start, stop)  # some |residue| > SKEW_TOL, or NaN
            # --- u = w / 2, gathered once (strided reads cost more in every pass)
            mul(W[:, 7], 0.5, x)
            mul(W[:, 2], 0.5, y)
            mul(W[:, 3], 0.5, z)
            # --- a = T / (D h) and g = T^2 / (D h^2), D = 1 + T^2, T = tan(h), h = |u|
            mul(u, u, sq)
            add(sq_x, sq_y, h2)
            add(h2, sq_z, h2)
            np.sqrt(h2, h)
            np.tan(h, T)
            mul(T, T, T2)
            add(T2, 1.0, D)
            mul(D, h, h)  # D h
            mul(D, h2, D)  # D h^2
            div(T2, D, g)
            div(T, h, a)  # into D's row, which is free now
            if not isfinite(dot(a, a)):  # 0 / 0 where W = 0, NaN where theta^2 overflowed
                if np.isinf(h2).any():
                    on_invalid(start, stop)
                zero = h2 == 0.0  # the limits a = g = 1
                a[zero] = 1.0
                g[zero] = 1.0
            # --- the features (g is used up last), and R from them in one product
            mul(sq, g, sq)  # g x^2, g y^2, g z^2
            sub(0.5, gy2, e_y)
            sub(0.5, e_x, e_x)  # e_x = 1/2 - g x^2
            mul(x, g, gxy)  # g x
            mul(gxy, z, gxz)  # g x z
            mul(gxy, y, gxy)  # g x y
            mul(y, g, gyz)  # g y, where g was
            mul(gyz, z, gyz)  # g y z
            mul(u, a, u)  # a x, a y, a z
            matmul(f_T, _EXP3_OUT, out[start:stop])
    return out


# --------------------------------------------------------------------------
# log3
# --------------------------------------------------------------------------

_A01 = {_at(1, 0): 0.5, _at(0, 1): 0.5}
_A02 = {_at(2, 0): 0.5, _at(0, 2): 0.5}
_A12 = {_at(2, 1): 0.5, _at(1, 2): 0.5}

#: log3 input rows (27):
#:  0-4   the column c_0 = (r00, r10, r20) and again its first two entries,
#:  5-9   the same for c_1, so that the rows 1-3 and 2-4 of each are its
#:        entries rotated by one and by two (for the cross product),
#:  10-12 the column c_2,
#:  13-15 (R - R^T) / 2 as a vector: (r21 - r12, r02 - r20, r10 - r01) / 2,
#:  16-17 (r00 + r11) / 2 and r22 / 2, so cos(theta) = (tr R - 1) / 2 is two sums,
#:  18-26 the three columns of (R + R^T) / 2, one after the other.
_LOG3_IN = _coefficients(
    [{_at(i, 0): 1} for i in (0, 1, 2, 0, 1)]
    + [{_at(i, 1): 1} for i in (0, 1, 2, 0, 1)]
    + [{_at(i, 2): 1} for i in (0, 1, 2)]
    + [
        {_at(2, 1): 0.5, _at(1, 2): -0.5},
        {_at(0, 2): 0.5, _at(2, 0): -0.5},
        {_at(1, 0): 0.5, _at(0, 1): -0.5},
    ]
    + [{_at(0, 0): 0.5, _at(1, 1): 0.5}, {_at(2, 2): 0.5}]
    + [{_at(0, 0): 1}, _A01, _A02, _A01, {_at(1, 1): 1}, _A12, _A02, _A12, {_at(2, 2): 1}]
)

#: log3 output: [r] from r = (r_1, r_2, r_3) (the rows of ``skew``).
_SKEW_OUT = np.zeros((3, 9))
_SKEW_OUT[2, 1], _SKEW_OUT[1, 2], _SKEW_OUT[2, 3] = -1.0, 1.0, 1.0
_SKEW_OUT[0, 5], _SKEW_OUT[1, 6], _SKEW_OUT[0, 7] = -1.0, -1.0, 1.0


def log3_many(
    R9: np.ndarray, on_invalid: Callable[[int, int], None]
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The logarithm of the flattened rotations ``R9`` (shape ``(N, 9)``).

    Returns ``(u, n, theta)`` of shapes ``(3, N)``, ``(N,)``, ``(N,)`` with
    ``omega_hat = u / n`` and ``omega_hat theta = u (theta / n)``: the same
    quantities, formulas, branches and order of operations as
    ``so3._log3_single``, bit for bit.

    The cheap test is that R is a right-handed orthonormal frame: its columns
    ``c_0``, ``c_1`` have unit length and ``c_0 . c_1 = 0``, and ``c_2 = c_0 x
    c_1``, each residue within ``ROTATION_TOL / 6`` (which bounds
    ``max|R^T R - I|`` by ``ROTATION_TOL`` and makes ``det R > 0``).
    ``on_invalid(start, stop)`` is called on a chunk that fails it; it must
    raise if the chunk is really invalid.
    """
    n_total = len(R9)
    u_all = np.empty((3, n_total))
    n_all = np.empty(n_total)
    theta_all = np.empty(n_total)
    width = min(n_total, CHUNK)
    rows = _aligned_rows(27, width)
    residues = _aligned_rows(6, width)
    scratch = _aligned_rows(3, width)
    v_rows = _aligned_rows(3, width)
    scalars = _aligned_rows(5, width)
    tol2 = (numerics.ROTATION_TOL / 6) ** 2
    threshold = numerics.LOG3_SYMMETRIC_BRANCH_COS
    mul, add, sub, ge = np.multiply, np.add, np.subtract, np.greater_equal
    for start, stop in _chunks(n_total):
        m = stop - start
        G = rows[:, :m]
        R_T = R9[start:stop].T
        with np.errstate(invalid="ignore"):  # 0 * inf in the product: caught below
            for k in range(0, 27, 9):  # three products of 9 rows: each single-threaded
                np.matmul(_LOG3_IN[k : k + 9], R_T, G[k : k + 9])
        c0x, c1x, c2 = G[0:5], G[5:10], G[10:13]
        c0, c1 = c0x[:3], c1x[:3]
        res, tmp = residues[:, :m], scratch[:, :m]

        # --- is it a rotation?  |c0| = |c1| = 1, c0 . c1 = 0, c2 = c0 x c1
        with np.errstate(invalid="ignore", over="ignore"):
            for k, (p, q) in enumerate(((c0, c0), (c1, c1), (c0, c1))):
                mul(p, q, tmp)
                add(tmp[0], tmp[1], res[k])
                add(res[k], tmp[2], res[k])
            res[0:2] -= 1.0
            cross = res[3:6]
            mul(c0x[1:4], c1x[2:5], cross)  # (c0y c1z, c0z c1x, c0x c1y)
            mul(c0x[2:5], c1x[1:4], tmp)  # (c0z c1y, c0x c1z, c0y c1x)
            sub(cross, tmp, cross)
            sub(cross, c2, cross)
            if not _sum_of_squares(np.array_split(res.ravel(), 3)) <= tol2:  # NaN fails too
                on_invalid(start, stop)

        # --- (R - R^T) / 2 = sin(theta) [omega_hat];  tr R = 1 + 2 cos(theta)
        s = G[13:16]
        cos_theta, general, w0, w1, w2 = (scalars[i, :m] for i in range(5))
        add(G[16], G[17], cos_theta)
        cos_theta -= 0.5
        norm = n_all[start:stop]
        mul(s, s, tmp)
        add(tmp[0], tmp[1], norm)
        add(norm, tmp[2], norm)
        np.sqrt(norm, norm)
        np.arctan2(norm, cos_theta, theta_all[start:stop])
        u = u_all[:, start:stop]
        ge(cos_theta, threshold, general, casting="unsafe")  # 1.0 on the general branch, else 0.0
        if np.count_nonzero(norm) != m:
            identity = (general == 1.0) & (norm == 0.0)
            if identity.any():  # R = I: theta = 0, any axis
                s[:, identity] = np.array([[1.0], [0.0], [0.0]])
                norm[identity] = 1.0
        if np.count_nonzero(general) == m:
            np.copyto(u, s)
            continue

        # --- near theta = pi: the column of (R + R^T)/2 - cos(theta) I with the
        # largest diagonal entry (the first of equal ones), its sign from (R - R^T)
        columns = G[18:27]
        sub(columns[0::4], cos_theta, columns[0::4])
        r00, r11, r22 = c0[0], c1[1], c2[2]
        ge(r00, r11, w0, casting="unsafe")
        ge(r00, r22, w2, casting="unsafe")
        mul(w0, w2, w0)  # column 0: r00 >= r11 and r00 >= r22
        ge(r11, r22, w1, casting="unsafe")
        sub(1.0, w0, w2)
        mul(w1, w2, w1)  # column 1: not column 0 and r11 >= r22
        sub(w2, w1, w2)  # column 2: neither
        v = v_rows[:, :m]
        mul(columns[0:3], w0, v)
        mul(columns[3:6], w1, tmp)
        add(v, tmp, v)
        mul(columns[6:9], w2, tmp)
        add(v, tmp, v)
        norm_v, dot = w0, w1
        mul(v, v, tmp)
        add(tmp[0], tmp[1], norm_v)
        add(norm_v, tmp[2], norm_v)
        np.sqrt(norm_v, norm_v)
        mul(v, s, tmp)
        add(tmp[0], tmp[1], dot)
        add(dot, tmp[2], dot)
        np.less(dot, 0.0, w2, casting="unsafe")
        mul(w2, -2.0, w2)
        add(w2, 1.0, w2)  # -1 where the dot product is negative, else 1
        mul(norm_v, w2, norm_v)
        # u = s and n = |s| on the general branch, v and +-|v| near pi (exact: weights 0 and 1)
        near_pi = w2
        sub(1.0, general, near_pi)
        mul(s, general, u)
        mul(v, near_pi, v)
        add(u, v, u)
        mul(norm, general, norm)
        mul(norm_v, near_pi, norm_v)
        add(norm, norm_v, norm)
    return u_all, n_all, theta_all


def skew_many(r: np.ndarray) -> np.ndarray:
    """``[r]`` for ``r`` of shape ``(3, N)``, as ``(N, 9)`` (exact), a chunk at a time (single-threaded)."""
    out = np.empty((r.shape[1], 9))
    for start, stop in _chunks(r.shape[1]):
        np.matmul(r[:, start:stop].T, _SKEW_OUT, out[start:stop])
    return out
