"""Cases for the matrix logarithm (notebook 02): axis_angle, log3 and rotation_angle.

The judges check meaning -- ``Rot(omega_hat, theta) = R``, a unit axis,
``theta`` in ``[0, pi]`` -- so both signs of the axis at ``theta = pi`` and
any axis at ``theta = 0`` are right.

**No seed decides a grade.**  Every mistake a random case could catch only
by luck has fixed cases that catch it every time:

* rotations by pi about axes whose computed trace rounds to either side of
  -1 (``tr R = -1 + 2.2e-16``, ``-1 - 2.2e-16``, ``-1 - 8.9e-16``), which an
  exact test ``tr R == -1`` or ``<= -1`` misses;
* fixed ladders of angles near pi and near 0, about fixed axes: a tolerance
  ``eps`` on ``cos(theta)`` takes every ``theta`` within ``sqrt(2 eps)`` of pi
  for pi (``1 + cos(theta) ~ (pi - theta)^2 / 2``), so the public "theta near
  pi" group (gaps 1e-2 to 1e-3) catches the tolerances a student might use,
  and the hidden groups ask for full precision only;
* random rotations keep ``RANDOM_GAP`` away from 0 and pi, and the random
  group holds one fixed rotation at each end of that range, so a snapping
  band either reaches the range (and the fixed rotation catches it) or not.

**Hints are diagnoses**: computed from the case and what the result equals (a
zero log at pi, theta snapped to pi, the log of R^T, theta in degrees,
acos's theta ...), never a cause the value contradicts; the group's hint,
which states what the group asks, is the fallback.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

import rigidbody as rb
from rigidbody import sampling
from rigidbody.examples import SLIDE

from ..judging import distance, float_array, pair, real_number, within, within_relative
from ..model import PASS, Case, Group, Judged, Spec, Verdict
from ._common import input_not_modified, integer_input, lists_and_tuples, slide_and_random
from .rotations import E_X, E_Y, E_Z, FIXED_AXES, _fmt_axis

RANDOM = 200
#: Random rotations keep at least this far from 0 and from pi.  Closer is the
#: business of fixed cases; 2e-2 is beyond every snapping band a plausible
#: tolerance makes (eps = 1e-4 on cos(theta) snaps up to 1.4e-2 from pi), so
#: random cases never decide whether a tolerance is caught.
RANDOM_GAP = 2e-2

#: Rotations by pi whose computed trace is not exactly -1 (2 a a^T - I, rounded).
ROUNDING_PI_AXES = (
    ("(1, 2, 3)/sqrt 14", np.array([1.0, 2.0, 3.0]) / math.sqrt(14)),   # tr R = -1 + 2.2e-16
    ("(2, 3, 6)/7", np.array([2.0, 3.0, 6.0]) / 7),                     # tr R = -1 - 2.2e-16
    ("(1, 3, 3)/sqrt 19", np.array([1.0, 3.0, 3.0]) / math.sqrt(19)),   # tr R = -1 - 8.9e-16: (tr R - 1)/2 < -1
)
#: The probe of the theta = pi groups: Rot((1, 2, 2)/3, pi) has tr R = -1 exactly and no r_kk = -1,
#: so a theta = pi branch that works at all passes it.
PROBE_AXIS = ("(1, 2, 2)/3", np.array([1.0, 2.0, 2.0]) / 3)

#: pi - theta of the public "theta near pi" group (absolute tolerance): where tolerances snap.
NEAR_PI_GAPS = (1e-2, 5e-3, 2e-3, 1e-3)
#: pi - theta of the "theta just below pi" group (relative tolerance): where acos loses its digits.
BELOW_PI_GAPS = (1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-10, 1e-12)
#: theta of the "tiny theta" group (relative tolerance).
TINY_THETAS = (1e-3, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-12)


def _arr(value) -> np.ndarray:
    return np.array(value, dtype=float)


def _generic_axes(rng: np.random.Generator, n: int) -> list[np.ndarray]:
    """Random unit axes with no tiny component (|component| >= 0.2)."""
    axes = []
    while len(axes) < n:
        a = sampling.random_unit_vectors(rng)
        if np.abs(a).min() >= 0.2:
            axes.append(a)
    return axes


def _pi_rotation(axis: np.ndarray) -> np.ndarray:
    """``Rot(axis, pi) = I + 2 [axis]^2 = 2 axis axis^T - I``, exactly symmetric."""
    return 2.0 * np.outer(axis, axis) - np.eye(3)


def _random_rotations(rng: np.random.Generator, n: int) -> list[np.ndarray]:
    out = []
    while len(out) < n:
        R = sampling.random_rotations(rng)
        if RANDOM_GAP <= rb.axis_angle(R)[1] <= math.pi - RANDOM_GAP:
            out.append(R)
    return out


# =========================================================================== the cases


def _log_case(label: str, R, truth_axis=None, truth_theta=None, probe: bool = False) -> Case:
    R = _arr(R)
    omega_hat, theta = rb.axis_angle(R)
    if truth_axis is not None:
        omega_hat, theta = _arr(truth_axis), float(truth_theta)
    return Case(label, (R,), (omega_hat, float(theta)), {"R": R, "r": omega_hat * theta, "theta": float(theta)},
                probe=probe)


def _log_slide() -> list[Case]:
    """The slides' rotations with theta != k pi (R_sb and R_sc, which are rotations by pi, are edge cases)."""
    return [
        _log_case("R_b (slide 'Rigid-Body in 3D'): Rot(z, 90 deg)", SLIDE.R_b),
        _log_case("R_bc (slide 'Representing a Configuration'): 120 deg", SLIDE.R_bc),
        _log_case("R_cb = R_bc^T (T_de = T_ed^-1)", SLIDE.R_bc.T),
    ]


