"""Cases for velocities (notebook 05): vec_to_se3, se3_to_vec, adjoint and twist_in_space.

Lynch & Park, Sections 3.2.2 and 3.3.2.  A twist is ``V = (omega, v)``,
angular part first, its matrix ``[V] = [[ [omega], v ], [0, 0]]`` is in
se(3) (bottom row zero), and ``Ad_T = [[R, 0], [[p] R, R]]`` changes the
frame of a twist: ``V_s = Ad_(T_sb) V_b``.

**Hints are diagnoses**: every judge computes, from the case, the values the
classic mistakes give -- ``(v, omega)`` read or written in the wrong order,
``R [p]`` for ``[p] R``, ``R^T`` for ``R``, ``Ad_(T^-1)`` for ``Ad_T``, the
``p x`` term left out -- and names the one the returned value equals
(:func:`autograder.judging.name_the_mistake`: never a mistake whose value is
also the right answer on this case, both named when two fit).

**No seed decides a grade**: a random twist or transform tells every one of
these mistakes apart (they differ by a generic amount), and each group of
fixed cases (the book's numbers, pure rotations, pure translations) catches
them too, except where the mistake *is* right on its cases (``R [p] = [p] R``
when ``R = I``): there it costs nothing, on every seed.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import partial

import numpy as np

import rigidbody as rb
from rigidbody import sampling
from rigidbody.examples import SLIDE

from ..judging import citing, float_array, is_the_mistake, within_or_named
from ..model import PASS, Case, Group, Spec, Verdict
from ._common import WORKED_EXAMPLES, input_not_modified, integer_input, lists_and_tuples, slide_and_random

RANDOM = 200
NOTEBOOK = "05_velocities_and_twists"
SECTION_TWISTS = "Lynch & Park 3.3.2 'Twists'"
SECTION_ADJOINT = "Lynch & Park 3.3.2, Definition 3.20 (the adjoint)"

#: The phrase every "(v, omega) in the wrong order" diagnosis holds.
ORDER = "Lynch & Park's twist is V = (omega, v), the angular part first"


def _arr(value) -> np.ndarray:
    return np.array(value, dtype=float)


def swap(V) -> np.ndarray:
    """``(v, omega)`` of ``(omega, v)`` (and back): the two halves of a 6-vector exchanged."""
    V = np.asarray(V, dtype=float)
    return np.concatenate([V[3:], V[:3]])


def se3_matrix(value, what: str = "the result") -> tuple[np.ndarray | None, Verdict]:
    """A 4x4 float array whose bottom row is exactly [0, 0, 0, 0] (an element of se(3))."""
    S, verdict = float_array(value, (4, 4), what)
    if S is None:
        return None, verdict
    if not np.array_equal(S[3], np.zeros(4)):
        hint = ("[V] is in se(3), not SE(3): its bottom row is [0, 0, 0, 0] (a velocity, not a pose: "
                "T^-1 T-dot has the derivative of the constant row [0, 0, 0, 1], which is 0)")
        if S[3, 3] != 1.0 or np.any(S[3, :3] != 0):
            hint = "the bottom row of [V] is exactly [0, 0, 0, 0]: [V] = [[ [omega], v ], [0, 0]]"
        return None, Verdict(False, f"the bottom row of {what} should be exactly [0, 0, 0, 0], got {S[3].tolist()}",
                             hint)
    return S, PASS


def _random_twists(rng: np.random.Generator, n: int) -> np.ndarray:
    """Twists whose two halves are of the same size (standard normals): every mistake shows."""
    return rng.standard_normal((n, 6)) * 1.5


def _random_transforms(rng: np.random.Generator, n: int) -> np.ndarray:
    return sampling.random_transforms(rng, n, scale=2.0)


def _T_sb() -> np.ndarray:
    return rb.rp_to_trans(SLIDE.R_sb, SLIDE.p_sb)


def _T_bc() -> np.ndarray:
    return rb.rp_to_trans(SLIDE.R_bc, SLIDE.p_bc)


#: Lynch & Park's example of Section 3.3.2 (a car turning about a point): T_sb and the two twists.
CAR_T_SB = np.array([[-1.0, 0, 0, 4], [0, 1, 0, 0.4], [0, 0, -1, 0], [0, 0, 0, 1]])
CAR_V_S = np.array([0.0, 0, 2, -2, -4, 0])
CAR_V_B = np.array([0.0, 0, -2, 2.8, 4, 0])
#: The twists of the worked examples of vec_to_se3 and se3_to_vec: (the label of V, the label of [V], V).
SLIDE_TWISTS = (
    ("V = (1, 2, 3, 4, 5, 6)", "[V] of V = (1, 2, 3, 4, 5, 6)", [1, 2, 3, 4, 5, 6]),
    ("V_s of the car (Lynch & Park 3.3.2): (0, 0, 2, -2, -4, 0)", "[V_s] of the car (Lynch & Park 3.3.2)", CAR_V_S),
    ("V_b of the car: (0, 0, -2, 2.8, 4, 0)", "[V_b] of the car", CAR_V_B),
)


def _V_case(label: str, V) -> Case:
    """vec_to_se3's case of the twist ``V``: V in, [V] out."""
    V = _arr(V)
    return Case(label, (V,), rb.vec_to_se3(V))


