"""Cases for screw motions (notebook 06): screw_to_axis, exp6, log6, and the worked values.

Lynch & Park, Section 3.3.2 (the screw interpretation of a twist) and 3.3.3
(exponential coordinates of rigid-body motions).  The judges check meaning:

* ``exp6`` is a function, so its result is compared with ``e^([S] theta)``;
* ``log6`` is right when its result is in se(3) (bottom row zero, the
  top-left block skew-symmetric), its rotation angle ``||omega|| theta`` is at
  most pi and ``exp6`` of it gives ``T`` back: both signs at ``theta = pi``
  pass, and ``R = I`` must come back as the pure translation ``[[0, p], [0,
  0]]`` (``exp6`` of anything else with ``||omega|| <= pi`` is not ``T``);
* ``log6``'s two hidden groups ask for full precision only (``theta`` from
  1e-3 down to 1e-12, and ``pi - theta`` from 1e-4 down to 1e-12): ``omega
  theta`` and ``v theta`` each to a relative 1e-10; ``exp6``'s hidden group
  asks for ``e^([S] theta)`` to 1e-10 for ``theta`` from 1e-3 down to 1e-9,
  which no threshold on ``theta`` passes either.  No threshold passes the first (a
  pure translation for a small rotation is off by ``theta ||p|| / 2``), and
  neither does a ``log3`` by ``acos``; near pi, only a ``log3`` that keeps its
  digits there passes the second.

**No seed decides a grade**: the random groups draw generic screws (a
mistake in any term of ``G(theta)`` or ``G^-1(theta)`` shows on each of them)
and keep their angles away from 0 and pi, like notebook 2's, with a fixed case
at each end of their range; the rest are fixed cases.

**Hints are diagnoses**: the judges compute what each classic mistake returns
on the case -- a wrong sign in ``G(theta)``, ``v theta`` without ``G``, the
pure translation's answer for a rotation, ``v`` for ``v theta``, ``s_hat x q``
for ``-s_hat x q`` -- and name the one the returned value equals.
"""

from __future__ import annotations

import math

import numpy as np

import rigidbody as rb
from rigidbody import sampling
from rigidbody.examples import SLIDE

from ..judging import (citing, distance, float_array, is_the_mistake, name_the_mistake, within, within_or_named,
                       within_relative)
from ..model import PASS, Case, Group, Judged, Spec, Verdict
from ._common import WORKED_EXAMPLES, input_not_modified, integer_input, lists_and_tuples, slide_and_random
from .logarithm import PROBE_AXIS, RANDOM_GAP, ROUNDING_PI_AXES, _pi_rotation, _random_rotations
from .rotations import E_X, E_Y, E_Z, FIXED_AXES
from .transforms import transform
from .velocities import ORDER, se3_matrix, swap

RANDOM = 200
NOTEBOOK = "06_screw_motions"
SECTION_SCREW = "Lynch & Park 3.3.2 (the screw interpretation of a twist)"
SECTION_EXP = "Lynch & Park 3.3.3, Proposition 3.25 (exp: se(3) -> SE(3))"
SECTION_LOG = "Lynch & Park 3.3.3 (the matrix logarithm of rigid-body motions)"

#: The phrase of every "a sign of G(theta) is wrong" diagnosis.
G_SIGN = "G(theta) has a wrong sign"
#: The log3 log6 is built on (notebook 6's cell "Your log3").
YOUR_LOG3 = "the log3 your log6 uses (the cell 'Your log3' of notebook 6)"

#: theta of the hidden "tiny theta" group; pi - theta of the hidden "theta just below pi" group.
TINY_THETAS = (1e-3, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-12)
BELOW_PI_GAPS = (1e-4, 1e-6, 1e-8, 1e-10, 1e-12)
#: pi - theta of the public "theta near pi" group (absolute tolerance): where a tolerance in log3 snaps.
NEAR_PI_GAPS = (1e-2, 5e-3, 2e-3, 1e-3)
#: theta of exp6's hidden "tiny theta" group, down to 1e-9: below 1e-10 a threshold's error (about theta) would
#: be within the group's tolerance, 1e-10.
EXP_TINY_THETAS = (1e-3, 1e-5, 1e-7, 1e-9)
#: The translation of the fixed log6 cases: not along any of the fixed axes, of length 3.
FIXED_P = np.array([1.0, -2.0, 2.0])


def _arr(value) -> np.ndarray:
    return np.array(value, dtype=float)


def _vee(W) -> np.ndarray:
    W = np.asarray(W, dtype=float)
    return 0.5 * np.array([W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1]])


def _se3(w, u) -> np.ndarray:
    """[S] theta = [[ [w], u ], [0, 0]] from omega theta = w and v theta = u."""
    return rb.vec_to_se3(np.concatenate([np.asarray(w, dtype=float), np.asarray(u, dtype=float)]))


#: Lynch & Park's screw in the plane (Section 3.3.3): {b} at 30 deg, then at 60 deg about the same screw.
BOOK_T_SB = rb.rp_to_trans(rb.rodrigues([0, 0, 1], math.pi / 6), [1, 2, 0])
BOOK_T_SC = rb.rp_to_trans(rb.rodrigues([0, 0, 1], math.pi / 3), [2, 1, 0])


# =========================================================================== screw_to_axis


def screw_mistakes(q, s_hat, h: float, S) -> tuple[tuple[np.ndarray, str], ...]:
    """The classic wrong screw axes of ``(q, s_hat, h)``, whose right one is ``S``, each with its diagnosis."""
    if math.isinf(h):
        return (
            (np.concatenate([s_hat, np.zeros(3)]), "h = inf is a pure translation: omega = 0 and v = s_hat, "
                                                   "S = (0, s_hat) (yours is the rotation's (s_hat, 0))"),
            (np.concatenate([s_hat, np.cross(q, s_hat)]), "h = inf is a pure translation, S = (0, s_hat): yours is "
                                                          "the pure rotation (h = 0) about the same axis"),
            (swap(S), f"your result is (v, omega): {ORDER}; for h = inf, S = (0, s_hat)"),
        )
    return (
        (np.concatenate([s_hat, np.cross(s_hat, q) + h * s_hat]),
         "your v is s_hat x q + h s_hat: the sign of the cross product. v = -s_hat x q + h s_hat = q x s_hat + "
         "h s_hat (the point at the origin, at -q from the axis, moves with omega x (-q))"),
        (np.concatenate([s_hat, np.cross(q, s_hat)]), "your v is -s_hat x q: the pitch term h s_hat is missing "
                                                      "(v = -s_hat x q + h s_hat)"),
        (np.concatenate([s_hat, np.cross(q, s_hat) - h * s_hat]), "your pitch term has the wrong sign: "
                                                                  "v = -s_hat x q + h s_hat"),
        (swap(S), f"your result is (v, omega): {ORDER}: S = (s_hat, -s_hat x q + h s_hat)"),
    )