def _edge_of_range(theta: float) -> Case:
    name, axis = FIXED_AXES[0]
    where = "pi - " + f"{math.pi - theta:g}" if theta > 1 else f"{theta:g}"
    return _log_case(f"R = Rot({name}, {where}), where the random rotations end", rb.rodrigues(axis, theta), axis, theta)


def _log_random(rng: np.random.Generator) -> list[Case]:
    cases = [_log_case(f"Haar-random rotation {k + 1}", R) for k, R in enumerate(_random_rotations(rng, RANDOM))]
    return cases + [_edge_of_range(RANDOM_GAP), _edge_of_range(math.pi - RANDOM_GAP)]


def _log_identity(rng: np.random.Generator) -> list[Case]:
    return [_log_case("R = I", np.eye(3), E_X, 0.0)]


def _pi_probe() -> Case:
    name, axis = PROBE_AXIS
    return _log_case(f"R = Rot({name}, pi)", _pi_rotation(axis), axis, math.pi, probe=True)


def _log_pi(axis_name: str):
    axis = {"x": E_X, "y": E_Y, "z": E_Z}[axis_name]

    def make(rng):
        case = _log_case(f"R = Rot({axis_name}, pi) = I + 2 [{axis_name}]^2", _pi_rotation(axis), axis, math.pi)
        return [case, _pi_probe()]

    return make


def _rounding_label(name: str, R: np.ndarray) -> str:
    return f"R = Rot({name}, pi), computed: tr R = {float(np.trace(R))!r}, not exactly -1"


def _log_pi_other(rng: np.random.Generator) -> list[Case]:
    """R_sb and R_sc of the slides, rotations by pi whose trace rounds either way, then random axes."""
    r = 1 / math.sqrt(2)
    slide = [
        _log_case("R_sb (slide 'Representing a Configuration'): Rot((1, 0, 1)/sqrt 2, pi)", SLIDE.R_sb, [r, 0, r], math.pi),
        _log_case("R_sc (slide 'Representing a Configuration'): Rot((0, 1, 1)/sqrt 2, pi)", SLIDE.R_sc, [0, r, r], math.pi),
    ]
    rounding = [_log_case(_rounding_label(name, _pi_rotation(a)), _pi_rotation(a), a, math.pi) for name, a in ROUNDING_PI_AXES]
    random = [_log_case(f"R = Rot({_fmt_axis(a)}, pi)", _pi_rotation(a), a, math.pi) for a in _generic_axes(rng, 4)]
    return slide + rounding + random + [_pi_probe()]


def _log_integers() -> list[Case]:
    return [_log_case("R_b", SLIDE.R_b), _log_case("R_bc", SLIDE.R_bc), _log_case("R_cb = R_bc^T", SLIDE.R_bc.T)]


def _ladder(angles, from_pi: bool) -> list[Case]:
    """Rotations about the fixed axes (in turn) by theta = angle, or pi - angle."""
    cases = []
    for k, angle in enumerate(angles):
        name, axis = FIXED_AXES[k % len(FIXED_AXES)]
        theta = math.pi - angle if from_pi else angle
        label = f"R = Rot({name}, pi - {angle:g})" if from_pi else f"R = Rot({name}, {angle:g})"
        cases.append(_log_case(label, rb.rodrigues(axis, theta), axis, theta))
    return cases


# =========================================================================== diagnoses

RECIPE = "slide 'Matrix Logarithm of Rotations'"


def _trace_facts(R: np.ndarray) -> tuple[float, float]:
    """``tr R`` and ``(tr R - 1) / 2`` as float64 computes them."""
    trace = float(np.trace(R))
    return trace, (trace - 1.0) / 2.0


def _zero_denominators(R: np.ndarray) -> list[str]:
    """Which of the slide's three theta = pi formulas divide by zero on this R ("r33", "r22", "r11")."""
    return [f"r{k + 1}{k + 1}" for k in (2, 1, 0) if R[k, k] + 1.0 == 0.0]


def _working_formula(R: np.ndarray) -> str:
    k = int(np.argmax(np.diag(R)))
    return f"r{k + 1}{k + 1}"


def _rounding_note(R: np.ndarray) -> str:
    trace, _ = _trace_facts(R)
    if trace == -1.0:
        return ""
    return (f" Computed, this R has tr R = {trace!r}, not exactly -1 (rounding), so an exact test "
            "(tr R == -1, or (tr R - 1)/2 <= -1) misses it: compare with a small tolerance.")


def _snap_explained(where: str) -> str:
    return (f"A tolerance eps on cos(theta) = (tr R - 1)/2 catches every theta within sqrt(2 eps) of {where}, "
            f"because 1 {'+' if where == 'pi' else '-'} cos(theta) ~ (theta{' - pi' if where == 'pi' else ''})^2 / 2: "
            "eps = 1e-6 snaps theta up to 1.4e-3 away (1e-4 up to 1.4e-2). Keep the tolerance far smaller (1e-12), "
            "or take theta from atan2 (notebook 2, section 8), which needs none")


