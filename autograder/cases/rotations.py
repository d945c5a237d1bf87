"""Cases for the functions of notebook 01 (exponential coordinates): skew, unskew, rodrigues, exp3.

Every expected value comes from the reference library ``rigidbody``; the
judges check meaning and, when a result is wrong, say what it equals (R^T,
the rotation for theta in degrees, ...) -- only when that is not also the
right answer for the case.  The logarithm (notebook 02) is in
:mod:`.logarithm`.
"""

from __future__ import annotations

import math

import numpy as np

import rigidbody as rb
from rigidbody import sampling
from rigidbody.examples import SLIDE

from ..judging import distance, float_array, within, within_or_named, within_relative
from ..model import PASS, Case, Group, Spec, Verdict
from ._common import input_not_modified, integer_input, lists_and_tuples, slide_and_random

RANDOM = 200
#: Random angles (of rodrigues and exp3) keep at least this far from 0: a
#: threshold below which I is returned is the business of fixed cases
#: ("theta = 0", "W = 0", "tiny theta"), so that no seed decides whether a
#: random case happens to fall under it.
RANDOM_MIN_ANGLE = 2e-2

E_X, E_Y, E_Z = np.eye(3)


def _arr(value) -> np.ndarray:
    return np.array(value, dtype=float)


def _random_angles(rng: np.random.Generator, n: int, low: float, high: float) -> np.ndarray:
    """``n`` angles uniform in ``[low, high)``, none within ``RANDOM_MIN_ANGLE`` of 0."""
    out = []
    while len(out) < n:
        t = float(rng.uniform(low, high))
        if abs(t) >= RANDOM_MIN_ANGLE:
            out.append(t)
    return np.array(out)


def _fmt_axis(axis) -> str:
    return "(" + ", ".join(f"{v:.3g}" for v in axis) + ")"


#: Fixed axes with no special component, for the ladders of angles that no seed may decide.
FIXED_AXES = (
    ("(2, 3, 6)/7", np.array([2.0, 3.0, 6.0]) / 7),
    ("(1, 2, 3)/sqrt 14", np.array([1.0, 2.0, 3.0]) / math.sqrt(14)),
    ("(1, 3, 3)/sqrt 19", np.array([1.0, 3.0, 3.0]) / math.sqrt(19)),
    ("(4, -1, -8)/9", np.array([4.0, -1.0, -8.0]) / 9),   # its largest component is negative
    ("(1, 1, 1)/sqrt 3", np.ones(3) / math.sqrt(3)),
)


# =========================================================================== skew


def judge_skew(case: Case, value, tol: float) -> Verdict:
    W, verdict = float_array(value, (3, 3))
    if W is None:
        return verdict
    verdict = within(W, case.expected, tol)
    if verdict.ok:
        return PASS
    if distance(W, case.expected.T) <= tol:
        return Verdict(False, verdict.reason, "this is [omega]^T = -[omega]: row 1 of [omega] is (0, -omega_3, omega_2)")
    if distance(W, -W.T) > tol:
        return Verdict(False, verdict.reason + "; it is not even skew-symmetric (W^T != -W)")
    return verdict


def _skew_examples() -> list[Case]:
    examples = [
        ("omega = (1, 2, 3)", [1, 2, 3]),
        ("omega_hat = (0, 0, 1), the axis of the displacement slides", [0, 0, 1]),
        ("omega_hat theta = (0, 0, pi/2), the exponential coordinates of R_b", [0, 0, math.pi / 2]),
    ]
    return [Case(label, (_arr(w),), rb.skew(w)) for label, w in examples]


def _skew_random(rng: np.random.Generator) -> list[Case]:
    return [Case(f"random omega {k + 1}", (w,), rb.skew(w)) for k, w in enumerate(rng.standard_normal((RANDOM, 3)))]


def _skew_integers() -> list[Case]:
    return [Case(f"omega = {tuple(w)}", (_arr(w),), rb.skew(w)) for w in ([1, 2, 3], [-4, 0, 5])]


SKEW_HINT = (
    "slide 'Skew-symmetric Matrix': [omega] = [[0, -omega_3, omega_2], [omega_3, 0, -omega_1], "
    "[-omega_2, omega_1, 0]], so that [omega] x = omega x x"
)