@citing("notebook 6, section 1")
def judge_screw_to_axis(case: Case, value, tol: float) -> Verdict:
    q, s_hat, h = (np.asarray(a, dtype=float) for a in case.args)
    h = float(h)
    if type(value) is np.ndarray and value.dtype.kind == "f" and value.shape == (6,) and not np.isfinite(value).all():
        if math.isinf(h):
            return Verdict(False, "the result holds NaN or infinity",
                           "h = np.inf is a pure translation, S = (0, s_hat): the formula's h s_hat is inf there "
                           "(and inf * 0 = nan); test h == np.inf first and return (0, 0, 0, s_hat)")
        return Verdict(False, "the result holds NaN or infinity")
    S, verdict = float_array(value, (6,))
    if S is None:
        return verdict
    return within_or_named(S, case.expected, tol, lambda: screw_mistakes(q, s_hat, h, case.expected))


def _screw_case(label: str, q, s_hat, h) -> Case:
    q, s_hat = _arr(q), _arr(s_hat)
    return Case(label, (q, s_hat, float(h)), rb.screw_to_axis(q, s_hat, h))


def _screw_slide() -> list[Case]:
    return [
        _screw_case("q = (3, 0, 0), s_hat = z, h = 2", [3, 0, 0], [0, 0, 1], 2),
        _screw_case("the book's screw in the plane (3.3.3): q = (3.37, 3.37, 0), s_hat = z, h = 0",
                    [1.5 + math.sqrt(3) / 2 + 1, 1.5 + math.sqrt(3) / 2 + 1, 0], [0, 0, 1], 0),
        _screw_case("q = (0, 1, 2), s_hat = (2, 3, 6)/7, h = -0.5", [0, 1, 2], np.array([2, 3, 6]) / 7, -0.5),
    ]


def _screw_random(rng, n=RANDOM) -> list[Case]:
    cases = []
    for k in range(n):
        q = rng.standard_normal(3) * 2
        s_hat = sampling.random_unit_vectors(rng)
        h = float(rng.uniform(0.2, 2.0) * rng.choice([-1, 1]))
        cases.append(_screw_case(f"random screw {k + 1}", q, s_hat, h))
    return cases


SCREW_HINT = (SECTION_SCREW + ": S = (omega, v) = (s_hat, -s_hat x q + h s_hat) for a finite pitch h, "
              "S = (0, s_hat) for h = inf")

SCREW_TO_AXIS = Spec(
    "screw_to_axis",
    "screw_to_axis(q, s_hat, h)",
    SECTION_SCREW,
    NOTEBOOK,
    (
        *slide_and_random(_screw_slide, _screw_random, judge_screw_to_axis, SCREW_HINT, name=WORKED_EXAMPLES),
        Group("h = 0 (a pure rotation)",
              lambda rng: [_screw_case("q = (1, 2, 3), s_hat = x, h = 0", [1, 2, 3], [1, 0, 0], 0),
                           _screw_case("q = (0, -2, 0), s_hat = (1, 0, 1)/sqrt 2, h = 0", [0, -2, 0],
                                       np.array([1, 0, 1]) / math.sqrt(2), 0)],
              judge_screw_to_axis, "h = 0 is a pure rotation about the axis through q: S = (s_hat, -s_hat x q)"),
        Group("h = infinity (a pure translation)",
              lambda rng: [_screw_case("q = (1, 2, 3), s_hat = z, h = inf", [1, 2, 3], [0, 0, 1], math.inf),
                           _screw_case("q = (0, 0, 0), s_hat = (2, 3, 6)/7, h = inf", [0, 0, 0],
                                       np.array([2, 3, 6]) / 7, math.inf)],
              judge_screw_to_axis, "h = inf (np.inf) is a pure translation along s_hat: S = (0, s_hat), whatever q is"),
        integer_input(lambda: _screw_slide()[:1] + [_screw_case("q = (1, 2, 3), s_hat = x, h = 0", [1, 2, 3], [1, 0, 0], 0)],
                      judge_screw_to_axis, "q, s_hat and h"),
        lists_and_tuples(lambda: _screw_slide()[:1] + _screw_slide()[2:], judge_screw_to_axis),
        input_not_modified(lambda rng: _screw_random(rng, 20), ("q", "s_hat", "h")),
    ),
)


# =========================================================================== exp6


def _G(omega_hat_matrix: np.ndarray, theta: float, signs=(1, 1)) -> np.ndarray:
    """G(theta) = I theta + (1 - cos theta) [omega_hat] + (theta - sin theta) [omega_hat]^2, with the signs given."""
    K = omega_hat_matrix
    return np.eye(3) * theta + signs[0] * (1 - math.cos(theta)) * K + signs[1] * (theta - math.sin(theta)) * K @ K