def _nan_hint(case: Case, reveal: bool = True) -> str:
    """A NaN (or infinite) result: what divides 0 by 0, or leaves acos's domain, on this R."""
    R, theta_true = case.truth["R"], case.truth["theta"]
    _, cosine = _trace_facts(R)
    if theta_true == 0.0:
        return ("the result holds NaN: at R = I, sin(theta) = 0 and R - R^T = 0, so (R - R^T) / (2 sin(theta)) is "
                "0/0. R = I is the even-k case of " + RECIPE + ": theta = 0 with any unit axis (log3: the zero matrix)")
    outside = ""
    if not -1.0 <= cosine <= 1.0:
        outside = (f" Here (tr R - 1)/2 = {cosine!r}" if reveal else " Here (tr R - 1)/2") + (
            " lies a rounding error outside [-1, 1], where np.arccos gives nan: clip it to [-1, 1] (np.clip) before acos.")
    if theta_true == math.pi:
        zero = _zero_denominators(R)
        also = ""
        if zero:
            names = " and the ".join(zero)
            also = (f" On this R also 1 + {' = 1 + '.join(zero)} = 0, so the {names} formula{'s' if len(zero) > 1 else ''} "
                    f"divide{'' if len(zero) > 1 else 's'} 0 by 0; only the {_working_formula(R)} formula works here.")
        return ("the result holds NaN. At theta = pi, R - R^T = 0 (R is symmetric), so the general formula has "
                "nothing to divide: (R - R^T) / (2 sin(theta)) gives 0, and dividing by its own norm gives 0/0 = nan."
                + also + outside + " theta = pi is the odd-k case of " + RECIPE + ": use its formula whose r_kk is largest")
    if outside:
        return "the result holds NaN." + outside
    return "the result holds NaN or infinity: something divided by zero, or np.arccos or np.sqrt got a value outside its domain"


def _decode_log3(W: np.ndarray) -> tuple[np.ndarray, float]:
    w = _vee(W)
    theta = float(np.linalg.norm(w))
    return (w / theta if theta > 0 else np.zeros(3)), theta


def _vee(W: np.ndarray) -> np.ndarray:
    """The vector of the skew part of ``W`` (averaging W_ij and -W_ji)."""
    return 0.5 * np.array([W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1]])


def _rotation_of(omega_hat: np.ndarray, theta: float) -> np.ndarray:
    """The grader's ``Rot(omega_hat, theta)``, for any non-zero axis (normalised here)."""
    return rb.rodrigues(omega_hat / np.linalg.norm(omega_hat), theta)


