"""Wrong implementations, one classic mistake each, and textbook variants of the logarithm.

Each is a self-contained function of ``np``, ``math`` and the careful
student's :mod:`tests.implementations.slides` (for the parts it gets right),
so that :func:`cell_source` can write it into a notebook for the isolated
grader exactly as it runs in-process.  Each carries its verdict
(:func:`must_fail`): the groups that must catch it, each with a phrase of the
diagnosis that names the mistake.  ``tests/test_mutants.py`` grades each
against its verdict; ``tests/test_seeds.py`` grades them under many seeds.

Where a sample student of ``autograder/samples.py`` makes the same mistake,
the mutant is that sample's exercise cell (:func:`from_sample`): the sample
keeps the one copy of its code.
"""

from __future__ import annotations

import ast
import inspect
import math
import textwrap
from collections.abc import Callable
from pathlib import Path

import numpy as np

from autograder import samples
from autograder.cases import SPECS
from autograder.cases._common import SLIDE_EXAMPLES, WORKED_EXAMPLES
from tests.implementations import slides

#: The notebooks' own names for some of the careful student's functions (their ``hat`` is ``skew``).
NOTEBOOK_NAMES = {"hat": "skew", "vee": "unskew", "so3_exp": "exp3", "transform": "rp_to_trans",
                  "inverse": "trans_inv", "twist_matrix": "vec_to_se3"}


def from_sample(mistake: samples.Mistake, name: str, description: str, groups: dict[str, str]) -> Callable:
    """The function of a sample student's exercise cell, as the mutant ``name``, with its verdict.

    The cell runs on the careful student's functions, under the names the
    notebooks give them; :func:`cell_source` writes it back as it is.
    ``description`` and ``groups`` are its verdict (:func:`must_fail`).
    """
    namespace = {**vars(slides), **{mine: getattr(slides, theirs) for mine, theirs in NOTEBOOK_NAMES.items()}}
    exec(compile(mistake.cell, f"<the cell of sample {mistake.student}>", "exec"), namespace)  # noqa: S102
    function = namespace[mistake.function]
    function.sample = mistake
    function.__name__ = function.__qualname__ = name
    function.__module__ = __name__
    return must_fail(description, mistake.function, groups)(function)


def must_fail(mistake: str, function: str, groups: dict[str, str]) -> Callable[[Callable], Callable]:
    """Mark a mutant for :func:`corpus`: it makes ``mistake`` in ``function``.

    ``groups`` maps each group that must catch it to a phrase its hint must
    hold (the diagnosis that names the mistake); every other group must pass.
    """
    def mark(implementation):
        implementation.must_fail = (mistake, function, groups)
        return implementation
    return mark


def corpus() -> dict[str, tuple[str, Callable, dict[str, str]]]:
    """Every marked mutant, in the order of this file: mistake -> (function, implementation, groups)."""
    marked = [value for value in globals().values() if callable(value) and hasattr(value, "must_fail")]
    return {value.must_fail[0]: (value.must_fail[1], value, value.must_fail[2]) for value in marked}


# ------------------------------------------------------------------ the phrases the diagnoses must hold

NOT_INTEGERS = "this is not about integer inputs"
NOT_LISTS = "this is not about lists and tuples"
SNAPPED_PI = "your theta is pi exactly, but this R is a rotation by "
SNAPPED_ZERO = "your theta is 0 (the R = I branch), but this R is a rotation by"
BRANCH_SKIPPED = "But it is not taken here: computed, this R has tr R = -0.9999999999999998"
ACOS_NORM = "it is (R - R^T) / (2 sin(theta)) with theta = acos((tr R - 1)/2)"
ACOS_THETA_OFF = "whose sine"
ACOS_LOG3 = "is the general formula (R - R^T) theta / (2 sin(theta)) with theta = acos"
ZERO_AT_PI = "your result is 0, the log of R = I, but this R is a rotation by pi"
TWO_CAUSES_OF_ZERO = "Two things give 0 here"
DEGREES = "in degrees: the lecture's angles are in radians"
BEYOND_PI = "Rot(omega_hat, theta) = Rot(-omega_hat, 2 pi - theta)"
WRONG_SIGN = "the axis has the wrong sign"
LOG_OF_RT = "this is the log of R^T, the rotation by -theta"
GENERAL_AXIS = "your theta is accurate, but omega_hat is off"
NAN_AT_PI = "the result holds NaN. At theta = pi, R - R^T = 0"
R33_FORMULA = "formulas divide by zero here"
T_ITSELF = "this is T itself, not its inverse"
NEGATIVE = "Rot(omega_hat, -theta) = Rot(-omega_hat, theta)"
NOT_DIVIDED = "it is (r32 - r23, r13 - r31, r21 - r12) / 2 = sin(theta) omega_hat, not yet divided"
NOT_HALVED = "it is (r32 - r23, r13 - r31, r21 - r12) = 2 sin(theta) omega_hat, not yet divided by 2 sin(theta)"
ZERO_AXIS = "omega_hat came out 0: at theta = pi, R - R^T = 0"
ZERO_DIVISION_AT_PI = "at theta = pi, sin(theta) = 0"
NOT_SKEW = "a skew-symmetric matrix: build it from the vector"
BOTTOM_ROW = "is again a transformation: its bottom row is exactly [0, 0, 0, 1]"

ORDER = "Lynch & Park's twist is V = (omega, v), the angular part first"
READ_AS_V_OMEGA = "you read V as (v, omega)"
G_SIGN = "G(theta) has a wrong sign"
P_ONLY = "your v theta is p, the answer for R = I (a pure translation)"
LOG6_SNAPPED_PI = "your rotation block has theta = pi, but this R is a rotation by"
DROPPED_ROTATION = "took its small rotation for none"
SNAPPED_TRANSLATION = "your result is a pure translation (omega = 0), but this R is a rotation by a small angle"
LOG6_NAN = "1/theta - cot(theta/2)/2 is inf - inf"
LOG3_DIGITS = "that log3 loses digits near pi"
LOG3_PI_SKIPPED = "has a theta = pi branch that works: it gives the right log for Rot((1, 2, 2)/3, pi)"
RIGHT_STEP = "and that step is right: what is wrong is"


def wrong_on_floats(phrase: str, *groups: str, integers: bool = True, lists: bool = True,
                    examples: str = SLIDE_EXAMPLES) -> dict[str, str]:
    """The expected failures of a mistake that every float input shows.

    Parameters
    ----------
    phrase
        What the hint must say on the ``examples`` group, the random cases and ``groups``.
    *groups
        The spec's edge groups that catch the mistake too.
    integers, lists
        Whether the integer and the list-and-tuple groups fail as well; they are told that the mistake
        is not about their inputs (the float version fails too).
    examples
        The name of the function's first group (the second assignment's are its worked examples).

    Returns
    -------
    dict
        group that must fail -> a phrase its hint must hold.
    """
    expected = dict.fromkeys((examples, "random", *groups), phrase)
    if integers:
        expected["integer input"] = NOT_INTEGERS
    if lists:
        expected["lists and tuples"] = NOT_LISTS
    return expected


# ------------------------------------------------------------------ notebook 1


skew_transposed = from_sample(samples.SKEW_TRANSPOSED, "skew_transposed",
    "skew transposed", wrong_on_floats("[omega]^T"))


@must_fail("skew keeps integers", "skew", {
    "integer input": "only integer inputs fail (the float version passes): your result is an integer array"})
def skew_keeps_integers(omega):
    w1, w2, w3 = omega
    return np.array([[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]])


@must_fail("unskew reads the wrong entries", "unskew", wrong_on_floats("-omega"))
def unskew_wrong_entries(W):
    W = np.asarray(W, dtype=float)
    return np.array([W[1, 2], W[2, 0], W[0, 1]])


@must_fail("rodrigues with (1 + cos)", "rodrigues", wrong_on_floats(
    # (not "lists and tuples": its angles are 90 deg, where 1 + cos = 1 - cos)
    "(1 + cos theta)", "theta = 0", "theta = pi", lists=False))
def rodrigues_one_plus_cos(omega_hat, theta):
    K = slides.skew(omega_hat)
    return np.eye(3) + math.sin(theta) * K + (1 + math.cos(theta)) * K @ K


@must_fail("rodrigues converts theta from degrees", "rodrigues", wrong_on_floats(
    "theta converted from degrees", "theta = pi"))
def rodrigues_converts_degrees(omega_hat, theta):
    return slides.rodrigues(omega_hat, np.radians(theta))  # theta was in radians already