SKEW = Spec(
    "skew",
    "skew(omega)",
    "Skew-symmetric Matrix",
    "01_exponential_coordinates",
    (
        *slide_and_random(_skew_examples, _skew_random, judge_skew, SKEW_HINT),
        integer_input(_skew_integers, judge_skew, "omega"),
        lists_and_tuples(_skew_integers, judge_skew),
        input_not_modified(lambda rng: _skew_random(rng)[:20], ("omega",)),
    ),
)


# =========================================================================== unskew


def judge_unskew(case: Case, value, tol: float) -> Verdict:
    w, verdict = float_array(value, (3,))
    if w is None:
        return verdict
    verdict = within(w, case.expected, tol)
    if not verdict.ok and distance(w, -case.expected) <= tol:
        return Verdict(False, verdict.reason, "this is -omega: you read the transposed entries (W_23, W_31, W_12); "
                       "omega = (W_32, W_13, W_21) (1-based, slide 'Skew-symmetric Matrix')")
    return verdict


def _unskew_cases(cases: list[Case]) -> list[Case]:
    return [Case(c.label.replace("omega", "W = [omega] for omega", 1), (c.expected,), c.args[0]) for c in cases]


UNSKEW_HINT = "unskew inverts skew: omega = (W_32, W_13, W_21) (1-based indices, slide 'Skew-symmetric Matrix')"

UNSKEW = Spec(
    "unskew",
    "unskew(W)",
    "Skew-symmetric Matrix",
    "01_exponential_coordinates",
    (
        *slide_and_random(lambda: _unskew_cases(_skew_examples()), lambda rng: _unskew_cases(_skew_random(rng)),
                          judge_unskew, UNSKEW_HINT),
        integer_input(lambda: _unskew_cases(_skew_integers()), judge_unskew, "W"),
        lists_and_tuples(lambda: _unskew_cases(_skew_integers()), judge_unskew),
        input_not_modified(lambda rng: _unskew_cases(_skew_random(rng))[:20], ("W",)),
    ),
)


# =========================================================================== rodrigues


def _rodrigues_terms(w, theta, square=True, one_minus_cos=True):
    K = rb.skew(w)
    second = K @ K if square else K
    coefficient = 1 - math.cos(theta) if one_minus_cos else 1 + math.cos(theta)
    return np.eye(3) + math.sin(theta) * K + coefficient * second


def _rotation_mistakes(case: Case) -> list[tuple[np.ndarray, str]]:
    """What a rotation built from ``case`` comes out as under each classic mistake, with its diagnosis."""
    if "omega_hat" not in case.truth:
        return []
    w, theta = case.truth["omega_hat"], case.truth["theta"]
    formula = "slide \"Rodrigues' formula\": Rot(omega_hat, theta) = I + sin(theta) [omega_hat] + (1 - cos(theta)) [omega_hat]^2"
    mistakes = [
        (_rodrigues_terms(w, theta, one_minus_cos=False),
         "your result has (1 + cos theta) as the coefficient of [omega_hat]^2; it is (1 - cos theta): " + formula),
        (np.asarray(case.expected).T, "this is R^T, the rotation by -theta: check the sign of the sin(theta) "
         "[omega_hat] term and the signs inside [omega_hat] (row 1 of [omega_hat] is (0, -omega_3, omega_2))"),
        (_rodrigues_terms(w, theta, square=False),
         "your result has (1 - cos theta) [omega_hat], not squared: the last term is (1 - cos theta) [omega_hat]^2"),
        (np.eye(3) + math.sin(theta) * rb.skew(w) - (1 - math.cos(theta)) * rb.skew(w) @ rb.skew(w),
         "your result subtracts the last term: it is + (1 - cos theta) [omega_hat]^2 (" + formula + ")"),
        (rb.rodrigues(w, math.radians(theta)), f"your result is the rotation by {math.radians(theta):.6g} rad, "
         "theta converted from degrees: theta is in radians already, use it as it is"),
        (rb.rodrigues(w, math.degrees(theta)), f"your result is the rotation by {math.degrees(theta):.6g} rad, "
         "theta converted to degrees: np.sin and np.cos take radians"),
    ]
    if "unnormalised" in case.truth:
        mistakes.insert(0, (case.truth["unnormalised"], "your result uses w = unskew(W) itself as the axis: Rodrigues' "
                                                       "formula needs the unit axis omega_hat = w / theta, with theta = |w|"))
    return mistakes


def judge_rotation_matrix(case: Case, value, tol: float) -> Verdict:
    """Judge a returned rotation against the expected one; on a failure, say what it equals."""
    R, verdict = float_array(value, (3, 3))
    if R is None:
        return verdict
    return within_or_named(R, case.expected, tol, lambda: _rotation_mistakes(case))


