"""Random and named edge-case rotations, axes, angles, points and transforms.

Everything is drawn from an explicit :class:`numpy.random.Generator`, never
from numpy's global state, so a seed reproduces every sample.  The grading
cases (``autograder/cases``), the tests and the benchmarks all sample here.

Haar-uniform rotations come from uniform unit quaternions (a normalised
4-vector of standard normals is uniform on the 3-sphere, and the double cover
``q -> R(q)`` carries that measure to the Haar measure on SO(3)); see
Shoemake, "Uniform random rotations", Graphics Gems III (1992).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Union

import numpy as np

from .se3 import rp_to_trans
from .so3 import rodrigues

__all__ = [
    "AxisAngle",
    "random_rotations",
    "random_unit_vectors",
    "random_angles",
    "random_points",
    "random_transforms",
    "edge_cases",
    "quaternion_to_rotation",
]

Size = Union[int, tuple[int, ...], None]


def _shape(size: Size) -> tuple[int, ...]:
    if size is None:
        return ()
    if isinstance(size, (int, np.integer)):
        return (int(size),)
    return tuple(int(n) for n in size)


def quaternion_to_rotation(q: np.ndarray) -> np.ndarray:
    """The rotation of unit quaternions ``q = (q0, q1, q2, q3)`` (scalar first), shape ``(..., 4)``.

    ``R = (q0^2 - |q_v|^2) I + 2 q_v q_v^T + 2 q0 [q_v]``: the half-angle form
    of Rodrigues' formula, with ``q0 = cos(theta/2)``,
    ``q_v = sin(theta/2) omega_hat``.
    """
    q = np.asarray(q, dtype=float)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = (w * w + x * x) - (y * y + z * z)
    R[..., 1, 1] = (w * w + y * y) - (x * x + z * z)
    R[..., 2, 2] = (w * w + z * z) - (x * x + y * y)
    R[..., 0, 1] = 2.0 * (x * y - z * w)
    R[..., 1, 0] = 2.0 * (x * y + z * w)
    R[..., 0, 2] = 2.0 * (x * z + y * w)
    R[..., 2, 0] = 2.0 * (x * z - y * w)
    R[..., 1, 2] = 2.0 * (y * z - x * w)
    R[..., 2, 1] = 2.0 * (y * z + x * w)
    return R


def random_unit_vectors(rng: np.random.Generator, size: Size = None, dim: int = 3) -> np.ndarray:
    """Unit vectors uniform on the sphere, shape ``size + (dim,)``.

    Examples
    --------
    >>> v = random_unit_vectors(np.random.default_rng(0), 5)
    >>> v.shape, bool(np.allclose(np.linalg.norm(v, axis=-1), 1))
    ((5, 3), True)
    """
    while True:
        v = rng.standard_normal(_shape(size) + (dim,))
        norm = np.linalg.norm(v, axis=-1, keepdims=True)
        if np.all(norm > 1e-12):  # probability of a redraw: negligible
            return v / norm


def random_rotations(rng: np.random.Generator, size: Size = None) -> np.ndarray:
    """Haar-uniform random rotation matrices, shape ``size + (3, 3)``.

    Examples
    --------
    >>> random_rotations(np.random.default_rng(0), (2, 4)).shape
    (2, 4, 3, 3)
    """
    return quaternion_to_rotation(random_unit_vectors(rng, size, dim=4))


def random_angles(
    rng: np.random.Generator, size: Size = None, low: float = 0.0, high: float = math.pi
) -> np.ndarray | float:
    """Angles uniform in ``[low, high)``, shape ``size`` (a float when ``size`` is None)."""
    theta = rng.uniform(low, high, _shape(size))
    return float(theta) if size is None else theta


def random_points(
    rng: np.random.Generator, size: Size = None, dim: int = 3, scale: float = 1.0
) -> np.ndarray:
    """Points with independent normal coordinates of standard deviation ``scale``."""
    return scale * rng.standard_normal(_shape(size) + (dim,))


def random_transforms(rng: np.random.Generator, size: Size = None, scale: float = 1.0) -> np.ndarray:
    """Random transforms: a Haar-uniform rotation and a normal position, shape ``size + (4, 4)``."""
    return rp_to_trans(random_rotations(rng, size), random_points(rng, size, scale=scale))


@dataclass(frozen=True)
class AxisAngle:
    """A named rotation ``Rot(omega_hat, theta)``: one edge case.

    Attributes
    ----------
    name : str
        What makes it an edge case, in the lecture's words ("theta = pi about x").
    omega_hat : ndarray, shape (3,)
        Unit axis.
    theta : float
        Angle in ``[0, pi]``.
    """

    name: str
    omega_hat: np.ndarray
    theta: float

    @property
    def R(self) -> np.ndarray:  # noqa: N802 (the lecture's name)
        """The rotation matrix, by Rodrigues' formula."""
        return rodrigues(self.omega_hat, self.theta)

    @property
    def exponential_coordinates(self) -> np.ndarray:
        """``omega_hat theta``."""
        return self.omega_hat * self.theta


_AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def edge_cases(rng: np.random.Generator, random_axes: int = 3) -> list[AxisAngle]:
    """The named edge cases of the matrix logarithm, with ``random_axes`` random axes each.

    * ``theta = 0`` (``R = I``, the axis is undefined);
    * tiny ``theta`` (1e-15 to 1e-6), where ``acos`` loses its digits;
    * ``theta = pi`` about x, y and z (``Rot(x, pi)`` has ``r33 = -1``: the
      first of the slide's three formulas divides by zero), about the
      diagonals, about random axes and about axes with one tiny component;
    * ``theta`` just below ``pi`` (pi - 1e-4 to pi - 1e-12), where the general
      formula divides by a tiny ``sin(theta)``.

    Examples
    --------
    >>> names = [case.name for case in edge_cases(np.random.default_rng(0), 1)]
    >>> names[:2]
    ['theta = 0', 'theta = 1e-15 about a random axis']
    """
    cases = [AxisAngle("theta = 0", np.array(_AXES["z"]), 0.0)]
    for tiny in (1e-15, 1e-12, 1e-9, 1e-6):
        cases.append(AxisAngle(f"theta = {tiny:g} about a random axis", random_unit_vectors(rng), tiny))
    for name, axis in _AXES.items():
        cases.append(AxisAngle(f"theta = pi about {name}", np.array(axis), math.pi))
    for signs in ((1, 1, 1), (1, -1, 1), (1, 1, -1), (-1, 1, 1)):
        label = "(" + ", ".join("+1" if s > 0 else "-1" for s in signs) + ")/sqrt(3)"
        cases.append(AxisAngle(f"theta = pi about {label}", _unit(signs), math.pi))
    for k in range(random_axes):
        cases.append(AxisAngle(f"theta = pi about random axis {k + 1}", random_unit_vectors(rng), math.pi))
    for k in range(3):
        axis = random_unit_vectors(rng)
        axis[k] = 1e-9 * np.sign(axis[k] or 1.0)
        name = "xyz"[k]
        cases.append(AxisAngle(f"theta = pi about an axis with tiny {name} component", _unit(axis), math.pi))
    for gap in (1e-4, 1e-6, 1e-8, 1e-12):
        cases.append(AxisAngle(f"theta = pi - {gap:g} about a random axis", random_unit_vectors(rng), math.pi - gap))
    return cases
