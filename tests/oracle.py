"""High-precision ground truth for the accuracy tests: mpmath at 50 digits.

Independent of the library: none of its code is used here.  The exact
logarithm of a float matrix ``R`` (which is orthogonal only to rounding) is
defined as the logarithm of its polar factor, the nearest rotation, computed
by Newton-Schulz iteration at 50 digits.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np

DIGITS = 50
EPS = 2.0**-52


def _ctx():
    ctx = mp.MPContext()
    ctx.dps = DIGITS
    return ctx


CTX = _ctx()


def to_mp(array) -> "mp.matrix":
    array = np.asarray(array, dtype=float)
    if array.ndim == 1:
        return CTX.matrix([CTX.mpf(float(v)) for v in array])
    return CTX.matrix([[CTX.mpf(float(v)) for v in row] for row in array])


def rotation(axis, theta) -> "mp.matrix":
    """Exact ``Rot(axis, theta)``: the axis (floats) normalised and ``theta`` taken at 50 digits.

    ``theta`` may be an mpmath number (``CTX.pi - 1e-8``) or a float.
    """
    a = [CTX.mpf(float(v)) for v in axis]
    norm = CTX.sqrt(sum(v * v for v in a))
    return _rot([v / norm for v in a], CTX.mpf(theta))


def _rot(unit_axis, theta) -> "mp.matrix":
    """Rodrigues' formula, entry by entry, at 50 digits."""
    x, y, z = unit_axis
    c, s = CTX.cos(theta), CTX.sin(theta)
    C = 1 - c
    return CTX.matrix(
        [
            [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [x * y * C + z * s, c + y * y * C, y * z * C - x * s],
            [x * z * C - y * s, y * z * C + x * s, c + z * z * C],
        ]
    )


def quaternion_rotation(q) -> "mp.matrix":
    """Exact rotation of the quaternion ``q`` (floats, scalar first), normalised at 50 digits."""
    w, x, y, z = (CTX.mpf(float(v)) for v in q)
    n = CTX.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return CTX.matrix(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def to_float(M) -> np.ndarray:
    """Round an mpmath matrix (or vector) to float64, entry by entry."""
    if M.cols == 1:
        return np.array([float(M[i]) for i in range(M.rows)])
    return np.array([[float(M[i, j]) for j in range(M.cols)] for i in range(M.rows)])


def polar(R) -> "mp.matrix":
    """The nearest rotation to a nearly orthogonal ``R`` (Newton-Schulz, quadratic convergence)."""
    Q = to_mp(R) if not isinstance(R, mp.matrix) else R
    identity = CTX.eye(3)
    for _ in range(6):
        Q = Q * (3 * identity - Q.T * Q) / 2
    return Q


def log(Q) -> tuple[list, "mp.mpf"]:
    """``(omega_hat, theta)`` of an exact rotation ``Q``, theta in [0, pi].

    At 50 digits any branch is accurate; the symmetric part is used when
    ``sin(theta)`` is zero (theta = pi).
    """
    s = [(Q[2, 1] - Q[1, 2]) / 2, (Q[0, 2] - Q[2, 0]) / 2, (Q[1, 0] - Q[0, 1]) / 2]
    c = (Q[0, 0] + Q[1, 1] + Q[2, 2] - 1) / 2
    n = CTX.sqrt(sum(v * v for v in s))
    theta = CTX.atan2(n, c)
    if c > 0:
        if n == 0:
            return [CTX.mpf(1), CTX.mpf(0), CTX.mpf(0)], CTX.mpf(0)
        return [v / n for v in s], theta
    k = max(range(3), key=lambda i: Q[i, i])
    v = [(Q[i, k] + Q[k, i]) / 2 for i in range(3)]
    v[k] = Q[k, k] - c
    norm = CTX.sqrt(sum(a * a for a in v))
    v = [a / norm for a in v]
    if sum(a * b for a, b in zip(v, s)) < 0:
        v = [-a for a in v]
    return v, theta


def exp(w) -> "mp.matrix":
    """Exact ``e^[w]`` for a float 3-vector ``w`` (Rodrigues' formula at 50 digits)."""
    w = [CTX.mpf(float(v)) for v in w]
    theta = CTX.sqrt(sum(v * v for v in w))
    if theta == 0:
        return CTX.eye(3)
    return _rot([v / theta for v in w], theta)


def rodrigues_literal(omega_hat, theta) -> "mp.matrix":
    """The slide's formula ``I + sin(t) [w] + (1 - cos(t)) [w]^2`` evaluated exactly, axis as given."""
    x, y, z = (CTX.mpf(float(v)) for v in omega_hat)
    theta = CTX.mpf(float(theta))
    K = CTX.matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return CTX.eye(3) + CTX.sin(theta) * K + (1 - CTX.cos(theta)) * K * K


def max_error(computed, exact) -> float:
    """``max |computed - exact|`` over all entries, in units of float64 eps."""
    computed = np.atleast_1d(np.asarray(computed, dtype=float))
    if computed.ndim == 1:
        diffs = [abs(CTX.mpf(float(computed[i])) - exact[i]) for i in range(len(computed))]
    else:
        diffs = [
            abs(CTX.mpf(float(computed[i, j])) - exact[i, j])
            for i in range(computed.shape[0])
            for j in range(computed.shape[1])
        ]
    return float(max(diffs)) / EPS