def _S_case(label: str, V) -> Case:
    """se3_to_vec's case of the twist ``V``: [V] in, V out."""
    V = _arr(V)
    return Case(label, (rb.vec_to_se3(V),), V)


def _slide_twist_cases(case_of: Callable[[str, np.ndarray], Case], bracketed: bool) -> list[Case]:
    """A case of each of :data:`SLIDE_TWISTS`, labelled by V (by [V] when ``bracketed``)."""
    return [case_of(label_S if bracketed else label_V, V) for label_V, label_S, V in SLIDE_TWISTS]


def _random_twist_cases(case_of: Callable[[str, np.ndarray], Case], label: str, rng: np.random.Generator,
                        n: int = RANDOM) -> list[Case]:
    """A case of each of ``n`` random twists, labelled ``label`` with its number."""
    return [case_of(f"{label} {k + 1}", V) for k, V in enumerate(_random_twists(rng, n))]


#: The two functions' cases are the same twists, one way and the other.
_vec_slide = partial(_slide_twist_cases, _V_case, bracketed=False)
_se3_slide = partial(_slide_twist_cases, _S_case, bracketed=True)
_vec_random = partial(_random_twist_cases, _V_case, "random twist")
_se3_random = partial(_random_twist_cases, _S_case, "[V] of random twist")


# =========================================================================== vec_to_se3


def vec_to_se3_mistakes(V) -> list[tuple[np.ndarray, str]]:
    """The classic wrong [V] of the twist ``V``, each with its diagnosis."""
    V = np.asarray(V, dtype=float)
    transposed = rb.vec_to_se3(V)
    transposed[:3, :3] = transposed[:3, :3].T
    return [
        (rb.vec_to_se3(swap(V)), f"you read V as (v, omega): [omega] was built from V[3:] and V[:3] went into the "
                                 f"last column. {ORDER}: [omega] from V[:3], v = V[3:] in the last column"),
        (transposed, "your top-left block is [omega]^T = -[omega]: [omega] = [[0, -w3, w2], [w3, 0, -w1], "
                     "[-w2, w1, 0]] (notebook 1's skew)"),
    ]


@citing("notebook 5, section 4")
def judge_vec_to_se3(case: Case, value, tol: float) -> Verdict:
    expected = case.expected
    if type(value) is np.ndarray and value.shape == (4, 4) and value.dtype.kind == "f" and np.any(value[3] != 0) \
            and is_the_mistake(value, expected.T, expected, tol):
        return Verdict(False, "the result is not in se(3)", "this is [V]^T: v went into the bottom row; [V] = "
                       "[[ [omega], v ], [0, 0]], v in the last column and the bottom row [0, 0, 0, 0]")
    S, verdict = se3_matrix(value)
    if S is None:
        return verdict
    return within_or_named(S, expected, tol, lambda: vec_to_se3_mistakes(case.args[0]))