def exp6_mistakes(S) -> list[tuple[np.ndarray, str]]:
    """The classic wrong e^([S] theta) of the se(3) matrix ``S``, each with its diagnosis."""
    S = np.asarray(S, dtype=float)
    W, u = S[:3, :3], S[:3, 3]
    theta = float(np.linalg.norm(_vee(W)))
    if theta == 0.0:
        return [(np.eye(4), "your result is I, but omega = 0 is a pure translation, not no motion: theta = ||v|| "
                            "and e^([S] theta) = [[I, v theta], [0, 1]], the last column of [S] theta itself")]
    K, v = W / theta, u / theta
    R = rb.exp3(W)
    G = _G(K, theta)
    no_rotation = ("your result is [[I, v theta], [0, 1]], the answer for omega = 0 (a pure translation), but this "
                   "[S] theta has omega theta != 0")
    if theta < 1e-2:
        no_rotation += (": a test such as theta < eps (or np.allclose) took its small rotation for none. Only "
                        "omega theta = 0 exactly is a pure translation; the formula is accurate for every theta > 0 "
                        "(notebook 6, Exercise 2 and section 7)")
    else:
        no_rotation += ": e^([S] theta) = [[e^([omega_hat] theta), G(theta) v], [0, 1]] turns it by theta = ||omega theta||"
    return [
        (rb.rp_to_trans(np.eye(3), u), no_rotation),
        (rb.rp_to_trans(R, _G(K, theta, (-1, 1)) @ v), f"{G_SIGN}: the term (1 - cos theta) [omega_hat] comes "
         "with a minus in yours; G(theta) = I theta + (1 - cos theta) [omega_hat] + (theta - sin theta) [omega_hat]^2"),
        (rb.rp_to_trans(R, _G(K, theta, (1, -1)) @ v), f"{G_SIGN}: the term (theta - sin theta) [omega_hat]^2 comes "
         "with a minus in yours; G(theta) = I theta + (1 - cos theta) [omega_hat] + (theta - sin theta) [omega_hat]^2"),
        (rb.rp_to_trans(R, _G(K, theta, (-1, -1)) @ v), f"{G_SIGN}: both rotation terms come with a minus in yours; "
         "G(theta) = I theta + (1 - cos theta) [omega_hat] + (theta - sin theta) [omega_hat]^2"),
        (rb.rp_to_trans(R, u), "your translation is v theta, the last column of [S] theta as it is: that is the "
                               "answer for omega = 0 only; with a rotation the translation is G(theta) v"),
        (rb.rp_to_trans(R, G @ u), "your translation is G(theta) (v theta): G(theta) multiplies v, so divide the "
                                   "last column of [S] theta by theta first (v = (v theta) / theta)"),
        (rb.rp_to_trans(R, _G(W, theta) @ v), "your G uses [omega_hat] theta where [omega_hat] belongs: divide the "
                                              "top-left block by theta first ([omega_hat] = [S] theta's block / theta)"),
        (rb.rp_to_trans(R.T, G @ v), "your rotation block is R^T, e^(-[omega_hat] theta): it is e^([omega_hat] "
                                     "theta), notebook 1's exp3 of the top-left block"),
        (rb.rp_to_trans(R, R @ u), "your translation is R v theta: it is G(theta) v, the integral of e^([omega_hat] t) v "
                                   "from 0 to theta, not the rotation at its end"),
    ]


def _nan_hint_exp6(S: np.ndarray) -> str:
    theta = float(np.linalg.norm(_vee(S[:3, :3])))
    if theta == 0.0 and not np.any(S[:3, 3]):
        return ("the result holds NaN: [S] theta = 0 here, so theta = 0 and dividing by it is 0/0. e^0 = I: "
                "no motion")
    if theta == 0.0:
        return ("the result holds NaN: omega = 0 here (a pure translation), so theta = ||omega|| = 0 and dividing "
                "by it is 0/0. With omega = 0, theta = ||v||, and e^([S] theta) = [[I, v theta], [0, 1]]")
    return "the result holds NaN or infinity: something divided by zero"


@citing("notebook 6, section 2")
def judge_exp6(case: Case, value, tol: float) -> Verdict:
    S = np.asarray(case.args[0], dtype=float)
    if type(value) is np.ndarray and value.dtype.kind == "f" and value.shape == (4, 4) and not np.isfinite(value).all():
        return Verdict(False, "the result holds NaN or infinity", _nan_hint_exp6(S))
    T, verdict = transform(value, tol)
    if T is None:
        return verdict
    return within_or_named(T, case.expected, tol, lambda: exp6_mistakes(S))


def _exp_case(label: str, S) -> Case:
    S = _arr(S)
    return Case(label, (S,), rb.exp6(S))


def _screw_theta(label: str, q, s_hat, h, theta) -> Case:
    return _exp_case(label, rb.vec_to_se3(rb.screw_to_axis(q, s_hat, h) * theta))


def _exp_slide() -> list[Case]:
    S_book = rb.screw_to_axis(_screw_slide()[1].args[0], [0, 0, 1], 0)
    return [
        _exp_case("the book's screw (3.3.3), [S] theta with S = (0, 0, 1, 3.37, -3.37, 0), theta = pi/6: "
                  "e^([S] theta) T_sb = T_sc, so e^([S] theta) = T_sc T_sb^-1",
                  rb.vec_to_se3(S_book * math.pi / 6)),
        _screw_theta("q = (3, 0, 0), s_hat = z, h = 2, theta = pi/2", [3, 0, 0], [0, 0, 1], 2, math.pi / 2),
        _exp_case("[S] theta = log6(T_bc) of 'Representing a Configuration'",
                  rb.log6(rb.rp_to_trans(SLIDE.R_bc, SLIDE.p_bc))),
    ]


def _exp_random(rng, n=RANDOM) -> list[Case]:
    cases = []
    for k in range(n):
        q = rng.standard_normal(3) * 2
        s_hat = sampling.random_unit_vectors(rng)
        h = float(rng.uniform(-2.0, 2.0))
        theta = float(rng.uniform(0.05, 3.0))
        cases.append(_screw_theta(f"random screw {k + 1}, theta = {theta:.3f}", q, s_hat, h, theta))
    return cases


def _exp_tiny() -> list[Case]:
    s_hat = np.array([2.0, 3.0, 6.0]) / 7
    return [_screw_theta(f"a screw turning by theta = {theta:g}", FIXED_P, s_hat, 0.5, theta) for theta in EXP_TINY_THETAS]


EXP_TINY_HINT = ("this hidden group asks for 10 digits: e^([S] theta) to 1e-10, for theta from 1e-3 down to 1e-9 -- "
                 "no threshold may take these [S] theta for pure translations (only omega theta = 0 exactly is one: "
                 "notebook 6, Exercise 2 and section 7)")


EXP_HINT = (SECTION_EXP + ": e^([S] theta) = [[e^([omega_hat] theta), G(theta) v], [0, 1]] with G(theta) = "
            "I theta + (1 - cos theta) [omega_hat] + (theta - sin theta) [omega_hat]^2; for omega = 0, "
            "[[I, v theta], [0, 1]]")


def _exp_integers() -> list[Case]:
    return [_exp_case("[S] theta = [V] of V = (0, 0, 0, 1, 2, 3)", rb.vec_to_se3([0, 0, 0, 1, 2, 3])),
            _exp_case("[S] theta = [V] of V = (0, 0, 2, 1, 0, 0)", rb.vec_to_se3([0, 0, 2, 1, 0, 0]))]


