"""Cases for SE(3) and homogeneous coordinates (notebook 03).

rp_to_trans, trans_to_rp, trans_inv, to_homogeneous, from_homogeneous,
transform_point.  A returned transform must have the bottom row
``[0, 0, 0, 1]`` exactly: every construction from the slides gives it
exactly (and so, it turns out, does ``np.linalg.inv`` of a transform, which
is right by meaning and passes; the notebook explains why the structure is
the better way).
"""

from __future__ import annotations

import numpy as np

import rigidbody as rb
from rigidbody import sampling
from rigidbody.examples import SLIDE

from ..judging import distance, float_array, is_the_mistake, name_the_mistake, pair, within, within_or_named
from ..model import PASS, Case, Group, Spec, Verdict
from ._common import input_not_modified, integer_input, lists_and_tuples, slide_and_random, ran

RANDOM = 200
BOTTOM = np.array([0.0, 0.0, 0.0, 1.0])


def _arr(value) -> np.ndarray:
    return np.array(value, dtype=float)


def transform(value, tol: float, what: str = "the result") -> tuple[np.ndarray | None, Verdict]:
    """A 4x4 float array whose bottom row is exactly [0, 0, 0, 1]."""
    T, verdict = float_array(value, (4, 4), what)
    if T is None:
        return None, verdict
    if not np.array_equal(T[3], BOTTOM):
        return None, Verdict(
            False,
            f"the bottom row of {what} should be exactly [0, 0, 0, 1], got {T[3].tolist()}",
            "a homogeneous transformation is [[R, p], [0, 1]]: its bottom row is exactly [0, 0, 0, 1] "
            "(slide 'Homogeneous Transformation Matrices')",
        )
    return T, PASS


def _slide_transforms() -> list[tuple[str, np.ndarray]]:
    return [
        ("T_sa", rb.rp_to_trans(SLIDE.R_sa, SLIDE.p_sa)),
        ("T_sb", rb.rp_to_trans(SLIDE.R_sb, SLIDE.p_sb)),
        ("T_sc", rb.rp_to_trans(SLIDE.R_sc, SLIDE.p_sc)),
    ]


def _random_transforms(rng: np.random.Generator, n: int = RANDOM) -> list[np.ndarray]:
    return list(sampling.random_transforms(rng, n, scale=3.0))


# =========================================================================== rp_to_trans


def judge_rp_to_trans(case: Case, value, tol: float) -> Verdict:
    T, verdict = transform(value, tol)
    if T is None:
        if type(value) is np.ndarray and value.shape == (4, 4) and value.dtype.kind == "f" \
                and is_the_mistake(value, np.asarray(case.expected).T, case.expected, tol):
            return Verdict(False, verdict.reason, "this is T^T: p went into the bottom row; p goes in the last "
                           "column, and the bottom row is [0, 0, 0, 1]")
        return verdict
    R, p = (np.asarray(a, dtype=float) for a in case.args)
    return within_or_named(T, case.expected, tol, lambda: (
        (rb.rp_to_trans(R.T, p), "your top-left block is R^T: it is R itself (T = [[R, p], [0, 1]])"),
    ))


def _rp_case(label, R, p) -> Case:
    R, p = _arr(R), _arr(p)
    return Case(label, (R, p), rb.rp_to_trans(R, p))


def _rp_slide() -> list[Case]:
    return [
        _rp_case("(R_sa, p_sa)", SLIDE.R_sa, SLIDE.p_sa),
        _rp_case("(R_sb, p_sb)", SLIDE.R_sb, SLIDE.p_sb),
        _rp_case("(R_sc, p_sc)", SLIDE.R_sc, SLIDE.p_sc),
    ]


def _rp_random(rng):
    return [_rp_case(f"random (R, p) {k + 1}", T[:3, :3], T[:3, 3]) for k, T in enumerate(_random_transforms(rng))]


RP_HINT = "slide 'Homogeneous Transformation Matrices': T = [[R, p], [0, 1]], R in the top left, p in the last column"

RP_TO_TRANS = Spec(
    "rp_to_trans",
    "rp_to_trans(R, p)",
    "Homogeneous Transformation Matrices",
    "03_homogeneous_transforms",
    (
        *slide_and_random(_rp_slide, _rp_random, judge_rp_to_trans, RP_HINT),
        integer_input(lambda: _rp_slide()[1:] + [_rp_case("(R_b, p)", SLIDE.R_b, SLIDE.p)], judge_rp_to_trans, "R and p"),
        lists_and_tuples(lambda: _rp_slide()[1:], judge_rp_to_trans),
        input_not_modified(lambda rng: _rp_random(rng)[:20], ("R", "p")),
    ),
)