VEC_HINT = (SECTION_TWISTS + ": [V] = [[ [omega], v ], [0, 0]] for V = (omega, v): [omega] (notebook 1's skew) "
            "in the top-left block, v in the last column, the bottom row zero")

VEC_TO_SE3 = Spec(
    "vec_to_se3",
    "vec_to_se3(V)",
    SECTION_TWISTS,
    NOTEBOOK,
    (
        *slide_and_random(_vec_slide, _vec_random, judge_vec_to_se3, VEC_HINT, name=WORKED_EXAMPLES),
        Group("omega = 0 (a pure translation)",
              lambda rng: [_V_case("V = (0, 0, 0, 1, 2, 3)", [0, 0, 0, 1, 2, 3]),
                           _V_case("V = (0, 0, 0, 0, 0, 1)", [0, 0, 0, 0, 0, 1])],
              judge_vec_to_se3, "omega = 0: [V] = [[0, v], [0, 0]], the zero block and v in the last column"),
        Group("v = 0 (a pure rotation)",
              lambda rng: [_V_case("V = (1, 2, 3, 0, 0, 0)", [1, 2, 3, 0, 0, 0]),
                           _V_case("V = (0, 0, 1, 0, 0, 0)", [0, 0, 1, 0, 0, 0])],
              judge_vec_to_se3, "v = 0: [V] = [[ [omega], 0 ], [0, 0]], only the top-left block is not zero"),
        integer_input(lambda: _vec_slide()[:1] + [_V_case("V = (0, 0, 2, -2, -4, 0)", CAR_V_S)], judge_vec_to_se3, "V"),
        lists_and_tuples(lambda: _vec_slide()[:2], judge_vec_to_se3),
        input_not_modified(lambda rng: _vec_random(rng, 20), ("V",)),
    ),
)


# =========================================================================== se3_to_vec


def se3_to_vec_mistakes(V) -> list[tuple[np.ndarray, str]]:
    """The classic wrong twists read from [V], ``V`` the right one, each with its diagnosis."""
    V = np.asarray(V, dtype=float)
    return [
        (swap(V), f"your result is (v, omega): {ORDER}: omega = (S_32, S_13, S_21) first, then "
                  "v = (S_14, S_24, S_34)"),
        (np.concatenate([-V[:3], V[3:]]),
         "your omega is -omega: it reads the entries above the diagonal (S_23, S_31, S_12); [omega]'s vector is "
         "(S_32, S_13, S_21), in numpy S[2, 1], S[0, 2], S[1, 0] (notebook 1's unskew)"),
    ]


@citing("notebook 5, section 4")
def judge_se3_to_vec(case: Case, value, tol: float) -> Verdict:
    if type(value) is np.ndarray and value.shape == (4, 4):
        return Verdict(False, "the result should have shape (6,), got shape (4, 4)",
                       "se3_to_vec returns the 6-vector V = (omega, v) of [V], not a matrix")
    V, verdict = float_array(value, (6,))
    if V is None:
        return verdict
    return within_or_named(V, case.expected, tol, lambda: se3_to_vec_mistakes(case.expected))


SE3_HINT = (SECTION_TWISTS + ": the inverse of vec_to_se3: omega = (S_32, S_13, S_21) from the top-left block, "
            "v = (S_14, S_24, S_34) from the last column, V = (omega, v)")