@must_fail("rodrigues without the square", "rodrigues", wrong_on_floats(
    "not squared", "theta = pi"))
def rodrigues_no_square(omega_hat, theta):
    K = slides.skew(omega_hat)
    return np.eye(3) + math.sin(theta) * K + (1 - math.cos(theta)) * K


@must_fail("rodrigues subtracting the last term", "rodrigues", wrong_on_floats(
    "subtracts the last term", "theta = pi"))
def rodrigues_minus_square(omega_hat, theta):
    K = slides.skew(omega_hat)
    return np.eye(3) + math.sin(theta) * K - (1 - math.cos(theta)) * K @ K


@must_fail("rodrigues converts theta to degrees", "rodrigues", wrong_on_floats(
    "theta converted to degrees", "theta = pi"))
def rodrigues_converts_to_degrees(omega_hat, theta):
    return slides.rodrigues(omega_hat, np.degrees(theta))  # np.sin and np.cos take radians


@must_fail("rodrigues truncating integers", "rodrigues", {
    "integer input": "depends on the type of its input"})
def rodrigues_truncates_integers(omega_hat, theta):
    """An array made from the input keeps its dtype: with an integer axis the floats are truncated."""
    w = np.asarray(omega_hat)
    R = np.zeros((3, 3), dtype=w.dtype)
    R[:, :] = slides.rodrigues(w, theta)
    return R.astype(float)


@must_fail("exp3 does not normalise the axis", "exp3", wrong_on_floats(
    "w = unskew(W) itself as the axis", "theta = pi", "tiny theta"))
def exp3_unnormalised(W):
    w = slides.unskew(W)
    theta = float(np.linalg.norm(w))
    if theta == 0:
        return np.eye(3)
    K = slides.skew(w)  # should be skew(w / theta)
    return np.eye(3) + math.sin(theta) * K + (1 - math.cos(theta)) * K @ K


exp3_divides_by_zero = from_sample(samples.EXP3_ZERO_DIVISION, "exp3_divides_by_zero",
    "exp3 divides by zero at W = 0", {"W = 0": "0/0 = nan"})


@must_fail("exp3 returns the zero matrix at W = 0", "exp3", {
    "W = 0": "e^0 is the identity, not the zero matrix"})
def exp3_zero_matrix_at_zero(W):
    w = slides.unskew(W)
    if np.linalg.norm(w) == 0:
        return np.zeros((3, 3))  # e^0 is I
    return slides.exp3(W)


@must_fail("exp3 returns I below a threshold", "exp3", {
    "tiny theta": "your result is exactly I for this tiny theta"})
def exp3_identity_below_threshold(W):
    w = slides.unskew(W)
    if np.linalg.norm(w) < 1e-6:  # Modern Robotics' NearZero
        return np.eye(3)
    return slides.exp3(W)


@must_fail("exp3 reads the axis of W^T", "exp3", wrong_on_floats(
    "this is R^T", "tiny theta"))
def exp3_axis_from_transpose(W):
    return slides.exp3(np.asarray(W, dtype=float).T)  # unskew(W^T) = -w: the rotation by -theta


# ------------------------------------------------------------------ notebook 2: axis_angle


@must_fail("axis_angle NaN at R = I", "axis_angle", {
    "R = I": "the result holds NaN: at R = I"})
def axis_angle_nan_at_identity(R):
    R = np.asarray(R, dtype=float)
    s = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    if (np.trace(R) - 1) / 2 > -0.5:
        return s / np.linalg.norm(s), math.atan2(np.linalg.norm(s), (np.trace(R) - 1) / 2)
    return slides.axis_angle(R)


@must_fail("axis_angle takes R - R^T = 0 for R = I", "axis_angle", {
    "theta = pi about x": "theta = 0 is the answer for R = I", "theta = pi about y": "theta = 0 is the answer for R = I",
    "theta = pi about z": "theta = 0 is the answer for R = I",
    "theta = pi about other axes": "theta = 0 is the answer for R = I"})
def axis_angle_identity_by_symmetry(R):
    """Takes R - R^T = 0 for R = I: it is 0 at theta = pi too."""
    R = np.asarray(R, dtype=float)
    s = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    if np.linalg.norm(s) == 0:
        return np.array([1.0, 0.0, 0.0]), 0.0
    return slides.axis_angle(R)


@must_fail("axis_angle returns the zero axis at R = I", "axis_angle", {
    "R = I": "yours is the zero vector"})
def axis_angle_zero_axis_at_identity(R):
    """R = I: 'the axis is undefined', so the zero vector -- not a unit axis."""
    R = np.asarray(R, dtype=float)
    if np.array_equal(R, np.eye(3)):
        return np.zeros(3), 0.0
    return slides.axis_angle(R)


@must_fail("axis_angle returns a negative theta", "axis_angle", {
    **{g.name: NEGATIVE for g in SPECS["axis_angle"].groups if g.name not in ("R = I", "input not modified")},
    "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS})
def axis_angle_negative_angle(R):
    """Rot(w, theta) = Rot(-w, -theta), taken the wrong way: theta comes out negative."""
    omega_hat, theta = slides.axis_angle(R)
    return -omega_hat, -theta


def _axis_undivided(R, scale):
    """``scale`` (r32 - r23, r13 - r31, r21 - r12) taken for omega_hat in the general case (right elsewhere)."""
    R = np.asarray(R, dtype=float)
    omega_hat, theta = slides.axis_angle(R)
    if theta == 0.0 or abs(theta - math.pi) < 1e-12 or (np.trace(R) - 1) / 2 < -0.5:
        return omega_hat, theta
    return scale * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]), theta


@must_fail("axis_angle not divided by sin theta", "axis_angle", wrong_on_floats(
    NOT_DIVIDED, "tiny theta"))
def axis_angle_not_divided(R):
    """(r32 - r23, r13 - r31, r21 - r12) / 2 = sin(theta) omega_hat, not divided by sin(theta)."""
    return _axis_undivided(R, 0.5)


@must_fail("axis_angle not divided by 2 sin theta", "axis_angle", wrong_on_floats(
    NOT_HALVED, "tiny theta"))
def axis_angle_not_halved(R):
    """(r32 - r23, r13 - r31, r21 - r12) = 2 sin(theta) omega_hat, taken for omega_hat."""
    return _axis_undivided(R, 1.0)


@must_fail("axis_angle with only the general formula (acos)", "axis_angle", {
    "theta = pi about x": ZERO_AXIS, "theta = pi about y": ZERO_AXIS, "theta = pi about z": ZERO_AXIS,
    "theta = pi about other axes": ZERO_AXIS, "tiny theta": ACOS_THETA_OFF, "theta just below pi": ACOS_NORM})
def axis_angle_general_acos_only(R):
    """acos and (R - R^T) / (2 sin theta) everywhere but R = I: the zero axis at theta = pi."""
    R = np.asarray(R, dtype=float)
    theta = math.acos(max(-1.0, min(1.0, (np.trace(R) - 1) / 2)))
    if theta == 0.0:
        return np.array([1.0, 0.0, 0.0]), 0.0
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * math.sin(theta))
    return w, theta


@must_fail("axis_angle with acos unclipped", "axis_angle", {
    "theta = pi about other axes": BRANCH_SKIPPED, "tiny theta": ACOS_THETA_OFF, "theta just below pi": ACOS_NORM})
def axis_angle_unclipped_acos(R):
    """acos first, unclipped: (tr R - 1)/2 = -1 - 4.4e-16 gives nan."""
    R = np.asarray(R, dtype=float)
    theta = np.arccos((np.trace(R) - 1) / 2)
    if theta < 1e-12:
        return np.array([1.0, 0.0, 0.0]), 0.0
    if abs(theta - np.pi) < 1e-9:
        return slides.axis_angle(R)[0], np.pi
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * np.sin(theta))
    return w, float(theta)


@must_fail("axis_angle without the sign near pi", "axis_angle", {
    "random": WRONG_SIGN, "theta near pi": WRONG_SIGN, "theta just below pi": WRONG_SIGN})
def axis_angle_wrong_sign_near_pi(R):
    """The robust recipe without its last step: the sign of the symmetric part's axis is left to chance."""
    R = np.asarray(R, dtype=float)
    s = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    c = 0.5 * (np.trace(R) - 1.0)
    theta = math.atan2(np.linalg.norm(s), c)
    if c >= -0.5:
        return slides.axis_angle(R)
    B = 0.5 * (R + R.T) - c * np.eye(3)
    k = int(np.argmax(np.diag(B)))
    return B[:, k] / np.linalg.norm(B[:, k]), theta