# =========================================================================== trans_to_rp


def judge_trans_to_rp(case: Case, value, tol: float) -> Verdict:
    parts, verdict = pair(value, "(R, p)")
    if parts is None:
        return verdict
    R_expected, p_expected = case.expected
    if type(parts[1]) is np.ndarray and parts[1].shape in ((3, 1), (1, 3)):
        return Verdict(False, f"p should have shape (3,), got {parts[1].shape}", "return p as a 1-D array: T[:3, 3]")
    R, verdict = float_array(parts[0], (3, 3), "R")
    if R is None:
        return verdict
    p, verdict = float_array(parts[1], (3,), "p")
    if p is None:
        return verdict
    verdict = within(R, R_expected, tol, "R")
    if not verdict.ok:
        if is_the_mistake(R, np.asarray(R_expected).T, R_expected, tol):
            return Verdict(False, verdict.reason, "this R is the transpose of T's top-left block: R = T[:3, :3]")
        return verdict
    verdict = within(p, p_expected, tol, "p")
    if not verdict.ok:
        T = np.asarray(case.args[0], dtype=float)
        if is_the_mistake(p, T[3, :3], p_expected, tol):
            return Verdict(False, verdict.reason, "this p is the bottom row of T: p is the last column, T[:3, 3]")
    return verdict


def _trans_case(label, T) -> Case:
    T = _arr(T)
    return Case(label, (T,), rb.trans_to_rp(T))


def _trans_slide() -> list[Case]:
    return [_trans_case(n, T) for n, T in _slide_transforms()]


def _trans_random(rng, n=RANDOM) -> list[Case]:
    return [_trans_case(f"random T {k + 1}", T) for k, T in enumerate(_random_transforms(rng, n))]


TRANS_TO_RP_HINT = (
    "slide 'Homogeneous Transformation Matrices': R is the top-left 3x3 block of T, p the first three "
    "entries of its last column (a 1-D array of shape (3,))"
)

TRANS_TO_RP = Spec(
    "trans_to_rp",
    "trans_to_rp(T)",
    "Homogeneous Transformation Matrices",
    "03_homogeneous_transforms",
    (
        *slide_and_random(_trans_slide, _trans_random, judge_trans_to_rp, TRANS_TO_RP_HINT),
        integer_input(lambda: _trans_slide()[1:], judge_trans_to_rp, "T"),
        lists_and_tuples(lambda: _trans_slide()[1:], judge_trans_to_rp),
        input_not_modified(lambda rng: _trans_random(rng, 20), ("T",)),
    ),
)


# =========================================================================== trans_inv


def judge_trans_inv(case: Case, value, tol: float) -> Verdict:
    T = _arr(case.args[0])
    T_inv, verdict = transform(value, tol, "T^-1")
    if T_inv is None:
        if "bottom row" in verdict.reason:
            return Verdict(False, verdict.reason, "T^-1 = [[R^T, -R^T p], [0, 1]] is again a transformation: its "
                           "bottom row is exactly [0, 0, 0, 1] (slide 'Properties of Transformation Matrices')")
        return verdict
    verdict = within(T_inv @ T, np.eye(4), tol, "T^-1 T", "I")
    if verdict.ok:
        return within(T_inv, case.expected, tol)
    R, p = T[:3, :3], T[:3, 3]
    guesses = [
        (R, p, "this is T itself, not its inverse: T^-1 = [[R^T, -R^T p], [0, 1]]"),
        (R, -R.T @ p, "your rotation block is R: the inverse of T is [R^T, -R^T p], R^T in both places"),
        (R, -R @ p, "your result is [R, -R p]: the inverse of T is [R^T, -R^T p], with R^T where you used R"),
        (R.T, R.T @ p, "your translation is +R^T p: the inverse of T is [R^T, -R^T p], the minus sign is missing"),
        (R.T, -R @ p, "your translation is -R p: the inverse of T is [R^T, -R^T p], the translation uses R^T too"),
        (R.T, -p, "your translation is -p: the inverse of T is [R^T, -R^T p], the translation must be rotated "
                  "too (into the axes of the frame it is seen from)"),
    ]
    hint = name_the_mistake(T_inv, case.expected, [(rb.rp_to_trans(R_guess, p_guess), hint)
                                                   for R_guess, p_guess, hint in guesses], tol)
    return Verdict(False, verdict.reason, hint)