SE3_TO_VEC = Spec(
    "se3_to_vec",
    "se3_to_vec(S)",
    SECTION_TWISTS,
    NOTEBOOK,
    (
        *slide_and_random(_se3_slide, _se3_random, judge_se3_to_vec, SE3_HINT, name=WORKED_EXAMPLES),
        Group("omega = 0 (a pure translation)", lambda rng: [_S_case("[V] of V = (0, 0, 0, 1, 2, 3)", [0, 0, 0, 1, 2, 3])],
              judge_se3_to_vec, "omega = 0: the top-left block is zero, V = (0, 0, 0, v)"),
        integer_input(lambda: _se3_slide()[:2], judge_se3_to_vec, "S"),
        lists_and_tuples(lambda: _se3_slide()[:2], judge_se3_to_vec),
        input_not_modified(lambda rng: _se3_random(rng, 20), ("S",)),
    ),
)


# =========================================================================== adjoint


def _blocks(top_left, top_right, bottom_left, bottom_right) -> np.ndarray:
    return np.block([[top_left, top_right], [bottom_left, bottom_right]])


R_TRANSPOSED = ("your diagonal blocks are R^T: Ad_T = [[R, 0], [[p] R, R]] with R itself (R^T belongs to "
                "Ad_(T^-1) = [[R^T, 0], [-R^T [p], R^T]])")


def adjoint_mistakes(T) -> list[tuple[np.ndarray, str]]:
    """The classic wrong adjoints of ``T``, each with the diagnosis that names it."""
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    P, Z = rb.skew(p), np.zeros((3, 3))
    return [
        (_blocks(R, Z, R @ P, R), "your lower-left block is R [p], the product in the wrong order: Ad_T = "
                                  "[[R, 0], [[p] R, R]] ([p] R omega = p x (R omega): omega is rotated first, then "
                                  "crossed with p)"),
        (_blocks(R, Z, (P @ R).T, R), "your lower-left block is ([p] R)^T = -R^T [p], the transpose of [p] R: "
                                      "Ad_T = [[R, 0], [[p] R, R]]"),
        (_blocks(R, P @ R, Z, R), "your [p] R is in the top-right block: that is the adjoint of twists written "
                                  f"(v, omega). {ORDER}, so Ad_T = [[R, 0], [[p] R, R]], [p] R lower left"),
        (_blocks(R.T, Z, P @ R.T, R.T), R_TRANSPOSED),
        (_blocks(R.T, Z, P @ R, R.T), R_TRANSPOSED),
        (rb.adjoint(rb.trans_inv(T)), "this is Ad_(T^-1) = [Ad_T]^-1 = [[R^T, 0], [-R^T [p], R^T]]: Ad_T itself "
                                      "is [[R, 0], [[p] R, R]]"),
        (_blocks(R, Z, -P @ R, R), "your lower-left block is -[p] R = [p]^T R: the sign of [p] (notebook 1's skew: "
                                   "[p] = [[0, -p3, p2], [p3, 0, -p1], [-p2, p1, 0]])"),
        (_blocks(R, Z, Z, R), "your lower-left block is 0: Ad_T = [[R, 0], [[p] R, R]]; the [p] R block is the "
                              "p x omega that a rotation about an axis away from the origin adds to v"),
        (rb.adjoint(T).T, "this is [Ad_T]^T: Ad_T = [[R, 0], [[p] R, R]], the [p] R block lower left"),
    ]


@citing("notebook 5, section 5")
def judge_adjoint(case: Case, value, tol: float) -> Verdict:
    Ad, verdict = float_array(value, (6, 6))
    if Ad is None:
        return verdict
    return within_or_named(Ad, case.expected, tol, lambda: adjoint_mistakes(case.args[0]))


def _Ad_case(label: str, T) -> Case:
    T = _arr(T)
    return Case(label, (T,), rb.adjoint(T))


def _ad_slide() -> list[Case]:
    return [
        _Ad_case("T_sb of the car (Lynch & Park 3.3.2)", CAR_T_SB),
        _Ad_case("T_bc (slide 'Representing a Configuration')", _T_bc()),
        _Ad_case("T_sb (slide 'Representing a Configuration')", _T_sb()),
    ]


def _ad_random(rng, n=RANDOM) -> list[Case]:
    return [_Ad_case(f"random T {k + 1}", T) for k, T in enumerate(_random_transforms(rng, n))]