EXP6 = Spec(
    "exp6",
    "exp6(S)",
    SECTION_EXP,
    NOTEBOOK,
    (
        *slide_and_random(_exp_slide, _exp_random, judge_exp6, EXP_HINT, name=WORKED_EXAMPLES),
        Group("omega = 0 (a pure translation)",
              lambda rng: [_exp_case("[S] theta with S = (0, 0, 0, 0, 0, 1), theta = 2", rb.vec_to_se3([0, 0, 0, 0, 0, 2])),
                           _exp_case("[S] theta = [V] of V = (0, 0, 0, 1, -2, 0.5)", rb.vec_to_se3([0, 0, 0, 1, -2, 0.5]))],
              judge_exp6, "omega = 0 is a pure translation: theta = ||v||, e^([S] theta) = [[I, v theta], [0, 1]]"),
        Group("h = 0 (a pure rotation)",
              lambda rng: [_screw_theta("q = (1, 2, 0), s_hat = z, h = 0, theta = pi/2", [1, 2, 0], [0, 0, 1], 0, math.pi / 2),
                           _screw_theta("q = (0, -2, 0), s_hat = (1, 0, 1)/sqrt 2, h = 0, theta = 1", [0, -2, 0],
                                        np.array([1, 0, 1]) / math.sqrt(2), 0, 1.0)],
              judge_exp6, "a pure rotation about an axis through q: e^([S] theta) = [[R, (I - R) q], [0, 1]], which "
              "G(theta) v gives for v = -omega_hat x q"),
        Group("theta = pi",
              lambda rng: [_screw_theta(f"q = (1, 2, 3), s_hat = {name}, h = 0.5, theta = pi", [1, 2, 3], axis, 0.5, math.pi)
                           for name, axis in FIXED_AXES[:2]],
              judge_exp6, EXP_HINT),
        Group("theta > pi",
              lambda rng: [_screw_theta("q = (1, 0, 0), s_hat = z, h = 1, theta = 3 pi / 2", [1, 0, 0], [0, 0, 1], 1,
                                        1.5 * math.pi),
                           _screw_theta("q = (0, 1, 2), s_hat = (2, 3, 6)/7, h = -1, theta = 2 pi", [0, 1, 2],
                                        np.array([2, 3, 6]) / 7, -1, 2 * math.pi)],
              judge_exp6, "exp6 takes any theta: after a full turn (theta = 2 pi) the rotation is I and the translation "
              "is 2 pi h s_hat, one pitch along the axis"),
        Group("[S] theta = 0", lambda rng: [_exp_case("[S] theta = 0", np.zeros((4, 4)))], judge_exp6,
              "e^0 = I: [S] theta = 0 is no motion"),
        integer_input(_exp_integers, judge_exp6, "[S] theta"),
        lists_and_tuples(lambda: _exp_slide()[1:2] + _exp_integers()[:1], judge_exp6),
        input_not_modified(lambda rng: _exp_random(rng, 20), ("S",)),
        Group("tiny theta", lambda rng: _exp_tiny(), judge_exp6, EXP_TINY_HINT, kind="robustness", hidden=True),
    ),
)


# =========================================================================== log6


def _log_case(label: str, T, probe: bool = False) -> Case:
    T = _arr(T)
    L = rb.log6(T)
    w, u = _vee(L[:3, :3]), L[:3, 3]
    return Case(label, (T,), L, {"T": T, "w": w, "u": u, "theta": float(np.linalg.norm(w))}, probe=probe)


def _rot_p(axis, theta, p=FIXED_P) -> np.ndarray:
    return rb.rp_to_trans(rb.rodrigues(axis, theta), p)


def _log_slide() -> list[Case]:
    return [
        _log_case("T_sc T_sb^-1 of the book's screw in the plane (3.3.3): theta = pi/6",
                  BOOK_T_SC @ rb.trans_inv(BOOK_T_SB)),
        _log_case("T_bc (slide 'Representing a Configuration'): R_bc by 120 deg, p_bc = (0, -3, -1)",
                  rb.rp_to_trans(SLIDE.R_bc, SLIDE.p_bc)),
        _log_case("T_sb of the book's screw in the plane: Rot(z, 30 deg), p = (1, 2, 0)", BOOK_T_SB),
    ]


def _edge_of_range(theta: float) -> Case:
    name, axis = FIXED_AXES[0]
    where = f"pi - {math.pi - theta:g}" if theta > 1 else f"{theta:g}"
    return _log_case(f"T = (Rot({name}, {where}), (1, -2, 2)), where the random rotations end", _rot_p(axis, theta))


def _log_random(rng, n=RANDOM) -> list[Case]:
    rotations = _random_rotations(rng, n)
    points = rng.standard_normal((n, 3)) * 2
    cases = [_log_case(f"random T {k + 1}", rb.rp_to_trans(R, p)) for k, (R, p) in enumerate(zip(rotations, points))]
    return cases + [_edge_of_range(RANDOM_GAP), _edge_of_range(math.pi - RANDOM_GAP)]


def _log_pi_xyz(rng) -> list[Case]:
    return [_log_case(f"T = (Rot({name}, pi), (1, -2, 2))", rb.rp_to_trans(_pi_rotation(axis), FIXED_P))
            for name, axis in (("x", E_X), ("y", E_Y), ("z", E_Z))]


def _pi_probe() -> Case:
    name, axis = PROBE_AXIS
    return _log_case(f"T = (Rot({name}, pi), (1, -2, 2))", rb.rp_to_trans(_pi_rotation(axis), FIXED_P), probe=True)


def _log_pi_other(rng) -> list[Case]:
    slide = [_log_case("T_sb (slide 'Representing a Configuration'): R_sb = Rot((1, 0, 1)/sqrt 2, pi)",
                       rb.rp_to_trans(SLIDE.R_sb, SLIDE.p_sb)),
             _log_case("T_sc (slide 'Representing a Configuration'): R_sc = Rot((0, 1, 1)/sqrt 2, pi)",
                       rb.rp_to_trans(SLIDE.R_sc, SLIDE.p_sc))]
    rounding = [_log_case(f"T = (Rot({name}, pi), (1, -2, 2)), computed tr R = {float(np.trace(_pi_rotation(a)))!r}",
                          rb.rp_to_trans(_pi_rotation(a), FIXED_P)) for name, a in ROUNDING_PI_AXES]
    return slide + rounding + [_pi_probe()]


def _log_ladder(angles, from_pi: bool) -> list[Case]:
    cases = []
    for k, angle in enumerate(angles):
        name, axis = FIXED_AXES[k % len(FIXED_AXES)]
        theta = math.pi - angle if from_pi else angle
        label = f"T = (Rot({name}, {'pi - ' if from_pi else ''}{angle:g}), (1, -2, 2))"
        cases.append(_log_case(label, _rot_p(axis, theta)))
    return cases