def judge_exp3_zero(case: Case, value, tol: float) -> Verdict:
    """W = 0: the identity, with a diagnosis of the two ways to miss it."""
    if type(value) is np.ndarray and value.shape == (3, 3) and value.dtype.kind == "f":
        if np.isnan(value).any():
            return Verdict(False, "the result holds NaN",
                           "W = 0 gives theta = |unskew(W)| = 0, so omega_hat = w / theta is 0/0 = nan, and the nan "
                           "spreads through Rodrigues' formula: test theta == 0 first and return I (e^0 = I)")
        if np.array_equal(value, np.zeros((3, 3))):
            return Verdict(False, "the result is the zero matrix",
                           "e^0 is the identity, not the zero matrix: every term of the series e^W = I + W + W^2/2 + ... "
                           "after I is zero")
    return judge_rotation_matrix(case, value, tol)


def _rodrigues_case(label: str, axis, theta: float) -> Case:
    axis = _arr(axis)
    return Case(label, (axis, float(theta)), rb.rodrigues(axis, theta), {"omega_hat": axis, "theta": float(theta)})


def _rodrigues_slide() -> list[Case]:
    return [
        _rodrigues_case("Rot(z, 90 deg) = R_b", E_Z, math.pi / 2),
        _rodrigues_case("Rot(x, 90 deg)", E_X, math.pi / 2),
        _rodrigues_case("Rot(y, 30 deg)", E_Y, math.pi / 6),
    ]


def _rodrigues_random(rng: np.random.Generator) -> list[Case]:
    axes = sampling.random_unit_vectors(rng, RANDOM)
    thetas = _random_angles(rng, RANDOM, -2 * math.pi, 2 * math.pi)
    return [_rodrigues_case(f"random axis {_fmt_axis(a)}, theta = {t:.4f}", a, t) for a, t in zip(axes, thetas)]


RODRIGUES_HINT = (
    "slide \"Rodrigues' formula\": Rot(omega_hat, theta) = I + sin(theta) [omega_hat] + "
    "(1 - cos(theta)) [omega_hat]^2, with [omega_hat] from skew"
)

RODRIGUES = Spec(
    "rodrigues",
    "rodrigues(omega_hat, theta)",
    "Rodrigues' formula",
    "01_exponential_coordinates",
    (
        *slide_and_random(_rodrigues_slide, _rodrigues_random, judge_rotation_matrix, RODRIGUES_HINT),
        Group(
            "theta = 0",
            lambda rng: [_rodrigues_case(f"theta = 0 about {_fmt_axis(a)}", a, 0.0)
                         for a in [E_Z, *sampling.random_unit_vectors(rng, 3)]],
            judge_rotation_matrix,
            "at theta = 0, sin(theta) = 0 and 1 - cos(theta) = 0: Rot(omega_hat, 0) = I",
        ),
        Group(
            "theta = pi",
            lambda rng: [_rodrigues_case(f"Rot({name}, pi)", a, math.pi)
                         for name, a in (("x", E_X), ("y", E_Y), ("z", E_Z))]
            + [_rodrigues_case(f"Rot({_fmt_axis(a)}, pi)", a, math.pi) for a in sampling.random_unit_vectors(rng, 3)],
            judge_rotation_matrix,
            "at theta = pi, sin(theta) = 0 and 1 - cos(theta) = 2: Rot(omega_hat, pi) = I + 2 [omega_hat]^2 "
            "(slide \"Rodrigues' formula\")",
        ),
        integer_input(lambda: [_rodrigues_case("Rot(z, 1 rad)", E_Z, 1.0), _rodrigues_case("Rot(x, 2 rad)", E_X, 2.0)],
                      judge_rotation_matrix, "omega_hat and theta"),
        lists_and_tuples(lambda: _rodrigues_slide()[:2], judge_rotation_matrix),
        input_not_modified(lambda rng: _rodrigues_random(rng)[:20], ("omega_hat", "theta")),
    ),
)


# =========================================================================== exp3


def _exp3_case(label: str, w) -> Case:
    w = _arr(w)
    theta = float(np.linalg.norm(w))
    truth = {}
    if theta > 0:
        truth = {
            "omega_hat": w / theta,
            "theta": theta,
            "unnormalised": np.eye(3) + math.sin(theta) * rb.skew(w) + (1 - math.cos(theta)) * rb.skew(w) @ rb.skew(w),
        }
    return Case(label, (rb.skew(w),), rb.exp3(rb.skew(w)), truth)