AD_HINT = (SECTION_ADJOINT + ": Ad_T = [[R, 0], [[p] R, R]] for T = (R, p), a 6x6 matrix: R on the diagonal, "
           "[p] R (skew(p) @ R) lower left, zero upper right")

ADJOINT = Spec(
    "adjoint",
    "adjoint(T)",
    SECTION_ADJOINT,
    NOTEBOOK,
    (
        *slide_and_random(_ad_slide, _ad_random, judge_adjoint, AD_HINT, name=WORKED_EXAMPLES),
        Group("T = I", lambda rng: [_Ad_case("T = I", np.eye(4))], judge_adjoint, "Ad_I is the 6x6 identity"),
        Group("p = 0 (a pure rotation)",
              lambda rng: [_Ad_case("T = Rot(z, 90 deg)", rb.rp_to_trans(np.round(rb.rodrigues([0, 0, 1], math.pi / 2), 12) + 0.0, [0, 0, 0])),
                           _Ad_case("T = (R_bc, 0)", rb.rp_to_trans(SLIDE.R_bc, [0, 0, 0]))],
              judge_adjoint, "p = 0: Ad_T = [[R, 0], [0, R]], R on the diagonal"),
        Group("R = I (a pure translation)",
              lambda rng: [_Ad_case("T = Trans((1, 2, 3))", rb.Trans([1, 2, 3])),
                           _Ad_case("T = Trans(p_bc)", rb.Trans(SLIDE.p_bc))],
              judge_adjoint, "R = I: Ad_T = [[I, 0], [[p], I]]: a pure translation adds p x omega to v"),
        integer_input(lambda: _ad_slide()[1:], judge_adjoint, "T"),
        lists_and_tuples(lambda: _ad_slide()[:2], judge_adjoint),
        input_not_modified(lambda rng: _ad_random(rng, 20), ("T",)),
    ),
)


# =========================================================================== twist_in_space


def twist_mistakes(T_sb, V_b) -> list[tuple[np.ndarray, str]]:
    """The classic wrong V_s of ``(T_sb, V_b)``, each with its diagnosis."""
    T_sb, V_b = np.asarray(T_sb, dtype=float), np.asarray(V_b, dtype=float)
    R, p = T_sb[:3, :3], T_sb[:3, 3]
    Ad = rb.adjoint(T_sb)
    P, Z = rb.skew(p), np.zeros((3, 3))
    order_in = (f"you read V_b as (v, omega): Ad_(T_sb) was applied to (v_b, omega_b). {ORDER}: V_b[:3] is omega_b, "
                "V_b[3:] is v_b")
    return [
        (rb.adjoint(rb.trans_inv(T_sb)) @ V_b,
         "this is Ad_(T_sb^-1) V_b = Ad_(T_bs) V_b, the change of frame the other way: from the body frame to the "
         "space frame it is V_s = Ad_(T_sb) V_b (the subscripts cancel: T_sb with V_b)"),
        (Ad @ swap(V_b), order_in),
        (swap(Ad @ V_b), f"your result is (v_s, omega_s): {ORDER}, so V_s = (omega_s, v_s) = (R omega_b, "
                         "p x (R omega_b) + R v_b)"),
        (_blocks(R, P @ R, Z, R) @ V_b, f"you used the adjoint of twists written (v, omega), [[R, [p] R], [0, R]]. "
                                        f"{ORDER}: Ad_T = [[R, 0], [[p] R, R]]"),
        (np.concatenate([R @ V_b[:3], R @ V_b[3:]]),
         "your v_s is R v_b: the term [p] R omega_b = p x (R omega_b) is missing. v_s is the velocity of the body "
         "point at the origin of {s}, and turning with omega_s about an axis through the origin of {b} (at p) moves "
         "that point with p x omega_s"),
        (_blocks(R, Z, R @ P, R) @ V_b, "your v_s has R [p] omega_b: the lower-left block of Ad_T is [p] R, so "
                                        "v_s = p x (R omega_b) + R v_b"),
        (_blocks(R.T, Z, P @ R.T, R.T) @ V_b, "you used R_sb^T where R_sb belongs: omega_s = R_sb omega_b"),
    ]