def _inv_case(label, T) -> Case:
    T = _arr(T)
    return Case(label, (T,), rb.trans_inv(T))


TRANS_INV_HINT = (
    "slide 'Properties of Transformation Matrices': T^-1 = [[R^T, -R^T p], [0, 1]], built from R and p "
    "(not a general matrix inverse)"
)


def _inv_slide() -> list[Case]:
    T_bc = rb.rp_to_trans(SLIDE.R_bc, SLIDE.p_bc)
    return [_inv_case(n, T) for n, T in _slide_transforms()[1:]] + [_inv_case("T_bc", T_bc)]


def _inv_random(rng, n=RANDOM) -> list[Case]:
    return [_inv_case(f"random T {k + 1}", T) for k, T in enumerate(_random_transforms(rng, n))]


TRANS_INV = Spec(
    "trans_inv",
    "trans_inv(T)",
    "Properties of Transformation Matrices",
    "03_homogeneous_transforms",
    (
        *slide_and_random(_inv_slide, _inv_random, judge_trans_inv, TRANS_INV_HINT),
        Group("T = I", lambda rng: [_inv_case("T = I", np.eye(4))], judge_trans_inv, TRANS_INV_HINT),
        integer_input(lambda: _inv_slide(), judge_trans_inv, "T"),
        lists_and_tuples(lambda: _inv_slide()[:2], judge_trans_inv),
        input_not_modified(lambda rng: _inv_random(rng, 20), ("T",)),
    ),
)


# =========================================================================== homogeneous coordinates


def judge_point(case: Case, value, tol: float) -> Verdict:
    expected = np.asarray(case.expected)
    x, verdict = float_array(value, expected.shape)
    if x is None:
        return verdict
    return within(x, expected, tol)


def judge_to_homogeneous(case: Case, value, tol: float) -> Verdict:
    verdict = judge_point(case, value, tol)
    if verdict.ok or type(value) is not np.ndarray or value.shape != np.shape(case.expected):
        return verdict
    x = np.asarray(case.args[0], dtype=float)
    return Verdict(False, verdict.reason, name_the_mistake(value, case.expected, (
        (np.append(1.0, x), "your 1 is the first entry: append it, [x, y, 1] and [x, y, z, 1]"),
        (np.append(x, 0.0), "your last entry is 0: a point gets a 1 ([x, y, z, 1]); a 0 would make it a direction"),
    ), tol))


def judge_from_homogeneous(case: Case, value, tol: float) -> Verdict:
    verdict = judge_point(case, value, tol)
    if verdict.ok or type(value) is not np.ndarray or value.shape != np.shape(case.expected):
        return verdict
    xh = np.asarray(case.args[0], dtype=float)
    w = xh[-1]
    return Verdict(False, verdict.reason, name_the_mistake(value, case.expected, (
        (xh[:-1], f"your result is the first entries of xh as they are, but here w = {w:g}: divide them by w "
                  "(homogeneous coordinates are defined up to scale: w [x, y, z, 1] is the point (x, y, z))"),
        (xh[:-1] * w, f"your result multiplies by w = {w:g}: divide by it, [x, y, z, w] => (x/w, y/w, z/w)"),
        (xh[:-1] / abs(w), f"your result divides by |w| = {abs(w):g}; w = {w:g} is negative here, and the sign "
                           "counts: divide by w itself"),
    ), tol))


def _to_h_case(label, x) -> Case:
    x = _arr(x)
    return Case(label, (x,), rb.to_homogeneous(x))


def _to_h_slide() -> list[Case]:
    return [_to_h_case("(x, y) = (3, 4)", [3, 4]), _to_h_case("p = (-1, 1, 1)", SLIDE.p)]


TO_H_HINT = "slide 'Homogeneous Coordinates': (x, y) => [x, y, 1] and (x, y, z) => [x, y, z, 1]"

