"""The lecture's own numbers, as data: one place for every worked example of the slides.

Used by ``python -m rigidbody``, the tests, the grading cases ("slide
examples" groups) and the notebooks.  Each attribute names its slide.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


def _array(rows) -> np.ndarray:
    array = np.array(rows, dtype=float)
    array.setflags(write=False)  # shared data: nobody may change the lecture's numbers
    return array


@dataclass(frozen=True)
class SlideExamples:
    """The numbers of the slides, read-only."""

    #: "Rigid-Body in 3D", "An example": the position p and rotation R_b.
    p: np.ndarray = field(default_factory=lambda: _array([-1, 1, 1]))
    R_b: np.ndarray = field(default_factory=lambda: _array([[0, -1, 0], [1, 0, 0], [0, 0, 1]]))

    #: "Representing a Configuration": frames {a}, {b}, {c} in the fixed frame {s}.
    R_sa: np.ndarray = field(default_factory=lambda: _array(np.eye(3)))
    R_sb: np.ndarray = field(default_factory=lambda: _array([[0, 0, 1], [0, -1, 0], [1, 0, 0]]))
    R_sc: np.ndarray = field(default_factory=lambda: _array([[-1, 0, 0], [0, 0, 1], [0, 1, 0]]))
    p_sa: np.ndarray = field(default_factory=lambda: _array([0, 0, 0]))
    p_sb: np.ndarray = field(default_factory=lambda: _array([0, -2, 0]))
    p_sc: np.ndarray = field(default_factory=lambda: _array([-1, 1, 0]))
    #: ... and {c} seen from {b}, as the slide states it.
    R_bc: np.ndarray = field(default_factory=lambda: _array([[0, 1, 0], [0, 0, -1], [-1, 0, 0]]))
    p_bc: np.ndarray = field(default_factory=lambda: _array([0, -3, -1]))

    #: "Displacing a Vector or a Frame in Fixed Frame" / "... in Body Frame":
    #: T = Trans(p) Rot(omega_hat, theta), applied to T_sb = (R_sb, p_sb).
    displacement_omega_hat: np.ndarray = field(default_factory=lambda: _array([0, 0, 1]))
    displacement_theta: float = math.pi / 2
    displacement_p: np.ndarray = field(default_factory=lambda: _array([0, 2, 0]))
    #: Their results (Lynch & Park, Example 3.19): T_sb' = T T_sb and T_sb'' = T_sb T.
    T_sb_fixed: np.ndarray = field(
        default_factory=lambda: _array([[0, 1, 0, 2], [0, 0, 1, 2], [1, 0, 0, 0], [0, 0, 0, 1]])
    )
    T_sb_body: np.ndarray = field(
        default_factory=lambda: _array([[0, 0, 1, 0], [-1, 0, 0, -4], [0, -1, 0, 0], [0, 0, 0, 1]])
    )


#: The slides' numbers.
SLIDE = SlideExamples()