def _log_translations(rng) -> list[Case]:
    return [_log_case("T = Trans((1, -2, 2))", rb.Trans(FIXED_P)), _log_case("T = Trans((0, 0, 3))", rb.Trans([0, 0, 3]))]


def log6_mistakes(T, W, small: bool = False) -> list[tuple[np.ndarray, str]]:
    """The classic wrong [S] theta of ``T`` whose rotation block is the (right) ``W``, each with its diagnosis.

    The candidates are built on the student's own ``W``, so at theta = pi either sign of omega_hat
    has its own wrong translations.
    """
    p = np.asarray(T, dtype=float)[:3, 3]
    w = _vee(W)
    theta = float(np.linalg.norm(w))
    if theta == 0.0:
        return []
    K = W / theta
    k = (theta / 2) / math.tan(theta / 2)

    def G_inv_theta(half=1, last=1):  # theta G^-1(theta) = I - [w]/2 + (1 - (theta/2) cot(theta/2)) [omega_hat]^2
        return np.eye(3) - half * W / 2 + last * (1 - k) * K @ K

    threshold = (" If a test like theta < eps chose the pure-translation branch for this small angle: no threshold "
                 "is needed, the formula goes to p by itself as theta -> 0 (notebook 6, section 7)") if small else ""
    return [
        (_se3(w, p), "your v theta is p, the answer for R = I (a pure translation): for a rotation, v theta = "
                     "G^-1(theta) p theta = (I - [omega_hat] theta / 2 + (1 - (theta/2) cot(theta/2)) [omega_hat]^2) p."
                     + threshold),
        (_se3(w, G_inv_theta(-1, 1) @ p), "the sign of the [omega_hat] / 2 term: G^-1(theta) = I / theta - "
                                          "[omega_hat] / 2 + (1 / theta - cot(theta / 2) / 2) [omega_hat]^2"),
        (_se3(w, G_inv_theta(1, -1) @ p), "the sign of the [omega_hat]^2 term: G^-1(theta) = I / theta - "
                                          "[omega_hat] / 2 + (1 / theta - cot(theta / 2) / 2) [omega_hat]^2"),
        (_se3(w, G_inv_theta() @ p / theta), "your last column is v = G^-1(theta) p, not v theta: [S] theta holds "
                                             "v theta (multiply by theta)"),
        (_se3(w, _G(K, theta) @ p / theta), "you used G(theta) where G^-1(theta) belongs: p = G(theta) v, so "
                                            "v = G^-1(theta) p"),
    ]


def _rotation_hint(case: Case, W: np.ndarray, tol: float, reveal: bool) -> str:
    """A result whose rotation block is wrong: what it is, in terms of the log3 log6 uses."""
    R, theta_true = case.truth["T"][:3, :3], case.truth["theta"]
    w = _vee(W)
    theta = float(np.linalg.norm(w))
    if theta == 0.0 and theta_true > 0:
        if abs(theta_true - math.pi) < 1e-9:
            return (f"your rotation block is 0, the log of R = I, but this R is a rotation by pi: {YOUR_LOG3} "
                    "returns 0 at theta = pi, where R - R^T = 0 (notebook 2, section 4: the formula whose r_kk is "
                    "largest)")
        return ("your result is a pure translation (omega = 0), but this R is a rotation by "
                + (f"{theta_true:g}" if reveal else "a small angle") + f": {YOUR_LOG3}, or a test in log6 such as "
                "theta < eps or np.allclose(R, I), took it for R = I. Only R = I exactly is a pure translation, and "
                "log6 needs no branch for it (notebook 6, section 7)")
    if theta > 0 and distance(rb.exp3(W), R.T) <= max(tol, 1e-9) and distance(R, R.T) > 2 * tol:
        return f"your rotation block is log3(R^T) = -log3(R): look at {YOUR_LOG3} (notebook 2, section 3)"
    if abs(theta - math.pi) < 1e-9 and abs(theta_true - math.pi) > 1e-8:
        return ("your rotation block has theta = pi, but this R is a rotation by "
                + (f"pi - {math.pi - theta_true:.0e}" if reveal else "an angle just below pi") + f": {YOUR_LOG3} "
                "snapped it to pi. A tolerance eps on cos(theta) (or np.isclose(tr R, -1)) snaps every theta within "
                "sqrt(2 eps) of pi; keep the theta of atan2 (notebook 2, section 8)")
    return (f"your rotation block [omega_hat] theta is not log3(R) (exp3 of it is not R). It should be what "
            f"{YOUR_LOG3} returns for R: see whether that log3 passes its check")


@citing("notebook 6, section 4")
def judge_log6(case: Case, value, tol: float, reveal: bool = True) -> Verdict:
    T = case.truth["T"]
    if type(value) is np.ndarray and value.dtype.kind == "f" and value.shape == (4, 4) and not np.isfinite(value).all():
        if case.truth["theta"] == 0.0:
            return Verdict(False, "the result holds NaN or infinity",
                           "the result holds NaN: R = I here, so theta = 0 and 1/theta - cot(theta/2)/2 is inf - inf "
                           "(or 0/0 in G^-1(theta) p). R = I is a pure translation: [S] theta = [[0, p], [0, 0]]. "
                           "Computed as 1 - (theta/2) cot(theta/2) = theta^2/12 + ..., from its series near 0, the "
                           "formula needs no branch at all (notebook 6, section 7)")
        return Verdict(False, "the result holds NaN or infinity",
                       f"the result holds NaN or infinity: something divided by zero (is it {YOUR_LOG3}?)")
    S, verdict = se3_matrix(value)
    if S is None:
        if type(value) is np.ndarray and value.shape == (4, 4) and value.dtype.kind == "f" \
                and np.array_equal(value[3], [0, 0, 0, 1]):
            return Verdict(False, verdict.reason, "log6 returns [S] theta in se(3), bottom row [0, 0, 0, 0] (not a "
                           "transformation)")
        return verdict
    W = S[:3, :3]
    if distance(W, -W.T) > tol:
        return Verdict(False, "the top-left block is not skew-symmetric",
                       "the top-left block of [S] theta is [omega_hat] theta = log3(R), a skew-symmetric matrix")
    w = _vee(W)
    angle = float(np.linalg.norm(w))
    if angle > math.pi + tol:
        return Verdict(False, f"the rotation angle ||omega theta|| = {angle:.10g} is above pi" if reveal else
                       "the rotation angle is above pi",
                       "log6 keeps theta in [0, pi], as log3 does: Rot(omega_hat, theta) = Rot(-omega_hat, 2 pi - theta)")
    verdict = within(rb.exp3(W), T[:3, :3], tol, "exp3 of the top-left block", "R")
    if not verdict.ok:
        return Verdict(False, verdict.reason, _rotation_hint(case, W, tol, reveal))
    verdict = within(rb.exp6(S), T, tol, "exp6 of the result", "T")
    if verdict.ok:
        return PASS
    return Verdict(False, verdict.reason, name_the_mistake(S, _se3(w, _true_u(T, W)),
                                                           log6_mistakes(T, W, case.truth["theta"] < 0.1), tol))