TO_HOMOGENEOUS = Spec(
    "to_homogeneous",
    "to_homogeneous(x)",
    "Homogeneous Coordinates",
    "03_homogeneous_transforms",
    (
        Group("slide examples", lambda rng: _to_h_slide(), judge_to_homogeneous, TO_H_HINT, kind="slide"),
        Group("2-D points", lambda rng: [_to_h_case(f"random 2-D point {k + 1}", x) for k, x in enumerate(rng.standard_normal((50, 2)))],
              judge_to_homogeneous, TO_H_HINT + ": a 2-D point gets a third entry", kind="random"),
        Group("3-D points", lambda rng: [_to_h_case(f"random 3-D point {k + 1}", x) for k, x in enumerate(rng.standard_normal((50, 3)))],
              judge_to_homogeneous, TO_H_HINT + ": a 3-D point gets a fourth entry", kind="random"),
        integer_input(lambda: [_to_h_case("(3, 4)", [3, 4]), _to_h_case("(-1, 1, 1)", [-1, 1, 1])], judge_to_homogeneous, "x"),
        lists_and_tuples(lambda: _to_h_slide(), judge_to_homogeneous),
        input_not_modified(lambda rng: [_to_h_case(f"random point {k + 1}", x) for k, x in enumerate(rng.standard_normal((10, 3)))],
                           ("x",)),
    ),
)


def _from_h_case(label, xh) -> Case:
    xh = _arr(xh)
    return Case(label, (xh,), rb.from_homogeneous(xh))


def _from_h_w1(rng) -> list[Case]:
    cases = [_from_h_case(f"random [x, y, 1] {k + 1}", np.append(x, 1.0)) for k, x in enumerate(rng.standard_normal((25, 2)))]
    return cases + [_from_h_case(f"random [x, y, z, 1] {k + 1}", np.append(x, 1.0)) for k, x in enumerate(rng.standard_normal((25, 3)))]


def _from_h_scaled(rng) -> list[Case]:
    cases = [_from_h_case("[2, 4, 6, 2] = 2 [1, 2, 3, 1]", [2, 4, 6, 2]), _from_h_case("[3, 6, 3] = 3 [1, 2, 1]", [3, 6, 3]),
             _from_h_case("[-1.5, -2, -0.5] = -0.5 [3, 4, 1]", [-1.5, -2, -0.5])]
    for k in range(50):
        dim = 2 + k % 2
        w = rng.choice([-1, 1]) * rng.uniform(0.1, 10.0)
        cases.append(_from_h_case(f"w [x, 1] with w = {w:.3f}", w * np.append(rng.standard_normal(dim), 1.0)))
    return cases


def judge_w_zero(case: Case, value, tol: float) -> Verdict:
    """Reached only when the call returned: w = 0 must raise instead."""
    reason = "w = 0 should raise ValueError, but the call returned a value"
    if type(value) is np.ndarray and value.dtype.kind == "f" and not np.isfinite(value).all():
        return Verdict(False, reason, "your result holds inf or nan: it divided by w = 0, which numpy does with a "
                       "warning, not an error; test w == 0 first and raise ValueError (`raise ValueError(\"w = 0\")`)")
    return Verdict(False, reason, "a point at infinity (w = 0) has no Euclidean coordinates, so no value is right "
                   "here: test w == 0 and raise ValueError")


def _diagnose_w_zero(judged, tol: float) -> str:
    failing = next((j for j in judged if not j.verdict.ok), None)
    if failing is None or failing.outcome.status != "raised" or not ran(failing.outcome):
        return ""
    raised = failing.outcome.exception_types[0] if failing.outcome.exception_types else "an exception"
    return (f"the call raises {raised}, and the exercise asks for ValueError at w = 0 "
            "(`raise ValueError(\"w = 0\")` before dividing)")


FROM_H_HINT = "slide 'Homogeneous Coordinates' (conversion): [x, y, w] => (x/w, y/w) and [x, y, z, w] => (x/w, y/w, z/w)"