def _diagnose(case: Case, omega_hat: np.ndarray, theta: float, tol: float, what: str, exact: float = 0.0,
              reveal: bool = True) -> str:
    """What a wrong (finite) result equals, on this case: the hint that names the mistake, or "".

    ``omega_hat`` and ``theta`` are the result's (for log3: read off [omega_hat] theta, so a zero
    log is theta = 0); ``what`` is "axis_angle", "log3" or "rotation_angle" (omega_hat is None);
    ``exact`` is the relative tolerance of a precision group (0 for the others).  ``reveal``
    False (a hidden group): the same diagnosis, with no number of the case or the result in it.
    """
    R, theta_true = case.truth["R"], case.truth["theta"]
    trace, cosine = _trace_facts(R)
    norm = 1.0 if omega_hat is None else float(np.linalg.norm(omega_hat))
    gap = math.pi - theta_true

    def shown(revealed: str, hidden: str) -> str:
        return revealed if reveal else hidden

    angle = shown(f"{theta_true:g}", "a small angle")
    below_pi = shown(f"pi - {gap:.2g}", "an angle just below pi")
    # theta outside [0, pi]
    if theta_true > 0 and abs(theta - math.degrees(theta_true)) <= 1e-9 * max(1.0, theta):
        return (shown(f"theta = {theta:.6g} is theta_true = {theta_true:.6g} rad in degrees", "your theta is the right "
                      "angle in degrees") + ": the lecture's angles are in radians (np.arccos and np.arctan2 return "
                "radians; do not convert)")
    if theta > math.pi + tol:
        if omega_hat is not None and norm > 0 and distance(_rotation_of(omega_hat, theta), R) <= tol:
            return ("theta must be in [0, pi]: Rot(omega_hat, theta) = Rot(-omega_hat, 2 pi - theta), so return "
                    "-omega_hat and 2 pi - theta (" + RECIPE + ": restrict theta to [0, pi])")
        return shown(f"theta = {theta:.10g}", "your theta") + " is outside [0, pi]: " + RECIPE + " restricts theta to [0, pi]"
    if theta < -tol:
        return ("theta must be in [0, pi]: Rot(omega_hat, -theta) = Rot(-omega_hat, theta), so return -omega_hat "
                "and |theta|; sin(theta) = ||(r32 - r23, r13 - r31, r21 - r12)|| / 2 is never negative")
    # R = I
    if theta_true == 0.0:
        if abs(theta) <= tol and norm == 0.0:
            return ("R = I: the axis is undefined, so any unit axis is right, but it must be a unit vector (the exercise "
                    "suggests (1, 0, 0)); yours is the zero vector")
        return ""
    # theta = pi: the zero log, and the R = I branch taken at pi
    if theta_true == math.pi and (theta <= tol or norm == 0.0):
        if what == "rotation_angle":
            return (f"theta = {theta:.3g}, but tr R = {trace:.6g}: this R is a rotation by pi. sin(theta) = 0 both at "
                    "theta = 0 (R = I) and at theta = pi, so a test of R - R^T = 0, or asin, cannot tell them apart; "
                    "the cosine can: atan2(0, -1) = pi")
        if what == "axis_angle" and norm > 0:
            head = (f"theta = {theta:.3g} is the answer for R = I, but this R has tr R = {trace:.6g}, a rotation by pi. "
                    "R - R^T = 0 both at R = I (tr R = 3) and at theta = pi (tr R = -1): tell them apart by the trace.")
        elif what == "axis_angle":
            head = ("omega_hat came out 0: at theta = pi, R - R^T = 0 (R is symmetric), so the general formula "
                    "[omega_hat] = (R - R^T) / (2 sin(theta)) is 0.")
        else:
            head = ("your result is 0, the log of R = I, but this R is a rotation by pi (tr R = -1): R - R^T = 0 here "
                    "too (R is symmetric), so the general formula (R - R^T) theta / (2 sin(theta)) gives 0.")
        return (head + " theta = pi is the odd-k case of " + RECIPE + ": take the axis from its formula whose r_kk is "
                "largest." + _rounding_note(R))
    # theta snapped to pi, or to 0
    if gap > 0 and abs(theta - math.pi) <= 8 * np.spacing(math.pi):
        return (f"your theta is pi exactly, but this R is a rotation by {below_pi}"
                + shown(f", with (tr R - 1)/2 = {cosine:.17g}", "") + ": your test for tr R = -1 has a tolerance that "
                "takes it for a rotation by pi. " + _snap_explained("pi"))
    if theta_true > 0 and theta == 0.0:
        if cosine == 1.0:
            return (f"your theta is 0, but this R is a rotation by {angle}. Two things give 0 here: a test for "
                    "R = I with a tolerance (np.allclose(R, I) takes theta below about 1e-8 for 0), and acos itself: "
                    "(tr R - 1)/2 rounds to exactly 1 at this theta (cos(theta) = 1 - theta^2/2, and theta^2/2 is "
                    "below the spacing of floats just under 1, 1.1e-16). Only R = I exactly needs the branch, and "
                    "sin(theta) = ||(r32 - r23, r13 - r31, r21 - r12)|| / 2 still holds every digit: take theta from "
                    "atan2 of sin and cos (notebook 2, section 8)")
        return (f"your theta is 0 (the R = I branch), but this R is a rotation by {angle}: your test for R = I "
                "has a tolerance (or np.allclose(R, I), which takes theta below about 1e-8 for 0). Only R = I exactly "
                "needs the branch. " + _snap_explained("0"))
    # the log of R^T: the rotation by -theta
    if omega_hat is not None and norm > 0:
        turned = _rotation_of(omega_hat, theta)
        if distance(turned, R.T) <= max(tol, 1e-9) and distance(R.T, R) > 2 * tol:
            return _sign_hint(cosine)
    if what == "rotation_angle" and abs(theta - gap) <= max(tol, 1e-9) and abs(gap - theta_true) > 2 * tol:
        return ("this is pi - theta: asin(sin(theta)) cannot tell theta from pi - theta (both have the same sine); "
                "theta = atan2(sin(theta), cos(theta)) can")
    # a non-unit axis: (R - R^T) / (2 sin(theta)) with the sine of an inaccurate theta
    if what == "axis_angle" and abs(norm - 1.0) > tol:
        sine = 0.5 * float(np.linalg.norm(R - R.T)) / math.sqrt(2)
        for factor, vector in ((1, "(r32 - r23, r13 - r31, r21 - r12) / 2 = sin(theta) omega_hat"),
                               (2, "(r32 - r23, r13 - r31, r21 - r12) = 2 sin(theta) omega_hat")):
            if sine > tol and abs(norm - factor * sine) <= 1e-9 * max(1.0, norm):
                return (shown(f"omega_hat has norm {norm:.9g} = ", "the length of your omega_hat is ")
                        + f"{'2 ' if factor == 2 else ''}sin(theta): it is {vector}, "
                        f"not yet divided by {'2 ' if factor == 2 else ''}sin(theta) (" + RECIPE + ")")
        if theta > 0 and abs(norm - sine / math.sin(theta)) <= 1e-6 * max(1.0, norm):
            return (shown(f"omega_hat has norm {norm:.9g}: it", "your omega_hat is not a unit vector: it")
                    + " is (R - R^T) / (2 sin(theta)) with your theta, whose sine "
                    + shown(f"{math.sin(theta):.6g} ", "") + "is not ||(r32 - r23, r13 - r31, r21 - r12)|| / 2"
                    + shown(f" = {sine:.6g}", "") + ": your theta is off. " + _acos_explained(theta_true))
        return ("omega_hat must be a unit vector; " + shown(f"yours has norm {norm:.9g}", "yours is not")
                + ": normalise it, omega_hat / ||omega_hat||")
    # precision: the digits acos loses, the digits the general formula loses near pi
    if exact:
        from_cosine = _from_the_cosine(R, theta, what)
        if what == "log3" and from_cosine:
            return ("your [omega_hat] theta is the general formula (R - R^T) theta / (2 sin(theta)) with theta = "
                    "acos((tr R - 1)/2), to the last bits of the cosine"
                    + shown(f"; it is off by a relative "
                            f"{float(np.linalg.norm(omega_hat * theta - case.truth['r'])) / theta_true:.1e}", "")
                    + ". " + _acos_explained(theta_true))
        if abs(theta - theta_true) > exact * theta_true:
            if from_cosine:
                return ("your theta is acos((tr R - 1)/2), to the last bits of the cosine, and off by a relative "
                        + shown(f"{abs(theta - theta_true) / theta_true:.1e}", "error above the group's")
                        + ": " + _acos_explained(theta_true))
            return ("your theta is off by a relative "
                    + shown(f"{abs(theta - theta_true) / theta_true:.1e}", "error") + f" (the group allows {exact:g})")
        if what == "axis_angle" and abs(norm - 1.0) > exact / 3:
            if from_cosine:
                return (shown(f"omega_hat has norm {norm!r}", "your omega_hat is not a unit vector to the group's "
                                                                  "precision")
                        + ": it is (R - R^T) / (2 sin(theta)) with theta = acos((tr R - 1)/2). Near pi, sin(theta) ~ "
                        "pi - theta is small, so the cosine's rounding, tiny against theta, is a large relative error "
                        "in sin(theta) and in the axis's length. " + _acos_explained(theta_true))
            return (shown(f"omega_hat has norm {norm!r}", "your omega_hat is not a unit vector")
                    + f": the group asks for omega_hat theta to a relative {exact:g}; normalise it")
        if omega_hat is not None and norm > 0 and float(omega_hat @ case.truth["r"]) < 0:
            return _sign_hint(cosine)
        if omega_hat is not None and norm > 0:
            error = float(np.linalg.norm(omega_hat / norm - case.truth["r"] / theta_true))
            if cosine < -0.5:
                return ("your theta is accurate, but omega_hat is off" + shown(f" by {error:.1e}", "")
                        + ": near pi, (R - R^T) / (2 sin(theta)) divides rounding errors of about 1e-16 by "
                        + shown(f"2 sin(theta) = {2 * math.sin(theta):.1e}", "the small 2 sin(theta)") + ". "
                        "Take the axis from the symmetric part, (R + R^T)/2 - cos(theta) I = (1 - cos(theta)) omega_hat "
                        "omega_hat^T, which divides by nothing small there (notebook 2, section 8)")
            return ("your theta is accurate, but omega_hat is off" + shown(f" by {error:.1e}", "")
                    + f" (the group allows a relative {exact:g})")
    return ""