def _true_u(T, W) -> np.ndarray:
    """v theta for the rotation block ``W`` (either sign at pi): the last column of log6 with that W."""
    p = np.asarray(T, dtype=float)[:3, 3]
    w = _vee(W)
    theta = float(np.linalg.norm(w))
    if theta == 0.0:
        return p
    K = W / theta
    k = (theta / 2) / math.tan(theta / 2)
    return (np.eye(3) - W / 2 + (1 - k) * K @ K) @ p


@citing("notebook 6, section 4")
def judge_log6_exact(case: Case, value, tol: float) -> Verdict:
    """Robustness (hidden): omega theta and v theta each to a relative ``tol`` of the exact logarithm."""
    verdict = judge_log6(case, value, 1e-6, reveal=False)
    if not verdict.ok:
        return verdict
    S = np.asarray(value, dtype=float)
    w, u = _vee(S[:3, :3]), S[:3, 3]
    rotation = within_relative(w, case.truth["w"], tol, "omega theta")
    if not rotation.ok:
        if not np.any(w):
            return Verdict(False, rotation.reason, _rotation_hint(case, S[:3, :3], 1e-6, reveal=False))
        where = "near pi" if case.truth["theta"] > 1 else "for small angles"
        return Verdict(False, rotation.reason,
                       f"your rotation block [omega_hat] theta is off by more than the group's relative {tol:g}: it "
                       f"is {YOUR_LOG3}'s, and that log3 loses digits {where} (acos does; atan2 and, near pi, the "
                       "symmetric part keep them: notebook 2, section 8)")
    translation = within_relative(u, case.truth["u"], tol, "v theta")
    if translation.ok:
        return PASS
    hint = name_the_mistake(S, _se3(w, _true_u(case.truth["T"], S[:3, :3])),
                            log6_mistakes(case.truth["T"], S[:3, :3], case.truth["theta"] < 0.1),
                            1e-12 * (1 + float(np.linalg.norm(u))))
    return Verdict(False, translation.reason, hint or (
        f"your v theta is off by more than the group's relative {tol:g}, though your rotation block is accurate: "
        "compute the coefficients with care near pi, where cot(theta/2) -> 0"))


def _diagnose_log6_pi(judged, tol: float) -> str:
    """theta = pi about other axes: the probe (tr R = -1 exactly) says whether the log3 used has a working pi branch."""
    failing = next((j for j in judged if not j.case.probe and not j.verdict.ok), None)
    probe = next((j for j in judged if j.case.probe), None)
    if failing is None or probe is None or not probe.verdict.ok:
        return ""
    R = failing.case.truth["T"][:3, :3]
    trace = float(np.trace(R))
    if trace != -1.0 and failing.outcome.status == "returned":
        return (f"{YOUR_LOG3} has a theta = pi branch that works: it gives the right log for Rot({PROBE_AXIS[0]}, pi), "
                f"whose tr R is exactly -1. But it is not taken here: computed, this R has tr R = {trace!r}, not "
                "exactly -1 (rounding), so an exact test (tr R == -1, or (tr R - 1)/2 <= -1) misses it: compare with "
                "a small tolerance (notebook 2, Exercise 1)")
    return ""


LOG_HINT = (SECTION_LOG + ": [S] theta = [[ [omega_hat] theta, v theta ], [0, 0]] with [omega_hat] theta = log3(R) "
            "and v theta = (I - [omega_hat] theta / 2 + (1 - (theta/2) cot(theta/2)) [omega_hat]^2) p; R = I gives "
            "[[0, p], [0, 0]]")
LOG_PI_HINT = ("tr R = -1 here (up to rounding): theta = pi, where log3 needs its theta = pi formulas (notebook 2, "
               "section 4); either sign of omega_hat is right, and v theta follows the sign log3 chose")
LOG_TINY_HINT = ("this hidden group asks for full precision only: omega theta and v theta each to a relative 1e-10, for "
                 "theta from 1e-3 down to 1e-12 -- no threshold may take these T for pure translations, and the log3 "
                 "used must keep theta's digits (notebook 2, section 8; notebook 6, section 7)")
LOG_BELOW_PI_HINT = ("this hidden group asks for full precision only: omega theta and v theta each to a relative "
                     "1e-10, for theta from pi - 1e-4 to pi - 1e-12 (notebook 2, section 8: the log3 used must keep "
                     "its digits near pi)")
LOG_NEAR_PI_HINT = ("these rotations are by pi - 1e-2 ... pi - 1e-3, not by pi: the result must be accurate to 1e-6, "
                    "so the log3 used must not take them for rotations by pi (a tolerance eps on cos(theta) snaps "
                    "theta within sqrt(2 eps) of pi)")


def _log_integers() -> list[Case]:
    return [_log_case("T_bc", rb.rp_to_trans(SLIDE.R_bc, SLIDE.p_bc)), _log_case("T = Trans((1, -2, 2))", rb.Trans(FIXED_P)),
            _log_case("T = (Rot(z, pi/2), (1, -2, 2)), as integers",
                      rb.rp_to_trans(np.round(rb.rodrigues([0, 0, 1], math.pi / 2), 12) + 0.0, FIXED_P))]