@must_fail("axis_angle with the general axis near pi", "axis_angle", {
    "theta just below pi": GENERAL_AXIS})
def axis_angle_general_axis_near_pi(R):
    """theta from atan2, but the axis from (R - R^T) / (2 sin theta) everywhere except theta = pi exactly."""
    R = np.asarray(R, dtype=float)
    s = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    sin_theta = float(np.linalg.norm(s))
    theta = math.atan2(sin_theta, 0.5 * (np.trace(R) - 1.0))
    if sin_theta == 0.0:
        return slides.axis_angle(R)
    return s / sin_theta, theta


def _slide_algorithm(R, identity_test, pi_test):
    """The slides' algorithm (acos, the three formulas at theta = pi), with the tests given."""
    R = np.asarray(R, dtype=float)
    trace = float(np.trace(R))
    if identity_test(R, trace):
        return np.array([1.0, 0.0, 0.0]), 0.0
    if pi_test(trace):
        k = int(np.argmax(np.diag(R)))
        column = R[:, k] + np.eye(3)[:, k]  # (r1k, r2k, r3k) with 1 added to r_kk
        return column / math.sqrt(2 * (1 + R[k, k])), math.pi
    theta = math.acos(max(-1.0, min(1.0, (trace - 1) / 2)))
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * math.sin(theta))
    return w, theta


@must_fail("axis_angle with an exact trace test", "axis_angle", {
    "theta = pi about other axes": BRANCH_SKIPPED, "tiny theta": ACOS_THETA_OFF, "theta just below pi": ACOS_NORM})
def axis_angle_exact_trace(R):
    """tr R == -1 tested exactly (and R = I as tr R == 3)."""
    return _slide_algorithm(R, lambda R, t: t == 3, lambda t: t == -1)


@must_fail("axis_angle with |tr R + 1| < 1e-4", "axis_angle", {
    "theta near pi": SNAPPED_PI, "tiny theta": SNAPPED_ZERO, "theta just below pi": SNAPPED_PI})
def axis_angle_trace_tolerance_1e4(R):
    """The slides' algorithm with |tr R + 1| < 1e-4: snaps theta within 1e-2 of pi."""
    return _slide_algorithm(R, lambda R, t: abs(t - 3) < 1e-4, lambda t: abs(t + 1) < 1e-4)


@must_fail("axis_angle with |cos theta + 1| < 1e-4", "axis_angle", {
    "theta near pi": SNAPPED_PI, "tiny theta": SNAPPED_ZERO, "theta just below pi": SNAPPED_PI})
def axis_angle_cosine_tolerance_1e4(R):
    """|cos(theta) + 1| < 1e-4: snaps theta within 1.4e-2 of pi (the issue's slide-style axis_angle)."""
    return _slide_algorithm(R, lambda R, t: abs((t - 1) / 2 - 1) < 1e-4, lambda t: abs((t - 1) / 2 + 1) < 1e-4)


@must_fail("axis_angle with |tr R + 1| < 1e-6", "axis_angle", {
    "theta near pi": SNAPPED_PI, "tiny theta": SNAPPED_ZERO, "theta just below pi": SNAPPED_PI})
def axis_angle_trace_tolerance_1e6(R):
    return _slide_algorithm(R, lambda R, t: abs(t - 3) < 1e-6, lambda t: abs(t + 1) < 1e-6)


@must_fail("axis_angle with |tr R + 1| < 1e-9", "axis_angle", {
    "tiny theta": SNAPPED_ZERO, "theta just below pi": ACOS_NORM})
def axis_angle_trace_tolerance_1e9(R):
    return _slide_algorithm(R, lambda R, t: abs(t - 3) < 1e-9, lambda t: abs(t + 1) < 1e-9)


@must_fail("axis_angle with np.isclose", "axis_angle", {
    "theta near pi": SNAPPED_PI, "tiny theta": SNAPPED_ZERO, "theta just below pi": SNAPPED_PI})
def axis_angle_isclose(R):
    return _slide_algorithm(R, lambda R, t: bool(np.isclose(t, 3)), lambda t: bool(np.isclose(t, -1)))


@must_fail("axis_angle with np.allclose(R, I)", "axis_angle", {
    "tiny theta": ACOS_THETA_OFF, "theta just below pi": ACOS_NORM})
def axis_angle_allclose_identity(R):
    """R = I tested with np.allclose(R, I); theta = pi with a tight tolerance."""
    return _slide_algorithm(R, lambda R, t: bool(np.allclose(R, np.eye(3))), lambda t: abs(t + 1) < 1e-12)


# ------------------------------------------------------------------ notebook 2: log3


log3_textbook_acos = from_sample(samples.LOG3_TEXTBOOK, "log3_textbook_acos",
    "log3 textbook with acos", {
        "tiny theta": SNAPPED_ZERO, "theta just below pi": ACOS_LOG3})
log3_modern_robotics = from_sample(samples.LOG3_MODERN_ROBOTICS, "log3_modern_robotics",
    "log3 as Modern Robotics' MatrixLog3", {
        "theta = pi about other axes": BRANCH_SKIPPED, "tiny theta": TWO_CAUSES_OF_ZERO,
        "theta just below pi": ACOS_LOG3})


@must_fail("log3 with an exact trace test", "log3", {
    "theta = pi about other axes": BRANCH_SKIPPED, "tiny theta": TWO_CAUSES_OF_ZERO,
    "theta just below pi": ACOS_LOG3})
def log3_exact_trace(R):
    """log3 on the slides' algorithm with tr R == -1 tested exactly."""
    omega_hat, theta = axis_angle_exact_trace(R)
    return slides.skew(omega_hat * theta)


@must_fail("log3 with only the general formula (atan2)", "log3", {
    "R = I": "the result holds NaN: at R = I", "theta = pi about x": NAN_AT_PI, "theta = pi about y": NAN_AT_PI,
    "theta = pi about z": NAN_AT_PI, "theta = pi about other axes": NAN_AT_PI, "theta just below pi": GENERAL_AXIS})
def log3_general_only(R):
    R = np.asarray(R, dtype=float)
    s = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    theta = math.atan2(np.linalg.norm(s), (np.trace(R) - 1) / 2)
    return slides.skew(s / np.linalg.norm(s) * theta)


@must_fail("log3 with only the general formula (acos)", "log3", {
    "R = I": "the call divides by zero (ZeroDivisionError", "theta = pi about x": ZERO_AT_PI,
    "theta = pi about y": ZERO_AT_PI, "theta = pi about z": ZERO_AT_PI, "theta = pi about other axes": ZERO_AT_PI,
    "tiny theta": "rounds to exactly 1 here, so acos gives theta = 0 and sin(theta) = 0",
    "theta just below pi": ACOS_LOG3})
def log3_general_acos_only(R):
    """No theta = k pi branches at all: acos and (R - R^T) / (2 sin theta) everywhere."""
    R = np.asarray(R, dtype=float)
    theta = math.acos(max(-1.0, min(1.0, (np.trace(R) - 1) / 2)))
    return theta / (2 * math.sin(theta)) * (R - R.T)


@must_fail("log3 in Python floats, no branches", "log3", {
    "R = I": "the call divides by zero (ZeroDivisionError", "theta = pi about x": ZERO_DIVISION_AT_PI,
    "theta = pi about y": ZERO_DIVISION_AT_PI, "theta = pi about z": ZERO_DIVISION_AT_PI,
    "theta = pi about other axes": ZERO_DIVISION_AT_PI, "theta just below pi": GENERAL_AXIS})
def log3_general_python_floats(R):
    """atan2 and the general formula in Python floats: 0/0 raises ZeroDivisionError where numpy would give nan."""
    R = np.asarray(R, dtype=float)
    s = [0.5 * float(R[2, 1] - R[1, 2]), 0.5 * float(R[0, 2] - R[2, 0]), 0.5 * float(R[1, 0] - R[0, 1])]
    sin_theta = math.sqrt(sum(v * v for v in s))
    theta = math.atan2(sin_theta, (float(np.trace(R)) - 1) / 2)
    return slides.skew([v / sin_theta * theta for v in s])