FROM_HOMOGENEOUS = Spec(
    "from_homogeneous",
    "from_homogeneous(xh)",
    "Homogeneous Coordinates",
    "03_homogeneous_transforms",
    (
        Group("slide examples", lambda rng: [_from_h_case("[3, 4, 1] => (3, 4)", [3, 4, 1]),
                                             _from_h_case("[-1, 1, 1, 1] => p = (-1, 1, 1)", [-1, 1, 1, 1])],
              judge_from_homogeneous, FROM_H_HINT, kind="slide"),
        Group("w = 1", _from_h_w1, judge_from_homogeneous, FROM_H_HINT + ": drop the last entry", kind="random"),
        Group("w != 1 (up to scale)", _from_h_scaled, judge_from_homogeneous,
              "homogeneous coordinates are defined up to scale: w [x, y, z, 1] is the point (x, y, z) for every "
              "w != 0, negative too (slide 'Homogeneous Coordinates')", kind="random"),
        Group("w = 0", lambda rng: [Case("[1, 2, 0]", (_arr([1, 2, 0]),), raises="ValueError"),
                                    Case("[1, 2, 3, 0]", (_arr([1, 2, 3, 0]),), raises="ValueError")],
              judge_w_zero,
              "w = 0 is a point at infinity, with no Euclidean coordinates: the call must raise ValueError (for "
              "example `if w == 0: raise ValueError(\"w = 0\")`)", diagnose=_diagnose_w_zero),
        integer_input(lambda: [_from_h_case("[3, 4, 1]", [3, 4, 1]), _from_h_case("[-1, 1, 1, 1]", [-1, 1, 1, 1])],
                      judge_from_homogeneous, "xh"),
        lists_and_tuples(lambda: [_from_h_case("[3, 4, 1]", [3, 4, 1]), _from_h_case("[-1, 1, 1, 1]", [-1, 1, 1, 1])],
                         judge_from_homogeneous),
        input_not_modified(lambda rng: _from_h_scaled(rng)[3:23], ("xh",)),
    ),
)


# =========================================================================== transform_point


def judge_transform_point(case: Case, value, tol: float) -> Verdict:
    if type(value) is np.ndarray and value.shape == (4,):
        return Verdict(False, "the result should be a 3-D point of shape (3,), got shape (4,)",
                       "your result is the homogeneous 4-vector T [x; 1] = [R x + p; 1]: the answer is the point it "
                       "stands for, from_homogeneous of it")
    verdict = judge_point(case, value, tol)
    if verdict.ok or type(value) is not np.ndarray or value.shape != (3,) or value.dtype.kind != "f":
        return verdict  # not a float 3-vector: the form is what is wrong, and the verdict says so
    T, x = (np.asarray(a, dtype=float) for a in case.args)
    R, p = T[:3, :3], T[:3, 3]
    return Verdict(False, verdict.reason, name_the_mistake(value, case.expected, (
        (R @ x, "your result is R x: T [x; 1] = R x + p, the translation p is missing (the 1 appended to x picks it up)"),
        (R.T @ (x - p), "your result is T^-1 applied to x, R^T (x - p): T [x; 1] = R x + p"),
        (R.T @ x + p, "your result is R^T x + p: T [x; 1] = R x + p, with R itself"),
        (x + p, "your result is x + p: the rotation is missing, T [x; 1] = R x + p"),
        (R @ (x + p), "your result is R (x + p): T [x; 1] = R x + p rotates x only, then adds p"),
    ), tol))


def _tp_case(label, T, x) -> Case:
    T, x = _arr(T), _arr(x)
    return Case(label, (T, x), rb.transform_point(T, x))


def _tp_slide() -> list[Case]:
    T_sb = rb.rp_to_trans(SLIDE.R_sb, SLIDE.p_sb)
    return [
        _tp_case("T_sb applied to the origin of {b}: p_sb", T_sb, [0, 0, 0]),
        _tp_case("T_sb applied to (1, 0, 0)_b, the tip of x_b", T_sb, [1, 0, 0]),
        _tp_case("T_sc applied to (1, 2, 3)", rb.rp_to_trans(SLIDE.R_sc, SLIDE.p_sc), [1, 2, 3]),
    ]


def _tp_random(rng, n=RANDOM) -> list[Case]:
    return [_tp_case(f"random T and x {k + 1}", T, x)
            for k, (T, x) in enumerate(zip(_random_transforms(rng, n), rng.standard_normal((n, 3)) * 2))]


TP_HINT = "slide 'Homogeneous Coordinates': T [x; 1] = [[R, p], [0, 1]] [x; 1] = [R x + p; 1]"

TRANSFORM_POINT = Spec(
    "transform_point",
    "transform_point(T, x)",
    "Homogeneous Coordinates",
    "03_homogeneous_transforms",
    (
        *slide_and_random(_tp_slide, _tp_random, judge_transform_point, TP_HINT),
        integer_input(lambda: _tp_slide(), judge_transform_point, "T and x"),
        lists_and_tuples(lambda: _tp_slide()[:2], judge_transform_point),
        input_not_modified(lambda rng: _tp_random(rng, 20), ("T", "x")),
    ),
)

SPECS = (RP_TO_TRANS, TRANS_TO_RP, TRANS_INV, TO_HOMOGENEOUS, FROM_HOMOGENEOUS, TRANSFORM_POINT)