LOG6 = Spec(
    "log6",
    "log6(T)",
    SECTION_LOG,
    NOTEBOOK,
    (
        *slide_and_random(_log_slide, _log_random, judge_log6, LOG_HINT, name=WORKED_EXAMPLES),
        Group("R = I (a pure translation)", _log_translations, judge_log6,
              "R = I: theta = 0 and the motion is a pure translation, [S] theta = [[0, p], [0, 0]]"),
        Group("T = I", lambda rng: [_log_case("T = I", np.eye(4))], judge_log6, "log6(I) = 0, no motion"),
        Group("theta = pi about x, y, z", _log_pi_xyz, judge_log6, LOG_PI_HINT),
        Group("theta = pi about other axes", _log_pi_other, judge_log6, LOG_PI_HINT, diagnose=_diagnose_log6_pi),
        Group("theta near pi", lambda rng: _log_ladder(NEAR_PI_GAPS, from_pi=True), judge_log6, LOG_NEAR_PI_HINT),
        integer_input(_log_integers, judge_log6, "T"),
        lists_and_tuples(lambda: _log_slide()[:2], judge_log6),
        input_not_modified(lambda rng: _log_random(rng, 20), ("T",)),
        Group("tiny theta", lambda rng: _log_ladder(TINY_THETAS, from_pi=False), judge_log6_exact, LOG_TINY_HINT,
              kind="robustness", hidden=True),
        Group("theta just below pi", lambda rng: _log_ladder(BELOW_PI_GAPS, from_pi=True), judge_log6_exact,
              LOG_BELOW_PI_HINT, kind="robustness", hidden=True),
    ),
)


# =========================================================================== the worked values


def judge_value(case: Case, value, tol: float) -> Verdict:
    """A named value of the notebook: a float array of the expected shape, within tol, its mistakes named."""
    name, expected = case.args[0], np.asarray(case.expected)
    if value is None:
        return Verdict(False, f"{name} is still None", "this is still the stub: compute the value in the exercise "
                       "cell, in place of `raise NotImplementedError()`")
    if expected.shape == (4, 4):
        result, verdict = transform(value, tol, name)
    else:
        result, verdict = float_array(value, expected.shape, name)
        if result is None and type(value) is np.ndarray and value.shape == (4, 4):
            return Verdict(False, verdict.reason, f"{name} is the 6-vector S theta = (omega theta, v theta): "
                           "se3_to_vec of the 4x4 [S] theta (the helper twist_vector)")
    if result is None:
        return verdict
    verdict = within(result, expected, tol, name, "the expected value")
    if verdict.ok:
        return PASS
    hint = name_the_mistake(result, expected, case.truth.get("mistakes", ()), tol)
    if not hint and expected.shape == (4, 4) and abs(float(np.linalg.det(result[:3, :3])) + 1) < 1e-6:
        hint = (f"the rotation block of {name} has determinant -1: a reflection, not a rotation. Its columns must be "
                "a right-handed frame, z = x cross y")
    if not hint and expected.shape == (4, 4) and distance(result[:3, :3], expected[:3, :3]) <= tol:
        hint = (f"the rotation block of {name} is right, its position (the last column) is not"
                + case.truth.get("position", ""))
    return Verdict(False, verdict.reason, hint)


def value_group(variable: str, expected, label: str, hint: str, mistakes=(), built_from=None,
                position: str = "") -> Group:
    """One named value; ``mistakes`` = (a wrong value, its diagnosis) pairs.

    ``built_from = (other, rule, right_other, what)``: the value is made from the notebook's variable
    ``other`` by ``rule(other)``.  ``other`` is read as a probe, and when the student's value is
    ``rule`` of the student's own (wrong) ``other``, the diagnosis says that the step is right and
    the mistake is in ``other``.
    """
    truth = {"mistakes": tuple((np.asarray(wrong, dtype=float), why) for wrong, why in mistakes), "position": position}

    def make(rng):
        cases = [Case(label, (variable,), np.asarray(expected, dtype=float), truth)]
        if built_from is not None:
            other, _, right_other, _ = built_from
            cases.append(Case(f"{other} (read for the diagnosis)", (other,), np.asarray(right_other, dtype=float),
                              {"mistakes": ()}, probe=True))
        return cases

    diagnose = None
    if built_from is not None:
        other, rule, _, what = built_from

        def diagnose(judged, tol: float) -> str:
            mine = next((j for j in judged if not j.case.probe), None)
            probe = next((j for j in judged if j.case.probe), None)
            if mine is None or mine.verdict.ok or probe is None or probe.verdict.ok:
                return ""  # the other value is right: the mistake is in this one, and its judge says what
            if mine.outcome.status != "returned" or probe.outcome.status != "returned":
                return ""
            try:
                built = rule(np.asarray(probe.outcome.value, dtype=float))
                same = distance(mine.outcome.value, built) <= tol
            except (TypeError, ValueError, np.linalg.LinAlgError):
                return ""
            if not same:
                return ""
            built_hint = (f"your {variable} is {what} with your own {other}, and that step is right: what is wrong "
                          f"is {other} (its row of the table says how)")
            if mine.verdict.hint:  # the value is a mistake of its own too: name both, the value cannot tell them apart
                return f"on this input your result fits more than one mistake: {mine.verdict.hint}; or {built_hint}"
            return built_hint

    return Group(variable, make, judge_value, hint, kind="slide", diagnose=diagnose)


def _vec(T) -> np.ndarray:
    return rb.se3_to_vec(rb.log6(T))