def _sign_hint(cosine: float) -> str:
    """The result is the log of R^T (the rotation by -theta): where the sign went wrong."""
    if cosine < -0.5:
        return ("the axis has the wrong sign: Rot(-omega_hat, theta) = R^T. Near pi, (R + R^T)/2 - cos(theta) I "
                "= (1 - cos(theta)) omega_hat omega_hat^T gives omega_hat only up to its sign: take the sign "
                "from R - R^T = 2 sin(theta) [omega_hat] (omega_hat . (r32 - r23, r13 - r31, r21 - r12) > 0)")
    return ("this is the log of R^T, the rotation by -theta: [omega_hat] = (R - R^T) / (2 sin(theta)), so "
            "omega_hat_1 = (r32 - r23) / (2 sin(theta)), i.e. (R[2, 1] - R[1, 2]) / ..., not r23 - r32 ("
            + RECIPE + ")")


def _from_the_cosine(R: np.ndarray, theta: float, what: str) -> bool:
    """Whether ``theta`` (log3: the length of [omega_hat] theta) is what acos of the cosine gives, to its last bits.

    The cosine (tr R - 1)/2 is tried a few units in the last place either side, the differences of
    computing the trace in another order; for log3 the length of the general formula's result,
    theta ||vee(R - R^T)|| / (2 sin(theta)), is compared.
    """
    _, cosine = _trace_facts(R)
    sine = 0.5 * float(np.linalg.norm([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]))
    candidates = [cosine]
    up = down = cosine
    for _ in range(4):
        up, down = float(np.nextafter(up, 2.0)), float(np.nextafter(down, -2.0))
        candidates += [up, down]
    for c in candidates:
        if not -1.0 <= c <= 1.0:
            continue
        angle = math.acos(c)
        if what == "log3":
            if angle > 0 and math.sin(angle) > 0 and abs(theta - angle * sine / math.sin(angle)) <= 1e-13 * theta:
                return True
        elif abs(theta - angle) <= 4 * float(np.spacing(angle)):
            return True
    return False


def _zero_division_hint(case: Case, error: str, reveal: bool = True) -> str:
    R, theta_true = case.truth["R"], case.truth["theta"]
    _, cosine = _trace_facts(R)
    head = f"the call divides by zero ({error}): "
    if theta_true == 0.0:
        return head + ("at R = I, sin(theta) = 0 (and R - R^T = 0). R = I is the even-k case of " + RECIPE +
                       ": theta = 0 with any unit axis, nothing to divide (log3: the zero matrix)")
    if theta_true == math.pi:
        zero = _zero_denominators(R)
        also = f"; on this R also 1 + {' = 1 + '.join(zero)} = 0" if zero else ""
        return head + (f"at theta = pi, sin(theta) = 0{also}. theta = pi is the odd-k case of " + RECIPE +
                       f": use its formula whose r_kk is largest (here the {_working_formula(R)} one)")
    if cosine == 1.0:
        angle = f"{theta_true:g}" if reveal else "a small angle"
        return head + (f"this R is a rotation by {angle}, but (tr R - 1)/2 rounds to exactly 1 here, so acos "
                       "gives theta = 0 and sin(theta) = 0. sin(theta) = ||(r32 - r23, r13 - r31, r21 - r12)|| / 2 is "
                       "not 0: take theta from atan2 of sin and cos, and divide by that sine (notebook 2, section 8)")
    return head + "on this R nothing in the lecture's formulas is zero: look for the division in your code"


def _acos_explained(theta_true: float) -> str:
    where = "pi" if theta_true > 1 else "0"
    return (f"acos loses digits near {where}: its slope -1/sin(theta) is infinite at 0 and pi, so the rounding of "
            "tr R (about 1e-16) becomes about 1e-16/sin(theta) in theta (and near 0, cos(theta) rounds to 1). Take theta "
            "from atan2(sin(theta), cos(theta)), with sin(theta) = ||(r32 - r23, r13 - r31, r21 - r12)|| / 2 "
            "(notebook 2, section 8)")


# =========================================================================== judges


def _judge_axis_and_angle(case: Case, omega_hat, theta: float, tol: float, what: str, reveal: bool = True) -> Verdict:
    R = case.truth["R"]

    def hint() -> str:
        return _diagnose(case, omega_hat, theta, tol, what, reveal=reveal)

    if theta < -tol or theta > math.pi + tol:
        return Verdict(False, f"theta = {theta:.10g} is outside [0, pi]", hint())
    if case.truth["theta"] == 0.0:  # R = I: any axis, theta must be 0
        if abs(theta) > tol:
            return Verdict(False, f"R = I has theta = 0, got theta = {theta:.6g}", hint())
        return PASS
    if float(np.linalg.norm(omega_hat)) == 0.0:
        return Verdict(False, "omega_hat is the zero vector", hint())
    verdict = within(_rotation_of(omega_hat, theta), R, tol, "Rot(omega_hat, theta) of the result", "R")
    if verdict.ok:
        return PASS
    return Verdict(False, verdict.reason, hint())