def _exp3_slide() -> list[Case]:
    return [
        _exp3_case("W = [z] pi/2: e^W = R_b", [0, 0, math.pi / 2]),
        _exp3_case("W = [x] pi/2", [math.pi / 2, 0, 0]),
        _exp3_case("W = [(1, 2, 3)/sqrt(14)] 0.8", np.array([1, 2, 3]) / math.sqrt(14) * 0.8),
    ]


def _exp3_random(rng: np.random.Generator) -> list[Case]:
    axes = sampling.random_unit_vectors(rng, RANDOM)
    thetas = _random_angles(rng, RANDOM, 0.0, 2 * math.pi)
    return [_exp3_case(f"W = [omega_hat] theta, omega_hat = {_fmt_axis(a)}, theta = {t:.4f}", a * t)
            for a, t in zip(axes, thetas)]


def judge_exp3_tiny(case: Case, value, tol: float) -> Verdict:
    """Tiny theta: ``e^W - I ~ W`` must keep its digits (relative error)."""
    R, verdict = float_array(value, (3, 3))
    if R is None:
        return verdict
    verdict = within_relative(R - np.eye(3), np.asarray(case.expected) - np.eye(3), tol, "e^W - I")
    if verdict.ok:
        return PASS
    exact = np.asarray(case.expected) - np.eye(3)
    for wrong, hint in _rotation_mistakes(case):  # relative: e^W - I is tiny
        if within_relative(R - np.eye(3), wrong - np.eye(3), tol).ok and not within_relative(wrong - np.eye(3), exact, tol).ok:
            return Verdict(False, verdict.reason, hint)
    if distance(R, np.eye(3)) == 0.0:
        return Verdict(False, verdict.reason, "your result is exactly I for this tiny theta: a threshold below which "
                       "I is returned (Modern Robotics' NearZero, 1e-6) loses the first-order term, and e^W = I + W + "
                       "W^2/2 + ... keeps [omega_hat] theta however small theta is; only W = 0 exactly needs the branch")
    return verdict


EXP3_HINT = (
    "slides 'Exponential Coordinates of Rotations' and \"Rodrigues' formula\": with w = unskew(W), "
    "theta = |w| and omega_hat = w / theta, e^W = I + sin(theta) [omega_hat] + (1 - cos(theta)) [omega_hat]^2"
)

EXP3 = Spec(
    "exp3",
    "exp3(W)",
    "Exponential Coordinates of Rotations",
    "01_exponential_coordinates",
    (
        *slide_and_random(_exp3_slide, _exp3_random, judge_rotation_matrix, EXP3_HINT),
        Group(
            "W = 0",
            lambda rng: [_exp3_case("W = 0", [0.0, 0.0, 0.0])],
            judge_exp3_zero,
            "W = 0 means theta = 0 and e^0 = I, with no axis: the result must be the identity",
        ),
        Group(
            "theta = pi",
            lambda rng: [_exp3_case(f"W = [{n}] pi", a * math.pi) for n, a in (("x", E_X), ("y", E_Y), ("z", E_Z))]
            + [_exp3_case(f"W = [{_fmt_axis(a)}] pi", a * math.pi) for a in sampling.random_unit_vectors(rng, 3)],
            judge_rotation_matrix,
            "at theta = pi, e^W = I + 2 [omega_hat]^2: check the (1 - cos(theta)) term",
        ),
        integer_input(lambda: [_exp3_case("W = [z] 1", [0, 0, 1]), _exp3_case("W = [y] 2", [0, 2, 0])],
                      judge_rotation_matrix, "W"),
        lists_and_tuples(lambda: _exp3_slide()[:2], judge_rotation_matrix),
        input_not_modified(lambda rng: _exp3_random(rng)[:20], ("W",)),
        Group(
            "tiny theta",
            lambda rng: [_exp3_case(f"W = [omega_hat] {t:g}, omega_hat = {name}", a * t)
                         for t, (name, a) in zip((1e-6, 1e-7, 1e-8, 1e-9, 1e-12), FIXED_AXES)],
            judge_exp3_tiny,
            "the group asks for e^W - I to a relative error of 1e-6, for theta from 1e-6 down to 1e-12: "
            "e^W = I + W + O(theta^2), so the first-order term W must survive however small theta is",
            kind="robustness",
            hidden=True,
        ),
    ),
)


SPECS = (SKEW, UNSKEW, RODRIGUES, EXP3)