def _screw_bc() -> Spec:
    T_sb, T_sc = rb.rp_to_trans(SLIDE.R_sb, SLIDE.p_sb), rb.rp_to_trans(SLIDE.R_sc, SLIDE.p_sc)
    inv = rb.trans_inv
    S_b, S_s = _vec(inv(T_sb) @ T_sc), _vec(T_sc @ inv(T_sb))
    logs_subtracted = _vec(T_sc) - _vec(T_sb)
    halfway = T_sb @ rb.exp6(rb.vec_to_se3(S_b / 2))
    R_sb, R_sc = SLIDE.R_sb, SLIDE.R_sc
    separate = rb.rp_to_trans(R_sb @ rb.exp3(rb.log3(R_sb.T @ R_sc) / 2), (SLIDE.p_sb + SLIDE.p_sc) / 2)
    body = ("in the body frame the screw acts on the right: T_sc = T_sb e^([S_b] theta), so [S_b] theta = "
            "log6(T_sb^-1 T_sc)")
    space = ("in the fixed frame the screw acts on the left: T_sc = e^([S_s] theta) T_sb, so [S_s] theta = "
             "log6(T_sc T_sb^-1)")
    return Spec(
        "screw_bc",
        "S_theta_b, S_theta_s, T_half",
        "Lynch & Park 3.3.3 (the screw motion from {b} to {c}); 3.3.2 (S_s = Ad_(T_sb) S_b)",
        NOTEBOOK,
        (
            value_group("S_theta_b", S_b, "S_b theta = se3_to_vec(log6(T_sb^-1 T_sc))", body, [
                (S_s, "this is S_s theta, the screw in the fixed frame, log6(T_sc T_sb^-1): " + body),
                (-S_b, "this takes {c} to {b}: log6(T_sc^-1 T_sb) = -[S_b] theta; " + body),
                (rb.adjoint(T_sb) @ S_s, "this is Ad_(T_sb) S_s theta: from the fixed to the body frame it is "
                                         "Ad_(T_sb^-1) = Ad_(T_bs), S_b = Ad_(T_bs) S_s"),
                (logs_subtracted, "this is log6(T_sc) - log6(T_sb): logarithms of matrices do not subtract like "
                                  "numbers (T_sb and T_sc do not commute); " + body)]),
            value_group("S_theta_s", S_s, "S_s theta = se3_to_vec(log6(T_sc T_sb^-1)) = Ad_(T_sb) S_b theta", space, built_from=(
                "S_theta_b", lambda mine: rb.adjoint(T_sb) @ mine, S_b, "Ad_(T_sb) S_b theta"), mistakes=[
                (S_b, "this is S_b theta, the screw in the body frame, log6(T_sb^-1 T_sc): " + space),
                (-S_s, "this takes {c} to {b}: log6(T_sb T_sc^-1) = -[S_s] theta; " + space),
                (rb.adjoint(inv(T_sb)) @ S_b, "this is Ad_(T_sb^-1) S_b theta: from the body to the fixed frame it is "
                                              "Ad_(T_sb), S_s = Ad_(T_sb) S_b"),
                (logs_subtracted, "this is log6(T_sc) - log6(T_sb): logarithms of matrices do not subtract like "
                                  "numbers; " + space)]),
            value_group("T_half", halfway, "T_half = T_sb e^([S_b] theta / 2), halfway along the screw",
                        "halfway along the screw: T_half = T_sb e^([S_b] theta / 2) = e^([S_s] theta / 2) T_sb",
                        built_from=("S_theta_b", lambda mine: T_sb @ rb.exp6(rb.vec_to_se3(mine / 2)), S_b,
                                    "T_sb e^([S_b] theta / 2)"),
                        position=(": the translation of e^([S_b] theta / 2) is G(theta / 2) v theta / 2, so look at "
                                  "the exp6 you used (does it pass its check?)"), mistakes=[
                            (separate, "this is the separate interpolation of p and R (p halfway on the straight line, "
                                       "R halfway by log3): the screw's halfway pose has the same R but its p is on "
                                       "the screw's helix, T_half = T_sb e^([S_b] theta / 2)"),
                            (rb.exp6(rb.vec_to_se3(S_b / 2)) @ T_sb, "this is e^([S_b] theta / 2) T_sb: the body-frame "
                             "screw acts from the right, T_half = T_sb e^([S_b] theta / 2)"),
                            (T_sb @ rb.exp6(rb.vec_to_se3(S_s / 2)), "this is T_sb e^([S_s] theta / 2): the "
                             "fixed-frame screw acts from the left, e^([S_s] theta / 2) T_sb (or use S_b on the right)"),
                            (rb.exp6(rb.vec_to_se3(S_b / 2)), "this is e^([S_b] theta / 2) alone, the displacement: "
                             "the pose is T_sb times it, T_half = T_sb e^([S_b] theta / 2)")]),
        ),
        kind="values",
    )


SCREW_BC = _screw_bc()


#: The grasp exercise's object pose in the world, X_WO: turned 60 deg about z_W after 30 deg about x, at (0.5, 0.25, 0.1).
R_WO = rb.rodrigues([0, 0, 1], math.pi / 3) @ rb.rodrigues([1, 0, 0], math.pi / 6)
P_WO = np.array([0.5, 0.25, 0.1])
#: The grasp in the object's frame: approach y_G = -z_O, fingers closing along x_G = x_O, 0.12 above the origin.
R_OG = np.column_stack([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])
P_OG = np.array([0.0, 0.0, 0.12])


def _pose(R, p) -> np.ndarray:
    """[[R, p], [0, 1]] for any 3x3 R (rb.rp_to_trans refuses a matrix that is not a rotation)."""
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


def _grasp_pose() -> Spec:
    X_WO, X_OG = rb.rp_to_trans(R_WO, P_WO), rb.rp_to_trans(R_OG, P_OG)
    X_WG = X_WO @ X_OG
    left_handed = np.column_stack([R_OG[:, 0], R_OG[:, 1], -R_OG[:, 2]])
    compose = "X_WG = X_WO X_OG: the subscripts chain, W to O, then O to G"
    return Spec(
        "grasp_pose",
        "X_OG, X_WG",
        "Lynch & Park 3.3.1 (T_ab T_bc = T_ac); MIT 6.4210's rigid-transforms exercise",
        NOTEBOOK,
        (
            value_group("X_OG", X_OG, "X_OG: the gripper in the object's frame",
                        "the columns of R_OG are x_G, y_G, z_G in the object's frame: x_G = x_O, y_G = -z_O, "
                        "z_G = x_G x y_G; p_OG = (0, 0, 0.12)", [
                            (rb.rp_to_trans(R_OG.T, P_OG), "your rotation block is R_OG^T: you wrote x_G, y_G, z_G as "
                             "its rows; they are its columns (R_OG = [x_G y_G z_G])"),
                            (_pose(left_handed, P_OG), "your z_G is y_G x x_G = -(x_G x y_G): the frame is "
                             "left-handed (det R_OG = -1); z_G = x_G x y_G"),
                            (rb.rp_to_trans(R_OG, -P_OG), "your p_OG points down, into the object: the gripper's origin "
                             "is 0.12 above the object's origin, along +z_O")]),
            value_group("X_WG", X_WG, "X_WG = X_WO X_OG", compose, built_from=(
                "X_OG", lambda mine: X_WO @ mine, X_OG, "X_WO X_OG"), mistakes=[
                (X_OG @ X_WO, "this is X_OG X_WO, the factors in the wrong order: " + compose),
                (rb.rp_to_trans(R_WO @ R_OG, P_WO + P_OG), "your position is p_WO + p_OG: p_OG is in the object's "
                 "axes, so it must be rotated into the world's first, p_WG = p_WO + R_WO p_OG"),
                (rb.trans_inv(X_WO) @ X_OG, "this is X_WO^-1 X_OG: " + compose),
                (X_WO @ rb.trans_inv(X_OG), "this is X_WO X_OG^-1 = X_WO X_GO: " + compose)]),
        ),
        kind="values",
    )


GRASP_POSE = _grasp_pose()

SPECS = (SCREW_TO_AXIS, EXP6, LOG6, SCREW_BC, GRASP_POSE)