def _nan_parts(parts) -> bool:
    """Whether a returned (omega_hat, theta) holds NaN or infinity (as arrays or numbers)."""
    for part in parts:
        if type(part) is np.ndarray and part.dtype.kind == "f" and not np.isfinite(part).all():
            return True
        if type(part) is float and not math.isfinite(part):
            return True
    return False


def judge_axis_angle(case: Case, value, tol: float, reveal: bool = True) -> Verdict:
    parts, verdict = pair(value, "(omega_hat, theta)")
    if parts is None:
        return verdict
    if _nan_parts(parts):
        return Verdict(False, "the result holds NaN or infinity", _nan_hint(case, reveal))
    omega_hat, verdict = float_array(parts[0], (3,), "omega_hat")
    if omega_hat is None:
        return verdict
    theta, verdict = real_number(parts[1])
    if theta is None:
        return verdict
    norm = float(np.linalg.norm(omega_hat))
    if abs(norm - 1.0) > tol:
        return Verdict(False, f"omega_hat should be a unit vector, got norm {norm:.10g}",
                       _diagnose(case, omega_hat, theta, tol, "axis_angle", reveal=reveal))
    return _judge_axis_and_angle(case, omega_hat, theta, tol, "axis_angle", reveal)


def judge_axis_angle_exact(case: Case, value, tol: float) -> Verdict:
    """Robustness (hidden): omega_hat theta must match the exact exponential coordinates (``tol`` relative)."""
    verdict = judge_axis_angle(case, value, 1e-6, reveal=False)
    if not verdict.ok:
        return verdict
    omega_hat, theta = np.asarray(value[0], dtype=float), float(np.asarray(value[1]))
    verdict = within_relative(omega_hat * theta, case.truth["r"], tol, "omega_hat theta")
    if verdict.ok:
        return PASS
    return Verdict(False, verdict.reason, _diagnose(case, omega_hat, theta, 1e-6, "axis_angle", exact=tol, reveal=False))


def judge_log3(case: Case, value, tol: float, reveal: bool = True) -> Verdict:
    if type(value) is np.ndarray and value.dtype.kind == "f" and value.shape == (3, 3) and not np.isfinite(value).all():
        return Verdict(False, "the result holds NaN or infinity", _nan_hint(case, reveal))
    if type(value) is np.ndarray and value.shape == (3,):
        return Verdict(False, "the result should have shape (3, 3), got shape (3,)",
                       "log3 returns the 3x3 skew-symmetric matrix [omega_hat] theta, not the vector omega_hat theta: "
                       "hat(omega_hat * theta)")
    W, verdict = float_array(value, (3, 3))
    if W is None:
        return verdict
    if distance(W, -W.T) > tol:
        hint = ("log3 returns [omega_hat] theta, a skew-symmetric matrix: build it from the vector omega_hat * theta "
                "(notebook 2's hat(omega_hat * theta))")
        return Verdict(False, "the result is not skew-symmetric (W^T != -W)", hint)
    omega_hat, theta = _decode_log3(W)
    if theta == 0.0 and case.truth["theta"] != 0.0:
        return Verdict(False, "the result is the zero matrix", _diagnose(case, omega_hat, theta, tol, "log3", reveal=reveal))
    return _judge_axis_and_angle(case, omega_hat if theta > 0 else E_X, theta, tol, "log3", reveal)


def judge_log3_exact(case: Case, value, tol: float) -> Verdict:
    """Robustness (hidden): the vector of the result must match the exact exponential coordinates (relative)."""
    verdict = judge_log3(case, value, 1e-6, reveal=False)
    if not verdict.ok:
        return verdict
    omega_hat, theta = _decode_log3(np.asarray(value))
    verdict = within_relative(_vee(np.asarray(value)), case.truth["r"], tol, "[omega_hat] theta")
    if verdict.ok:
        return PASS
    return Verdict(False, verdict.reason, _diagnose(case, omega_hat, theta, 1e-6, "log3", exact=tol, reveal=False))


def _judge_angle(case: Case, value, tol: float, relative: bool) -> Verdict:
    theta, verdict = real_number(value)
    if theta is None:
        if type(value) is float or (type(value) is np.ndarray and value.size == 1 and value.dtype.kind == "f"):
            return Verdict(False, verdict.reason, _nan_hint(case))
        return verdict
    truth = case.truth["theta"]
    error = abs(theta - truth)
    if error <= (tol * truth if relative else tol):
        return PASS
    reason = f"theta = {theta!r}, expected {truth!r} (error {error:.2g}{', relative ' + format(error / truth, '.2g') if relative and truth else ''})"
    return Verdict(False, reason, _diagnose(case, None, theta, 1e-6 if relative else tol, "rotation_angle",
                                            exact=tol if relative else 0.0))


def judge_angle(case: Case, value, tol: float) -> Verdict:
    """rotation_angle, absolute tolerance."""
    return _judge_angle(case, value, tol, relative=False)


def judge_angle_exact(case: Case, value, tol: float) -> Verdict:
    """rotation_angle, relative tolerance (the precision groups)."""
    return _judge_angle(case, value, tol, relative=True)


# =========================================================================== group diagnoses


def _read(case_outcome: Judged, what: str):
    """The (omega_hat, theta) of a returned value, or None (not returned, wrong form, NaN)."""
    outcome = case_outcome.outcome
    if outcome.status != "returned":
        return None
    value = outcome.value
    try:
        if what == "log3":
            W = np.asarray(value, dtype=float)
            if W.shape != (3, 3) or not np.isfinite(W).all():
                return None
            return _decode_log3(W)
        omega_hat, theta = np.asarray(value[0], dtype=float), float(np.asarray(value[1], dtype=float))
        if omega_hat.shape != (3,) or not np.isfinite(omega_hat).all() or not math.isfinite(theta):
            return None
        return omega_hat, theta
    except (TypeError, ValueError, IndexError):
        return None