@must_fail("log3 as omega_hat omega_hat^T theta", "log3", {
    **{g.name: NOT_SKEW for g in SPECS["log3"].groups if g.name not in ("R = I", "input not modified")},
    "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS})
def log3_outer_product(R):
    """[omega_hat] theta mistaken for omega_hat omega_hat^T theta: not skew-symmetric."""
    omega_hat, theta = slides.axis_angle(R)
    return np.outer(omega_hat, omega_hat) * theta


@must_fail("log3 with only the r33 formula at pi", "log3", {
    "theta = pi about x": R33_FORMULA, "theta = pi about y": R33_FORMULA})
def log3_r33_formula_only(R):
    R = np.asarray(R, dtype=float)
    s = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    c = (np.trace(R) - 1) / 2
    theta = math.atan2(np.linalg.norm(s), c)
    if c > -0.5:
        return slides.log3(R)
    column = 0.5 * (R + R.T)[:, 2] - c * np.eye(3)[:, 2]  # always the r33 formula
    omega_hat = column / np.linalg.norm(column)
    if omega_hat @ s < 0:
        omega_hat = -omega_hat
    return slides.skew(omega_hat * theta)


log3_isclose_snaps = from_sample(samples.LOG3_ISCLOSE, "log3_isclose_snaps",
    "log3 snapping with np.isclose(tr R, -1)", {
        "theta near pi": SNAPPED_PI, "theta just below pi": SNAPPED_PI})


@must_fail("log3 with |tr R + 1| < 1e-6", "log3", {
    "theta near pi": SNAPPED_PI, "tiny theta": SNAPPED_ZERO, "theta just below pi": SNAPPED_PI})
def log3_trace_tolerance_1e6(R):
    omega_hat, theta = axis_angle_trace_tolerance_1e6(R)
    return slides.skew(omega_hat * theta)


@must_fail("log3 with |tr R + 1| < 1e-9", "log3", {
    "tiny theta": SNAPPED_ZERO, "theta just below pi": ACOS_LOG3})
def log3_trace_tolerance_1e9(R):
    omega_hat, theta = axis_angle_trace_tolerance_1e9(R)
    return slides.skew(omega_hat * theta)


@must_fail("log3 with np.allclose(R, I)", "log3", {"tiny theta": TWO_CAUSES_OF_ZERO})
def log3_allclose_identity(R):
    if np.allclose(R, np.eye(3)):
        return np.zeros((3, 3))
    return slides.log3(R)


@must_fail("log3 with R^T - R", "log3", {
    "slide examples": LOG_OF_RT, "random": WRONG_SIGN, "theta near pi": WRONG_SIGN, "integer input": NOT_INTEGERS,
    "lists and tuples": NOT_LISTS, "tiny theta": LOG_OF_RT, "theta just below pi": WRONG_SIGN})
def log3_transposed_difference(R):
    """(R^T - R) where (R - R^T) belongs: the log of R^T."""
    return -slides.log3(R)


@must_fail("log3 returns the vector", "log3", {
    **{g.name: "not the vector omega_hat theta" for g in SPECS["log3"].groups},
    "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS,
    "input not modified": "the result must have shape (3, 3)"})
def log3_returns_the_vector(R):
    omega_hat, theta = slides.axis_angle(R)
    return omega_hat * theta


@must_fail("log3 in degrees", "log3", {
    **{g.name: DEGREES for g in SPECS["log3"].groups if g.name not in ("R = I", "input not modified")},
    "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS})
def log3_degrees(R):
    omega_hat, theta = slides.axis_angle(R)
    return slides.skew(omega_hat * math.degrees(theta))


@must_fail("log3 returns theta in (pi, 2 pi)", "log3", wrong_on_floats(
    BEYOND_PI, "theta near pi", "tiny theta", "theta just below pi"))
def log3_beyond_pi(R):
    omega_hat, theta = slides.axis_angle(R)
    if theta == 0:
        return np.zeros((3, 3))
    return slides.skew(-omega_hat * (2 * math.pi - theta))


@must_fail("log3 needs arrays", "log3", {
    "lists and tuples": "only lists and tuples fail (the float version passes): with lists and tuples the call "
                        "raises AttributeError"})
def log3_needs_arrays(R):
    half_difference = (R - R.T) / 2  # R must be an array: .T of a list fails
    return slides.log3(R) + 0 * half_difference


# ------------------------------------------------------------------ notebook 2: rotation_angle


@must_fail("rotation_angle by acos", "rotation_angle", {
    "tiny theta": "your theta is acos((tr R - 1)/2)", "theta just below pi": "your theta is acos((tr R - 1)/2)"})
def rotation_angle_acos(R):
    R = np.asarray(R, dtype=float)
    return float(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1)))


@must_fail("rotation_angle by acos, unclipped", "rotation_angle", {
    "theta = pi": "lies a rounding error outside [-1, 1], where np.arccos gives nan",
    "tiny theta": "your theta is acos((tr R - 1)/2)", "theta just below pi": "your theta is acos((tr R - 1)/2)"})
def rotation_angle_unclipped_acos(R):
    R = np.asarray(R, dtype=float)
    return float(np.arccos((np.trace(R) - 1) / 2))


@must_fail("rotation_angle by asin", "rotation_angle", {
    **wrong_on_floats("this is pi - theta", "theta near pi", "theta just below pi"),
    "theta = pi": "sin(theta) = 0 both at theta = 0 (R = I) and at theta = pi"})
def rotation_angle_asin(R):
    R = np.asarray(R, dtype=float)
    return math.asin(min(1.0, 0.5 * math.hypot(R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1])))


@must_fail("rotation_angle in degrees", "rotation_angle", {
    **{g.name: DEGREES for g in SPECS["rotation_angle"].groups if g.name not in ("R = I", "input not modified")},
    "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS})
def rotation_angle_degrees(R):
    return math.degrees(slides.rotation_angle(R))


# ------------------------------------------------------------------ notebook 3


@must_fail("rp_to_trans transposed", "rp_to_trans", wrong_on_floats("this is T^T"))
def rp_to_trans_transposed(R, p):
    return slides.rp_to_trans(R, p).T


@must_fail("rp_to_trans with R^T", "rp_to_trans", {
    # the slides' R_sa, R_sb, R_sc are symmetric: only random rotations tell R^T from R
    "random": "your top-left block is R^T", "integer input": NOT_INTEGERS})
def rp_to_trans_R_transposed(R, p):
    return slides.rp_to_trans(np.asarray(R, dtype=float).T, p)


@must_fail("trans_to_rp returns a (3, 1) column", "trans_to_rp", {
    **wrong_on_floats("1-D"),
    "input not modified": "is a column of shape (3, 1), not a 1-D vector"})
def trans_to_rp_column(T):
    T = np.array(T, dtype=float)
    return T[:3, :3], T[:3, 3:]  # a (3, 1) column


@must_fail("trans_to_rp returns R^T", "trans_to_rp", {"random": "this R is the transpose"})
def trans_to_rp_transposed_R(T):
    T = np.array(T, dtype=float)
    return T[:3, :3].T, T[:3, 3]


@must_fail("trans_to_rp reads p from the bottom row", "trans_to_rp", wrong_on_floats(
    "this p is the bottom row of T"))
def trans_to_rp_bottom_row(T):
    T = np.array(T, dtype=float)
    return T[:3, :3], T[3, :3]


trans_inv_R_not_RT = from_sample(samples.TRANS_INV_R, "trans_inv_R_not_RT",
    "trans_inv uses R instead of R^T", wrong_on_floats(
        "with R^T where you used R", lists=False))
trans_inv_no_minus = from_sample(samples.TRANS_INV_NO_MINUS, "trans_inv_no_minus",
    "trans_inv without the minus sign", wrong_on_floats(
        "the minus sign is missing"))


@must_fail("trans_inv with -p", "trans_inv", {
    **wrong_on_floats("your translation is -p"),
    # on T_sb, -p and R^T p are the same vector: both mistakes are named there
    "slide examples": "fits more than one mistake"})
def trans_inv_unrotated(T):
    R, p = slides.trans_to_rp(T)
    return slides.rp_to_trans(R.T, -p)


@must_fail("trans_inv with the block R", "trans_inv", wrong_on_floats(
    "your rotation block is R", lists=False))
def trans_inv_block_not_transposed(T):
    R, p = slides.trans_to_rp(T)
    return slides.rp_to_trans(R, -R.T @ p)


@must_fail("trans_inv with -R p", "trans_inv", wrong_on_floats(
    "your translation is -R p", lists=False))
def trans_inv_translation_with_R(T):
    R, p = slides.trans_to_rp(T)
    return slides.rp_to_trans(R.T, -R @ p)


@must_fail("trans_inv with a bottom row of zeros", "trans_inv", wrong_on_floats(
    BOTTOM_ROW, "T = I"))
def trans_inv_bottom_row_zero(T):
    R, p = slides.trans_to_rp(T)
    out = np.zeros((4, 4))  # forgets the 1 in the corner
    out[:3, :3], out[:3, 3] = R.T, -R.T @ p
    return out


@must_fail("trans_inv returns T", "trans_inv", wrong_on_floats(T_ITSELF))
def trans_inv_returns_T(T):
    return np.array(T, dtype=float)  # right on T_sb and I, which are their own inverses


@must_fail("trans_inv modifies its input", "trans_inv", {
    "input not modified": "the call changed its input T in place"})
def trans_inv_in_place(T):
    T = np.asarray(T, dtype=float)  # no copy for a float array: the caller's T is overwritten
    R, p = T[:3, :3].copy(), T[:3, 3].copy()
    T[:3, :3] = R.T
    T[:3, 3] = -R.T @ p
    return T


def trans_inv_general(T):
    """A general matrix inverse: right by meaning, so it passes; the notebook says why it is still not the lesson."""
    return np.linalg.inv(np.asarray(T, dtype=float))


@must_fail("to_homogeneous prepends the 1", "to_homogeneous", {
    "slide examples": "your 1 is the first entry", "2-D points": "your 1 is the first entry",
    "3-D points": "your 1 is the first entry", "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS})
def to_homogeneous_prepends(x):
    return np.append(1.0, np.asarray(x, dtype=float))


@must_fail("to_homogeneous appends 0", "to_homogeneous", {
    "slide examples": "your last entry is 0", "2-D points": "your last entry is 0",
    "3-D points": "your last entry is 0", "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS})
def to_homogeneous_appends_zero(x):
    return np.append(np.asarray(x, dtype=float), 0.0)


from_homogeneous_no_division = from_sample(samples.FROM_H_NO_DIVISION, "from_homogeneous_no_division",
    "from_homogeneous does not divide by w", {
        "w != 1 (up to scale)": "divide them by w"})


def _from_homogeneous_with(xh, euclidean):
    """``euclidean(x, w)`` of ``xh = (x, w)``, after the careful student's check for w = 0."""
    xh = np.asarray(xh, dtype=float)
    if xh[-1] == 0:
        raise ValueError("w = 0")
    return euclidean(xh[:-1], xh[-1])


@must_fail("from_homogeneous divides by |w|", "from_homogeneous", {
    "w != 1 (up to scale)": "divides by |w|"})
def from_homogeneous_abs_w(xh):
    return _from_homogeneous_with(xh, lambda x, w: x / abs(w))


@must_fail("from_homogeneous multiplies by w", "from_homogeneous", {
    "w != 1 (up to scale)": "your result multiplies by w"})
def from_homogeneous_multiplies(xh):
    return _from_homogeneous_with(xh, lambda x, w: x * w)


@must_fail("from_homogeneous returns a value at w = 0", "from_homogeneous", {
    "w = 0": "no Euclidean coordinates, so no value is right"})
def from_homogeneous_drops_w_at_zero(xh):
    xh = np.asarray(xh, dtype=float)
    if xh[-1] == 0:
        return xh[:-1]  # a value instead of ValueError
    return xh[:-1] / xh[-1]


@must_fail("from_homogeneous divides an integer array in place", "from_homogeneous", {
        "integer input": "only integer inputs fail (the float version passes): with integer inputs the call raises"})
def from_homogeneous_divides_integers_in_place(xh):
    xh = np.array(xh)  # a copy, but of the input's dtype: integer for integer input
    if xh[-1] == 0:
        raise ValueError("w = 0")
    xh /= xh[-1]  # an integer array cannot hold the quotient
    return xh[:-1]


@must_fail("from_homogeneous divides by w = 0", "from_homogeneous", {
    "w = 0": "your result holds inf or nan: it divided by w = 0"})
def from_homogeneous_divides_by_zero(xh):
    xh = np.asarray(xh, dtype=float)
    return xh[:-1] / xh[-1]  # inf / nan at w = 0, with a warning only


@must_fail("from_homogeneous raises ZeroDivisionError", "from_homogeneous", {
    "w = 0": "the call raises ZeroDivisionError, and the exercise asks for ValueError"})
def from_homogeneous_zero_division_error(xh):
    *x, w = (float(v) for v in xh)
    return np.array([v / w for v in x])  # Python floats: ZeroDivisionError at w = 0


@must_fail("from_homogeneous divides in place", "from_homogeneous", {
    "input not modified": "the call changed its input xh in place"})
def from_homogeneous_in_place(xh):
    xh = np.asarray(xh, dtype=float)
    if xh[-1] == 0:
        raise ValueError("w = 0")
    xh /= xh[-1]  # divides the caller's array
    return xh[:-1]


@must_fail("transform_point forgets p", "transform_point", wrong_on_floats(
    "translation p is missing"))
def transform_point_no_translation(T, x):
    R, p = slides.trans_to_rp(T)
    return R @ np.asarray(x, dtype=float)


@must_fail("transform_point keeps the homogeneous 1", "transform_point", {
    **wrong_on_floats("homogeneous 4-vector"),
    "input not modified": "one entry too many"})
def transform_point_homogeneous(T, x):
    return np.asarray(T, dtype=float) @ slides.to_homogeneous(x)  # keeps the 1


@must_fail("transform_point keeps integers", "transform_point", {
    "integer input": "only integer inputs fail (the float version passes): your result is an integer array"})
def transform_point_keeps_integers(T, x):
    return (np.asarray(T) @ np.append(np.asarray(x), 1))[:3]  # integer in, integer out


@must_fail("transform_point uses R^T", "transform_point", {
    # the slides' R_sb and R_sc are symmetric: only random transforms tell R^T from R
    "random": "your result is R^T x + p"})
def transform_point_transposed(T, x):
    R, p = slides.trans_to_rp(T)
    return R.T @ np.asarray(x, dtype=float) + p


@must_fail("transform_point applies T^-1", "transform_point", wrong_on_floats(
    "T^-1 applied to x", lists=False))
def transform_point_inverse(T, x):
    return slides.transform_point(slides.trans_inv(T), x)


@must_fail("transform_point without the rotation", "transform_point", wrong_on_floats(
    "the rotation is missing"))
def transform_point_no_rotation(T, x):
    R, p = slides.trans_to_rp(T)
    return np.asarray(x, dtype=float) + p


@must_fail("transform_point rotates p too", "transform_point", wrong_on_floats(
    "your result is R (x + p)"))
def transform_point_rotates_p(T, x):
    R, p = slides.trans_to_rp(T)
    return R @ (np.asarray(x, dtype=float) + p)


# ------------------------------------------------------------------ notebook 4


displace_fixed_swapped = from_sample(samples.DISPLACE_SWAPPED, "displace_fixed_swapped",
    "displace_fixed and displace_body swapped (fixed)", wrong_on_floats(
        "T multiplies from the left", "pure rotation and pure translation"))


@must_fail("displace_fixed and displace_body swapped (body)", "displace_body", wrong_on_floats(
    "T multiplies from the right", "pure rotation and pure translation"))
def displace_body_swapped(T_sb, T):
    return slides.displace_fixed(T_sb, T)


@must_fail("displace_fixed keeps integers", "displace_fixed", {
    "integer input": "only integer inputs fail"})
def displace_fixed_keeps_integers(T_sb, T):
    return np.asarray(T) @ np.asarray(T_sb)


def _slide_frames():
    """T_sb and T_sc of the slide "Representing a Configuration"."""
    return (slides.rp_to_trans([[0, 0, 1], [0, -1, 0], [1, 0, 0]], [0, -2, 0]),
            slides.rp_to_trans([[-1, 0, 0], [0, 0, 1], [0, 1, 0]], [-1, 1, 0]))


def _worked(R_z):
    """The worked numbers of notebook 4, with the displacement's rotation block given."""
    T_sb, T_sc = _slide_frames()
    T = slides.rp_to_trans(np.eye(3), [0, 2, 0]) @ slides.rp_to_trans(R_z, [0, 0, 0])
    T_bc = slides.trans_inv(T_sb) @ T_sc
    return {"T_bc": T_bc, "T_cb": slides.trans_inv(T_bc), "T_sb_fixed": T @ T_sb, "T_sb_body": T_sb @ T}


def _worked_with(**replaced):
    """The right worked numbers of notebook 4 but ``replaced``: name -> its wrong value, of (T_sb, T_sc)."""
    values = _worked(slides.rodrigues([0, 0, 1], math.pi / 2))
    T_sb, T_sc = _slide_frames()
    values.update({name: wrong(T_sb, T_sc) for name, wrong in replaced.items()})
    return values


@must_fail("worked numbers in degrees", "worked_numbers", {
    "T_sb_fixed": "your T turns by 90 radians", "T_sb_body": "your T turns by 90 radians"})
def worked_numbers_degrees():
    return _worked(slides.rodrigues([0, 0, 1], 90))  # 90 radians


@must_fail("worked numbers without the inverse", "worked_numbers", {
    "T_cb": "this is T_bc itself"})
def worked_numbers_no_inverse():
    values = _worked(slides.rodrigues([0, 0, 1], math.pi / 2))
    values["T_cb"] = values["T_bc"]
    return values


@must_fail("worked numbers with Rot Trans", "worked_numbers", {
    "T_sb_fixed": "rotates the translation too", "T_sb_body": "rotates the translation too"})
def worked_numbers_rotate_translation():
    T_sb, _ = _slide_frames()
    T = slides.rp_to_trans(slides.rodrigues([0, 0, 1], math.pi / 2), [0, 0, 0]) @ slides.rp_to_trans(np.eye(3), [0, 2, 0])
    values = _worked(slides.rodrigues([0, 0, 1], math.pi / 2))
    values.update(T_sb_fixed=T @ T_sb, T_sb_body=T_sb @ T)
    return values


@must_fail("worked numbers with T_bc = T_sc^-1 T_sb", "worked_numbers", {
    "T_bc": "this is T_cb = T_sc^-1 T_sb"})
def worked_numbers_unchained():
    return _worked_with(T_bc=lambda T_sb, T_sc: slides.trans_inv(T_sc) @ T_sb)  # that is T_cb


@must_fail("worked numbers with T_bc = T_sc T_sb^-1", "worked_numbers", {
    "T_bc": "whose subscripts do not chain"})
def worked_numbers_wrong_order():
    return _worked_with(T_bc=lambda T_sb, T_sc: T_sc @ slides.trans_inv(T_sb))  # the factors in the wrong order


@must_fail("worked numbers with -p_bc", "worked_numbers", {"T_cb": "your position is -p_bc"})
def worked_numbers_minus_p():
    values = _worked(slides.rodrigues([0, 0, 1], math.pi / 2))
    R_bc, p_bc = slides.trans_to_rp(values["T_bc"])
    values["T_cb"] = slides.rp_to_trans(R_bc.T, -p_bc)  # -p_bc, not -R_bc^T p_bc
    return values


# ------------------------------------------------------------------ notebook 5: twists and the adjoint


vec_to_se3_wrong_order = from_sample(samples.VEC_TO_SE3_V_OMEGA, "vec_to_se3_wrong_order",
    "vec_to_se3 reads V as (v, omega)", {
        WORKED_EXAMPLES: READ_AS_V_OMEGA, "random": READ_AS_V_OMEGA, "omega = 0 (a pure translation)": ORDER,
        "v = 0 (a pure rotation)": ORDER, "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS})


@must_fail("vec_to_se3 with [omega]^T", "vec_to_se3", wrong_on_floats(
    "[omega]^T = -[omega]", "v = 0 (a pure rotation)", examples=WORKED_EXAMPLES))
def vec_to_se3_transposed_omega(V):
    S = slides.vec_to_se3(V)
    S[:3, :3] = S[:3, :3].T
    return S


@must_fail("vec_to_se3 with the bottom row of a transform", "vec_to_se3", {
    WORKED_EXAMPLES: "[V] is in se(3), not SE(3)", "random": "[V] is in se(3), not SE(3)",
    "omega = 0 (a pure translation)": "[V] is in se(3), not SE(3)", "v = 0 (a pure rotation)": "[V] is in se(3)",
    "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS})
def vec_to_se3_bottom_one(V):
    """[V] built like a transformation: the bottom row [0, 0, 0, 1]."""
    S = slides.vec_to_se3(V)
    S[3, 3] = 1.0
    return S


@must_fail("se3_to_vec returns (v, omega)", "se3_to_vec", wrong_on_floats(
    ORDER, "omega = 0 (a pure translation)", examples=WORKED_EXAMPLES))
def se3_to_vec_wrong_order(S):
    V = slides.se3_to_vec(S)
    return np.concatenate([V[3:], V[:3]])


@must_fail("se3_to_vec reads above the diagonal", "se3_to_vec", wrong_on_floats(
    "your omega is -omega", examples=WORKED_EXAMPLES))
def se3_to_vec_above_diagonal(S):
    """omega read from the entries above the diagonal: (S_23, S_31, S_12) = -omega."""
    S = np.asarray(S, dtype=float)
    return np.array([S[1, 2], S[2, 0], S[0, 1], S[0, 3], S[1, 3], S[2, 3]])


adjoint_R_p = from_sample(samples.ADJOINT_R_P, "adjoint_R_p",
    "adjoint with R [p]", wrong_on_floats(
        # (not "R = I": there R [p] = [p] R, and not p = 0)
        "your lower-left block is R [p]", examples=WORKED_EXAMPLES))


@must_fail("adjoint with ([p] R)^T", "adjoint", wrong_on_floats(
    "([p] R)^T", "R = I (a pure translation)", examples=WORKED_EXAMPLES))
def adjoint_pR_transposed(T):
    """([p] R)^T in the lower-left block."""
    R, p = slides.trans_to_rp(T)
    Ad = slides.adjoint(T)
    Ad[3:, :3] = (slides.skew(p) @ R).T
    return Ad


@must_fail("adjoint of twists written (v, omega)", "adjoint", wrong_on_floats(
    "in the top-right block", "R = I (a pure translation)", examples=WORKED_EXAMPLES))
def adjoint_v_omega(T):
    """The adjoint of twists written (v, omega): [p] R in the top-right block."""
    R, p = slides.trans_to_rp(T)
    Ad = np.zeros((6, 6))
    Ad[:3, :3], Ad[3:, 3:], Ad[:3, 3:] = R, R, slides.skew(p) @ R
    return Ad


adjoint_R_transposed = from_sample(samples.ADJOINT_R_TRANSPOSED, "adjoint_R_transposed",
    "adjoint with R^T", wrong_on_floats(
        "your diagonal blocks are R^T", "p = 0 (a pure rotation)", examples=WORKED_EXAMPLES))


@must_fail("adjoint of T^-1", "adjoint", {
    WORKED_EXAMPLES: "this is Ad_(T^-1)", "random": "this is Ad_(T^-1)", "p = 0 (a pure rotation)": "Ad_(T^-1)",
    "R = I (a pure translation)": "this is Ad_(T^-1)", "integer input": NOT_INTEGERS,
    "lists and tuples": NOT_LISTS})
def adjoint_of_the_inverse(T):
    return slides.adjoint(slides.trans_inv(T))


twist_in_space_inverse = from_sample(samples.TWIST_IN_SPACE_INVERSE, "twist_in_space_inverse",
    "twist_in_space with Ad_(T_sb^-1)", {
        WORKED_EXAMPLES: "this is Ad_(T_sb^-1) V_b", "random": "this is Ad_(T_sb^-1) V_b",
        "v_b = 0 (a pure rotation)": "this is Ad_(T_sb^-1) V_b", "R_sb = I (a pure translation)": "Ad_(T_sb^-1) V_b",
        "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS})


@must_fail("twist_in_space reads V_b as (v, omega)", "twist_in_space", wrong_on_floats(
    "you read V_b as (v, omega)", "T_sb = I", "v_b = 0 (a pure rotation)", "R_sb = I (a pure translation)",
    examples=WORKED_EXAMPLES))
def twist_in_space_wrong_order(T_sb, V_b):
    """V_b read as (v, omega)."""
    V_b = np.asarray(V_b, dtype=float)
    return slides.adjoint(T_sb) @ np.concatenate([V_b[3:], V_b[:3]])


@must_fail("twist_in_space without p x omega", "twist_in_space", {
    **wrong_on_floats("is missing", "v_b = 0 (a pure rotation)", "R_sb = I (a pure translation)",
                      examples=WORKED_EXAMPLES),
    "random": "the term [p] R omega_b = p x (R omega_b) is missing"})
def twist_in_space_no_p(T_sb, V_b):
    """omega_s = R omega_b and v_s = R v_b: the p x omega_s term left out."""
    R, _ = slides.trans_to_rp(T_sb)
    V_b = np.asarray(V_b, dtype=float)
    return np.concatenate([R @ V_b[:3], R @ V_b[3:]])


# ------------------------------------------------------------------ notebook 6: screws, exp6, log6


screw_to_axis_cross_sign = from_sample(samples.SCREW_CROSS_SIGN, "screw_to_axis_cross_sign",
    "screw_to_axis with s_hat x q", wrong_on_floats(
        "the sign of the cross product", "h = 0 (a pure rotation)", examples=WORKED_EXAMPLES))


@must_fail("screw_to_axis without the pitch", "screw_to_axis", wrong_on_floats(
    "the pitch term h s_hat is missing", examples=WORKED_EXAMPLES))
def screw_to_axis_no_pitch(q, s_hat, h):
    q, s_hat = np.asarray(q, dtype=float), np.asarray(s_hat, dtype=float)
    if h == math.inf:
        return np.concatenate([np.zeros(3), s_hat])
    return np.concatenate([s_hat, -np.cross(s_hat, q)])


@must_fail("screw_to_axis with the formula at h = inf", "screw_to_axis", {
    "h = infinity (a pure translation)": "inf * 0 = nan"})
def screw_to_axis_formula_at_infinity(q, s_hat, h):
    """No case for h = inf: h s_hat is inf (and inf * 0 = nan)."""
    q, s_hat = np.asarray(q, dtype=float), np.asarray(s_hat, dtype=float)
    with np.errstate(invalid="ignore"):
        return np.concatenate([s_hat, -np.cross(s_hat, q) + h * s_hat])


def _exp6_with(S, G_of):
    """exp6 with the translation G_of(K, theta, v) (and theta = 0 as a pure translation)."""
    S = np.asarray(S, dtype=float)
    W, u = S[:3, :3], S[:3, 3]
    theta = float(np.linalg.norm(slides.unskew(W)))
    if theta == 0.0:
        return slides.rp_to_trans(np.eye(3), u)
    K, v = W / theta, u / theta
    return slides.rp_to_trans(slides.exp3(W), G_of(K, theta, v))


exp6_G_minus_sign = from_sample(samples.EXP6_G_SIGN, "exp6_G_minus_sign",
    "exp6 with a wrong sign in G", wrong_on_floats(
        G_SIGN, "h = 0 (a pure rotation)", "theta = pi", "theta > pi", "tiny theta", examples=WORKED_EXAMPLES))


@must_fail("exp6 without G", "exp6", wrong_on_floats(
    "your translation is v theta", "h = 0 (a pure rotation)", "theta = pi", "theta > pi", "tiny theta",
    examples=WORKED_EXAMPLES))
def exp6_translation_without_G(S):
    """The translation v theta, the last column as it is."""
    return _exp6_with(S, lambda K, t, v: v * t)


@must_fail("exp6 with G applied to v theta", "exp6", {
    WORKED_EXAMPLES: "G(theta) (v theta)", "random": "G(theta) (v theta)", "h = 0 (a pure rotation)": "(v theta)",
    "theta = pi": "G(theta) (v theta)", "theta > pi": "G(theta) (v theta)", "integer input": NOT_INTEGERS,
    "lists and tuples": NOT_LISTS, "tiny theta": "G(theta) (v theta)"})
def exp6_not_divided(S):
    """G(theta) applied to v theta instead of v."""
    return _exp6_with(S, lambda K, t, v: (np.eye(3) * t + (1 - math.cos(t)) * K + (t - math.sin(t)) * K @ K) @ (v * t))


@must_fail("exp6 with a threshold (NearZero)", "exp6", {"tiny theta": DROPPED_ROTATION})
def exp6_threshold(S):
    """A pure translation below theta = 1e-6 (Modern Robotics' NearZero): drops small rotations."""
    S = np.asarray(S, dtype=float)
    if np.linalg.norm(slides.unskew(S[:3, :3])) < 1e-6:
        return slides.rp_to_trans(np.eye(3), S[:3, 3])
    return _exp6_with(S, lambda K, t, v: (np.eye(3) * t + (1 - math.cos(t)) * K + (t - math.sin(t)) * K @ K) @ v)


@must_fail("exp6 divides by theta = 0", "exp6", {
    "omega = 0 (a pure translation)": "theta = ||omega|| = 0 and dividing by it is 0/0",
    "[S] theta = 0": "e^0 = I", "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS})
def exp6_divides_by_zero(S):
    """theta = ||omega|| always: 0/0 for a pure translation."""
    S = np.asarray(S, dtype=float)
    W, u = S[:3, :3], S[:3, 3]
    theta = np.linalg.norm(slides.unskew(W))
    with np.errstate(invalid="ignore", divide="ignore"):
        K, v = W / theta, u / theta
        G = np.eye(3) * theta + (1 - np.cos(theta)) * K + (theta - np.sin(theta)) * K @ K
        return slides.rp_to_trans(slides.exp3(W), G @ v)


def _log6_with(T, coefficient, log3=None, identity=None):
    """log6 as G^-1(theta) p theta, with the coefficient 1/theta - cot(theta/2)/2 given and the log3 given."""
    R, p = slides.trans_to_rp(T)
    W = (log3 or slides.log3)(R)
    theta = float(np.linalg.norm(slides.unskew(W)))
    S = np.zeros((4, 4))
    S[:3, 3] = p
    if identity is not None and identity(theta):
        return S
    with np.errstate(invalid="ignore", divide="ignore"):
        K = W / theta
        v = (np.eye(3) / theta - K / 2 + coefficient(theta) * K @ K) @ p
    S[:3, :3] = W
    S[:3, 3] = v * theta
    return S


@must_fail("log6 by subtraction, no case for R = I", "log6", {
    "R = I (a pure translation)": LOG6_NAN, "T = I": LOG6_NAN, "integer input": NOT_INTEGERS})
def log6_by_subtraction(T):
    """1/theta - cot(theta/2)/2 by subtraction and no case for R = I: inf - inf = nan there."""
    return _log6_with(T, lambda t: np.float64(1.0) / t - 0.5 / np.tan(np.float64(t) / 2))


def log6_by_subtraction_exact_branch(T):
    """The book's formula by subtraction, R = I tested exactly: right by meaning (the coefficient's lost digits
    are multiplied by theta^2 in the result), so it passes; notebook 6 says why."""
    return _log6_with(T, lambda t: 1 / t - 0.5 / math.tan(t / 2), identity=lambda t: t == 0.0)


log6_threshold = from_sample(samples.LOG6_THRESHOLD, "log6_threshold",
    "log6 with a threshold (NearZero)", {"tiny theta": SNAPPED_TRANSLATION})


log6_modern_robotics = from_sample(samples.LOG6_MODERN_ROBOTICS, "log6_modern_robotics",
    "log6 as Modern Robotics' MatrixLog6", {
        "theta = pi about other axes": LOG3_PI_SKIPPED, "tiny theta": SNAPPED_TRANSLATION,
        "theta just below pi": LOG3_DIGITS})


@must_fail("log6 on a log3 snapping with np.isclose", "log6", {
    "theta near pi": LOG6_SNAPPED_PI, "theta just below pi": LOG6_SNAPPED_PI})
def log6_on_a_snapping_log3(T):
    """log6 on a log3 that snaps theta to pi when np.isclose(tr R, -1)."""
    return _log6_with(T, lambda t: 1 / t - 0.5 / math.tan(t / 2), log3=log3_isclose_snaps,
                      identity=lambda t: t == 0.0)


@must_fail("log6 with v theta = p", "log6", {
    **wrong_on_floats(P_ONLY, "theta = pi about x, y, z", "theta = pi about other axes", "theta near pi",
                      "theta just below pi", examples=WORKED_EXAMPLES),
    "tiny theta": "If a test like theta < eps chose the pure-translation branch"})
def log6_translation_p(T):
    """v theta = p: the pure translation's answer for every T."""
    R, p = slides.trans_to_rp(T)
    S = np.zeros((4, 4))
    S[:3, :3], S[:3, 3] = slides.log3(R), p
    return S


@must_fail("log6 returns v, not v theta", "log6", wrong_on_floats(
    "not v theta", "theta = pi about x, y, z", "theta = pi about other axes", "theta near pi",
    "tiny theta", "theta just below pi", examples=WORKED_EXAMPLES))
def log6_not_times_theta(T):
    """The last column v = G^-1(theta) p, not v theta."""
    S = slides.log6(T)
    theta = float(np.linalg.norm(slides.unskew(S[:3, :3])))
    if theta > 0:
        S[:3, 3] = S[:3, 3] / theta
    return S


@must_fail("log6 with + [omega] / 2", "log6", {
    WORKED_EXAMPLES: "the sign of the [omega_hat] / 2 term", "random": "the sign of the [omega_hat] / 2 term",
    "theta = pi about x, y, z": "[omega_hat] / 2", "theta = pi about other axes": "[omega_hat] / 2",
    "theta near pi": "[omega_hat] / 2", "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS,
    "tiny theta": "[omega_hat] / 2", "theta just below pi": "[omega_hat] / 2"})
def log6_half_sign(T):
    """G^-1(theta) with + [omega_hat] / 2."""
    R, p = slides.trans_to_rp(T)
    W = slides.log3(R)
    theta = float(np.linalg.norm(slides.unskew(W)))
    S = np.zeros((4, 4))
    S[:3, 3] = p
    if theta == 0.0:
        return S
    K = W / theta
    c = 1 / theta - 0.5 / math.tan(theta / 2)
    S[:3, :3] = W
    S[:3, 3] = (np.eye(3) + W / 2 + c * theta * K @ K) @ p
    return S


def _screw_values(S_theta_b=None, S_theta_s=None, T_half=None):
    """The worked values of notebook 6, with the given ones replaced."""
    T_sb, T_sc = _slide_frames()
    S_b = slides.se3_to_vec(slides.log6(slides.trans_inv(T_sb) @ T_sc))
    S_s = slides.se3_to_vec(slides.log6(T_sc @ slides.trans_inv(T_sb)))
    values = {"S_theta_b": S_b, "S_theta_s": S_s}
    given = {"S_theta_b": S_theta_b, "S_theta_s": S_theta_s}
    values.update({k: v(T_sb, T_sc, S_b, S_s) for k, v in given.items() if v is not None})
    # T_half from the student's own S_theta_b, as the notebook asks
    values["T_half"] = (T_half(T_sb, T_sc, S_b, S_s) if T_half is not None
                        else T_sb @ slides.exp6(slides.vec_to_se3(values["S_theta_b"] / 2)))
    return values


@must_fail("screw_bc in the wrong frames", "screw_bc", {
    "S_theta_b": "this is S_s theta, the screw in the fixed frame",
    "S_theta_s": "this is S_b theta, the screw in the body frame", "T_half": RIGHT_STEP})
def screw_bc_frames_swapped():
    return _screw_values(S_theta_b=lambda T_sb, T_sc, S_b, S_s: S_s, S_theta_s=lambda T_sb, T_sc, S_b, S_s: S_b)


@must_fail("screw_bc from {c} to {b}", "screw_bc", {
    "S_theta_b": "this takes {c} to {b}", "T_half": RIGHT_STEP})
def screw_bc_reversed():
    """log6(T_sc^-1 T_sb): the screw from {c} to {b}."""
    return _screw_values(S_theta_b=lambda T_sb, T_sc, S_b, S_s: slides.se3_to_vec(slides.log6(slides.trans_inv(T_sc) @ T_sb)))


@must_fail("screw_bc with p and R interpolated apart", "screw_bc", {
    "T_half": "this is the separate interpolation of p and R"})
def screw_bc_separate_interpolation():
    """T_half from p halfway on the line and R halfway by log3: not the screw's halfway pose."""
    def separate(T_sb, T_sc, S_b, S_s):
        R_sb, p_sb = slides.trans_to_rp(T_sb)
        R_sc, p_sc = slides.trans_to_rp(T_sc)
        return slides.rp_to_trans(R_sb @ slides.exp3(slides.log3(R_sb.T @ R_sc) / 2), (p_sb + p_sc) / 2)
    return _screw_values(T_half=separate)


def _grasp(R_OG=None, p_OG=(0.0, 0.0, 0.12), wrong_order=False):
    X_WO = slides.rp_to_trans(slides.rodrigues([0, 0, 1], math.pi / 3) @ slides.rodrigues([1, 0, 0], math.pi / 6),
                              [0.5, 0.25, 0.1])
    R = np.column_stack([[1, 0, 0], [0, 0, -1], [0, 1, 0]]) if R_OG is None else R_OG
    X_OG = slides.rp_to_trans(R, p_OG)
    return {"X_OG": X_OG, "X_WG": X_OG @ X_WO if wrong_order else X_WO @ X_OG}


@must_fail("grasp_pose with x_G, y_G, z_G as rows", "grasp_pose", {
    "X_OG": "your rotation block is R_OG^T", "X_WG": RIGHT_STEP})
def grasp_pose_rows():
    """x_G, y_G, z_G written as the rows of R_OG."""
    return _grasp(R_OG=np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]]))


@must_fail("grasp_pose left-handed", "grasp_pose", {
    "X_OG": "the frame is left-handed", "X_WG": RIGHT_STEP})
def grasp_pose_left_handed():
    """z_G = y_G x x_G: a left-handed frame."""
    return _grasp(R_OG=np.column_stack([[1, 0, 0], [0, 0, -1], np.cross([0, 0, -1], [1, 0, 0])]))


@must_fail("grasp_pose composed in the wrong order", "grasp_pose", {
    "X_WG": "this is X_OG X_WO, the factors in the wrong order"})
def grasp_pose_wrong_order():
    return _grasp(wrong_order=True)


# ------------------------------------------------------------------ as notebook cells

_SLIDES_SOURCE = Path(slides.__file__).read_text()


def cell_source(function: str, implementation) -> str:
    """The code of an exercise cell that defines ``function`` as ``implementation`` (self-contained).

    The careful student's ``slides`` module is rebuilt inside the cell as a
    namespace (its functions are local to a function, so nothing of it shadows
    the notebook's own names); the mutant follows, then the exercise's name.
    For a "values" spec (``implementation`` returns the values), the values
    are assigned to the notebook's variables.
    """
    body = textwrap.indent(_SLIDES_SOURCE, "    ")
    prelude = (
        "import math as math\nimport types as _types\n\n\ndef _slides_namespace():\n"
        f"{body}\n    return {{k: v for k, v in locals().items() if not k.startswith('__')}}\n\n\n"
        "slides = _types.SimpleNamespace(**_slides_namespace())\n"
    )
    helpers = "".join(_source_of(h) + "\n\n" for h in _helpers_of(implementation))
    code = prelude + "\n\n" + helpers + _source_of(implementation)
    if SPECS[function].kind == "values":
        names = [group.name for group in SPECS[function].groups]  # a values spec's groups are its variables
        return code + "\n\n_values = " + implementation.__name__ + "()\n" + "\n".join(
            f"{name} = _values[{name!r}]" for name in names) + "\n"
    return code + f"\n\n{function} = {implementation.__name__}\n"


def _source_of(implementation) -> str:
    """The code that defines ``implementation`` under its name: its source, or its sample's cell in a closure.

    A sample's cell calls the notebook's functions by name; the closure binds
    each of them to the careful student's, so that the cell changes none of
    the notebook's names but the mutant's own.
    """
    sample = getattr(implementation, "sample", None)
    if sample is None:
        source = inspect.getsource(implementation)
        definition = ast.parse(source).body[0]  # its verdict (must_fail) is the tests' business, not the cell's
        return "".join(source.splitlines(keepends=True)[definition.lineno - 1:])
    tree = ast.parse(sample.cell)
    own = {node.name for node in tree.body if isinstance(node, ast.FunctionDef)}
    used = {node.id for node in ast.walk(tree) if isinstance(node, ast.Name)} - own
    binds = "".join(f"    {name} = slides.{NOTEBOOK_NAMES.get(name, name)}\n" for name in sorted(used)
                    if callable(getattr(slides, NOTEBOOK_NAMES.get(name, name), None)))
    name = implementation.__name__
    return (f"def _{name}():\n{binds}" + textwrap.indent(sample.cell, "    ")
            + f"    return {sample.function}\n\n\n{name} = _{name}()\n")


def _helpers_of(implementation) -> list:
    """The module-level functions of this file that ``implementation`` calls (one level deep, in order)."""
    module = globals()
    names = implementation.__code__.co_names
    found = []
    for name in names:
        value = module.get(name)
        if callable(value) and getattr(value, "__module__", None) == __name__ and value is not implementation:
            for inner in _helpers_of(value):
                if inner not in found:
                    found.append(inner)
            if value not in found:
                found.append(value)
    return found