@citing("notebook 5, section 5")
def judge_twist_in_space(case: Case, value, tol: float) -> Verdict:
    V, verdict = float_array(value, (6,))
    if V is None:
        return verdict
    return within_or_named(V, case.expected, tol, lambda: twist_mistakes(*case.args))


def _tw_case(label: str, T_sb, V_b) -> Case:
    T_sb, V_b = _arr(T_sb), _arr(V_b)
    return Case(label, (T_sb, V_b), rb.adjoint(T_sb) @ V_b)


def _tw_slide() -> list[Case]:
    return [
        _tw_case("the car (Lynch & Park 3.3.2): T_sb and V_b = (0, 0, -2, 2.8, 4, 0)", CAR_T_SB, CAR_V_B),
        _tw_case("T_sb of 'Representing a Configuration', V_b = (1, 0, 0, 0, 1, 0)", _T_sb(), [1, 0, 0, 0, 1, 0]),
        _tw_case("T_bc of 'Representing a Configuration', V_b = (0, 0, 1, 1, 0, 0)", _T_bc(), [0, 0, 1, 1, 0, 0]),
    ]


def _tw_random(rng, n=RANDOM) -> list[Case]:
    return [_tw_case(f"random T_sb and V_b {k + 1}", T, V)
            for k, (T, V) in enumerate(zip(_random_transforms(rng, n), _random_twists(rng, n)))]


TW_HINT = ("V_s = Ad_(T_sb) V_b (" + SECTION_ADJOINT + "): omega_s = R omega_b and v_s = p x (R omega_b) + R v_b, "
           "for T_sb = (R, p) and V = (omega, v)")

TWIST_IN_SPACE = Spec(
    "twist_in_space",
    "twist_in_space(T_sb, V_b)",
    "Lynch & Park 3.3.2 (the body and the spatial twist, V_s = Ad_(T_sb) V_b)",
    NOTEBOOK,
    (
        *slide_and_random(_tw_slide, _tw_random, judge_twist_in_space, TW_HINT, name=WORKED_EXAMPLES),
        Group("T_sb = I", lambda rng: [_tw_case("T_sb = I, V_b = (1, 2, 3, 4, 5, 6)", np.eye(4), [1, 2, 3, 4, 5, 6])],
              judge_twist_in_space, "T_sb = I: {b} is {s}, so V_s = V_b"),
        Group("v_b = 0 (a pure rotation)",
              lambda rng: [_tw_case("T_sb of the car, V_b = (0, 0, -2, 0, 0, 0)", CAR_T_SB, [0, 0, -2, 0, 0, 0]),
                           _tw_case("T_bc, V_b = (1, 2, 3, 0, 0, 0)", _T_bc(), [1, 2, 3, 0, 0, 0])],
              judge_twist_in_space, "v_b = 0 (turning about an axis through the origin of {b}): omega_s = R omega_b, "
              "and v_s = p x omega_s is not 0 when p is not on that axis"),
        Group("R_sb = I (a pure translation)",
              lambda rng: [_tw_case("T_sb = Trans((1, 2, 3)), V_b = (0, 0, 1, 0, 0, 0)", rb.Trans([1, 2, 3]),
                                    [0, 0, 1, 0, 0, 0])],
              judge_twist_in_space, "R_sb = I: omega_s = omega_b and v_s = p x omega_b + v_b"),
        integer_input(lambda: _tw_slide()[1:], judge_twist_in_space, "T_sb and V_b"),
        lists_and_tuples(lambda: _tw_slide()[:2], judge_twist_in_space),
        input_not_modified(lambda rng: _tw_random(rng, 20), ("T_sb", "V_b")),
    ),
)

SPECS = (VEC_TO_SE3, SE3_TO_VEC, ADJOINT, TWIST_IN_SPACE)