def _returned_nan(j: Judged) -> bool:
    return j.outcome.status == "returned" and "NaN" in j.verdict.reason


def _first_failing(judged) -> Judged | None:
    return next((j for j in judged if not j.case.probe and not j.verdict.ok), None)


def _zero_division(judged, reveal: bool = True) -> str:
    failing = _first_failing(judged)
    if failing is not None and failing.outcome.status == "raised" \
            and "ZeroDivisionError" in failing.outcome.exception_types:
        return _zero_division_hint(failing.case, failing.outcome.error, reveal)
    return ""


def _diagnose_log_group(judged, tol: float) -> str:
    """Every log group: a ZeroDivisionError (Python floats raise it where numpy gives nan) is explained from the case."""
    return _zero_division(judged)


def _diagnose_hidden_log_group(judged, tol: float) -> str:
    """The same, for a hidden group: nothing of the case in the hint."""
    return _zero_division(judged, reveal=False)


def _diagnose_pi(what: str):
    """The theta = pi groups: the probe Rot((1, 2, 2)/3, pi) says whether the student's theta = pi branch works."""

    def diagnose(judged, tol: float) -> str:
        failing = _first_failing(judged)
        probe = next((j for j in judged if j.case.probe), None)
        if failing is not None and _zero_division(judged) and (probe is None or not probe.verdict.ok):
            return _zero_division(judged)
        if failing is None or probe is None or not probe.verdict.ok:
            return ""  # without a working theta = pi branch the judge's diagnosis stands
        R = failing.case.truth["R"]
        works = (f"your theta = pi branch works: it gives the right axis for Rot({PROBE_AXIS[0]}, pi), whose tr R is "
                 "exactly -1 and every 1 + r_kk > 0.")
        if _returned_nan(failing) or _zero_division(judged):
            zero = _zero_denominators(R)
            if zero:
                names = " and the ".join(zero)
                return (f"{works} But this R has 1 + {' = 1 + '.join(zero)} = 0: the {names} formula"
                        f"{'s divide' if len(zero) > 1 else ' divides'} by zero here (0/0, which numpy makes nan). "
                        "Use the formula "
                        f"whose r_kk is largest, here the {_working_formula(R)} one: it never divides by anything "
                        "below sqrt(4/3) (" + RECIPE + ", theta = k pi)")
            return _zero_division(judged)
        read = _read(failing, what)
        trace, _ = _trace_facts(R)
        if read is not None and trace != -1.0 and (read[1] <= tol or float(np.linalg.norm(read[0])) == 0.0
                                                   or abs(read[1] - math.pi) > tol):
            return (f"{works} But it is not taken here: computed, this R has tr R = {trace!r}, not exactly -1 "
                    "(rounding), so an exact test (tr R == -1, or (tr R - 1)/2 <= -1) misses it and the general "
                    "formula runs on a symmetric R. Compare with a small tolerance (|tr R + 1| < 1e-12, say)")
        return ""

    return diagnose


# =========================================================================== the groups

LOG_GENERAL_HINT = (
    RECIPE + ": theta = acos((tr R - 1) / 2) and [omega_hat] = (R - R^T) / (2 sin(theta)) when theta != k pi"
)
LOG_IDENTITY_HINT = (
    "R = I means theta = 0 (even k on " + RECIPE + "): the axis is undefined, any unit axis is right, "
    "theta must be 0 (log3: the zero matrix)"
)
LOG_PI_X_HINT = (
    "Rot(x, pi) = diag(1, -1, -1) has r22 = r33 = -1: of the slide's three theta = pi formulas only the r11 one, "
    "omega_hat = [1 + r11, r21, r31] / sqrt(2 (1 + r11)), works on it; the rule: use the formula whose r_kk is largest"
)
LOG_PI_Y_HINT = (
    "Rot(y, pi) = diag(-1, 1, -1) has r11 = r33 = -1: of the slide's three theta = pi formulas only the r22 one "
    "works on it; the rule: use the formula whose r_kk is largest"
)
LOG_PI_Z_HINT = (
    "Rot(z, pi) = diag(-1, -1, 1) has tr R = -1, theta = pi (the odd-k case of " + RECIPE + "): of the slide's "
    "three formulas only the r33 one works on it; the rule: use the formula whose r_kk is largest"
)
LOG_PI_HINT = (
    "tr R = -1 here (up to rounding): theta = pi, the odd-k case of " + RECIPE + ", where R - R^T = 0 gives no "
    "axis; the slide's three formulas do, the one whose r_kk is largest never divides by zero"
)
LOG_NEAR_PI_HINT = (
    "these rotations are by pi - 1e-2 ... pi - 1e-3, not by pi: the result must be accurate to 1e-6, so a test for "
    "tr R = -1 must not take them for rotations by pi (a tolerance eps on cos(theta) snaps theta within "
    "sqrt(2 eps) of pi)"
)
LOG_TINY_HINT = (
    "this hidden group asks for full precision only: omega_hat theta to a relative error of 1e-6 for theta from "
    "1e-3 down to 1e-12 -- no threshold may take these R for I, and theta must keep its digits (acos does not, "
    "atan2 does: notebook 2, section 8)"
)
LOG_BELOW_PI_HINT = (
    "this hidden group asks for full precision only: omega_hat theta to a relative error of 1e-10 for theta from "
    "pi - 1e-4 to pi - 1e-12 (the public 'theta near pi' group already checks tolerances); theta by atan2 and, "
    "near pi, the axis from the symmetric part (R + R^T)/2 get there (notebook 2, section 8)"
)


def _log_groups(judge, judge_exact, what: str) -> tuple[Group, ...]:
    return (
        *slide_and_random(_log_slide, _log_random, judge, LOG_GENERAL_HINT, diagnose=_diagnose_log_group),
        Group("R = I", _log_identity, judge, LOG_IDENTITY_HINT, diagnose=_diagnose_log_group),
        Group("theta = pi about x", _log_pi("x"), judge, LOG_PI_X_HINT, diagnose=_diagnose_pi(what)),
        Group("theta = pi about y", _log_pi("y"), judge, LOG_PI_Y_HINT, diagnose=_diagnose_pi(what)),
        Group("theta = pi about z", _log_pi("z"), judge, LOG_PI_Z_HINT, diagnose=_diagnose_pi(what)),
        Group("theta = pi about other axes", _log_pi_other, judge, LOG_PI_HINT, diagnose=_diagnose_pi(what)),
        Group("theta near pi", lambda rng: _ladder(NEAR_PI_GAPS, from_pi=True), judge, LOG_NEAR_PI_HINT,
              diagnose=_diagnose_log_group),
        integer_input(_log_integers, judge, "R"),
        lists_and_tuples(lambda: _log_slide()[:2], judge),
        input_not_modified(lambda rng: _log_random(rng)[:20], ("R",)),
        Group("tiny theta", lambda rng: _ladder(TINY_THETAS, from_pi=False), judge_exact, LOG_TINY_HINT,
              kind="robustness", hidden=True, diagnose=_diagnose_hidden_log_group),
        Group("theta just below pi", lambda rng: _ladder(BELOW_PI_GAPS, from_pi=True), judge_exact, LOG_BELOW_PI_HINT,
              kind="robustness", hidden=True, diagnose=_diagnose_hidden_log_group),
    )


AXIS_ANGLE = Spec(
    "axis_angle",
    "axis_angle(R)",
    "Matrix Logarithm of Rotations",
    "02_matrix_logarithm",
    _log_groups(judge_axis_angle, judge_axis_angle_exact, "axis_angle"),
)


def _with_log3_expected(make):
    def make_log3(rng):
        return [Case(c.label, c.args, rb.skew(c.truth["r"]), c.truth, c.raises, c.probe) for c in make(rng)]

    return make_log3


def _log3_groups() -> tuple[Group, ...]:
    """log3 has the groups of axis_angle, judged on [omega_hat] theta."""
    groups = _log_groups(judge_log3, judge_log3_exact, "log3")
    return tuple(dataclasses.replace(g, make=_with_log3_expected(g.make)) for g in groups)


LOG3 = Spec("log3", "log3(R)", "Matrix Logarithm of Rotations", "02_matrix_logarithm", _log3_groups())


# =========================================================================== rotation_angle


def _angle_cases(cases: list[Case]) -> list[Case]:
    return [Case(c.label, c.args, c.truth["theta"], c.truth, c.raises, c.probe) for c in cases]


ANGLE_HINT = (
    "theta = atan2(sin(theta), cos(theta)) with cos(theta) = (tr R - 1)/2 (" + RECIPE + ") and sin(theta) = "
    "||(r32 - r23, r13 - r31, r21 - r12)|| / 2 (notebook 2, section 8)"
)


def _angle_pi(rng) -> list[Case]:
    r = 1 / math.sqrt(2)
    return [
        _log_case("R = Rot(x, pi)", _pi_rotation(E_X), E_X, math.pi),
        _log_case("R_sb: Rot((1, 0, 1)/sqrt 2, pi)", SLIDE.R_sb, [r, 0, r], math.pi),
    ] + [_log_case(_rounding_label(name, _pi_rotation(a)), _pi_rotation(a), a, math.pi) for name, a in ROUNDING_PI_AXES]


ROTATION_ANGLE = Spec(
    "rotation_angle",
    "rotation_angle(R)",
    "Matrix Logarithm of Rotations (and beyond the slides: numerical robustness)",
    "02_matrix_logarithm",
    (
        *slide_and_random(lambda: _angle_cases(_log_slide()), lambda rng: _angle_cases(_log_random(rng)),
                          judge_angle, ANGLE_HINT),
        Group("R = I", lambda rng: _angle_cases(_log_identity(rng)), judge_angle, "R = I: theta = 0"),
        Group("theta = pi", lambda rng: _angle_cases(_angle_pi(rng)), judge_angle,
              "tr R = -1 (up to rounding): theta = pi; (tr R - 1)/2 may round a hair below -1, where acos is nan"),
        Group("theta near pi", lambda rng: _angle_cases(_ladder(NEAR_PI_GAPS, from_pi=True)), judge_angle,
              LOG_NEAR_PI_HINT),
        # the exercise is beyond the slides, and these groups are its point: public, and kind "edge"
        Group("tiny theta", lambda rng: _angle_cases(_ladder(TINY_THETAS, from_pi=False)), judge_angle_exact,
              "theta from 1e-3 down to 1e-12, to a relative error of 1e-10: " + ANGLE_HINT),
        Group("theta just below pi", lambda rng: _angle_cases(_ladder(BELOW_PI_GAPS, from_pi=True)), judge_angle_exact,
              "theta from pi - 1e-4 to pi - 1e-12, to a relative error of 1e-10: " + ANGLE_HINT),
        integer_input(lambda: _angle_cases(_log_integers()), judge_angle, "R"),
        lists_and_tuples(lambda: _angle_cases(_log_slide()[:2]), judge_angle),
        input_not_modified(lambda rng: _angle_cases(_log_random(rng)[:20]), ("R",)),
    ),
)

SPECS = (AXIS_ANGLE, LOG3, ROTATION_ANGLE)
