"""Cases for using transforms (notebook 04): displacements in the fixed and the body frame, the worked numbers.

Slides "Representing a Configuration", "Changing the Reference Frame" and
"Displacing a Vector or a Frame" (three slides).
"""

from __future__ import annotations

import math

import numpy as np

import rigidbody as rb
from rigidbody import sampling
from rigidbody.examples import SLIDE

from ..judging import name_the_mistake, within, within_or_named
from ..model import PASS, Case, Group, Spec, Verdict
from ._common import input_not_modified, integer_input, lists_and_tuples, slide_and_random
from .transforms import transform

RANDOM = 200


def _T_sb() -> np.ndarray:
    return rb.rp_to_trans(SLIDE.R_sb, SLIDE.p_sb)


def _slide_displacement() -> np.ndarray:
    """T = Trans(p) Rot(omega_hat, theta) with omega_hat = z, theta = 90 deg, p = (0, 2, 0), rounded to integers."""
    T = rb.Trans(SLIDE.displacement_p) @ rb.Rot(SLIDE.displacement_omega_hat, SLIDE.displacement_theta)
    return np.round(T, 12) + 0.0  # cos(pi/2) = 6e-17: the slide's exact matrix


def _judge_displacement(fixed: bool):
    other = "T_sb T, the body-frame displacement" if fixed else "T T_sb, the fixed-frame displacement"
    rule = "in the fixed frame T multiplies from the left: T_sb' = T T_sb" if fixed else \
        "in the body frame T multiplies from the right: T_sb'' = T_sb T"

    def judge(case: Case, value, tol: float) -> Verdict:
        result, verdict = transform(value, tol)
        if result is None:
            return verdict
        T_sb, T = (np.asarray(a, dtype=float) for a in case.args)
        swapped = T_sb @ T if fixed else T @ T_sb
        return within_or_named(result, case.expected, tol, lambda: [(swapped, f"this is {other}: {rule}")])

    return judge


def _cases(fixed: bool):
    def case(label, T_sb, T) -> Case:
        T_sb, T = np.array(T_sb, dtype=float), np.array(T, dtype=float)
        expected = rb.displace_fixed(T_sb, T) if fixed else rb.displace_body(T_sb, T)
        return Case(label, (T_sb, T), expected)

    def slide(rng=None):
        return [case("T_sb of 'Representing a Configuration', T = Trans((0, 2, 0)) Rot(z, 90 deg)",
                     _T_sb(), _slide_displacement())]

    def random(rng, n=RANDOM):
        pairs = sampling.random_transforms(rng, (n, 2), scale=2.0)
        return [case(f"random T_sb and T {k + 1}", a, b) for k, (a, b) in enumerate(pairs)]

    def identity(rng):
        T = sampling.random_transforms(rng, scale=2.0)
        return [case("T = I (no displacement)", T, np.eye(4))]

    def rotation_only(rng):
        return [case("T = Rot(z, 90 deg): a pure rotation", _T_sb(), np.round(rb.Rot([0, 0, 1], math.pi / 2), 12) + 0.0),
                case("T = Trans((0, 2, 0)): a pure translation", _T_sb(), rb.Trans([0, 2, 0]))]

    return case, slide, random, identity, rotation_only


def _spec(name: str, fixed: bool) -> Spec:
    case, slide, random, identity, rotation_only = _cases(fixed)
    judge = _judge_displacement(fixed)
    if fixed:
        hint = ("slide 'Displacing a Vector or a Frame in Fixed Frame': T_sb' = T T_sb = "
                "[[R R_sb, R p_sb + p], [0, 1]]")
    else:
        hint = ("slide 'Displacing a Vector or a Frame in Body Frame': T_sb'' = T_sb T = "
                "[[R_sb R, R_sb p + p_sb], [0, 1]]")
    return Spec(
        name,
        f"{name}(T_sb, T)",
        "Displacing a Vector or a Frame in " + ("Fixed Frame" if fixed else "Body Frame"),
        "04_using_transforms",
        (
            *slide_and_random(slide, random, judge, hint),
            Group("pure rotation and pure translation", rotation_only, judge, hint, kind="edge"),
            Group("T = I", identity, judge, "T = I displaces nothing: the result is T_sb", kind="edge"),
            integer_input(lambda: slide(), judge, "T_sb and T"),
            lists_and_tuples(lambda: slide(), judge),
            input_not_modified(lambda rng: random(rng, 20), ("T_sb", "T")),
        ),
    )


DISPLACE_FIXED = _spec("displace_fixed", fixed=True)
DISPLACE_BODY = _spec("displace_body", fixed=False)


# =========================================================================== worked numbers


def judge_value(case: Case, value, tol: float) -> Verdict:
    if value is None:
        return Verdict(False, f"{case.args[0]} is still None",
                       "this is still the stub: compute the value in the exercise cell, in place of "
                       "`raise NotImplementedError()`")
    result, verdict = transform(value, tol, case.args[0])
    if result is None:
        return verdict
    verdict = within(result, case.expected, tol, case.args[0], "the slide's value")
    if verdict.ok:
        return PASS
    return Verdict(False, verdict.reason, name_the_mistake(result, case.expected, case.truth.get("mistakes", ()), tol))


def _value_group(variable: str, expected, label: str, hint: str, mistakes=()) -> Group:
    """One named value; ``mistakes`` = (a wrong value, the diagnosis that names that mistake) pairs."""
    truth = {"mistakes": tuple((np.asarray(wrong, dtype=float), why) for wrong, why in mistakes)}
    return Group(
        variable,
        lambda rng: [Case(label, (variable,), np.asarray(expected, dtype=float), truth)],
        judge_value,
        hint,
        kind="slide",
    )


def _worked_numbers() -> Spec:
    T_sb, T_sc = _T_sb(), rb.rp_to_trans(SLIDE.R_sc, SLIDE.p_sc)
    T_bc = rb.rp_to_trans(SLIDE.R_bc, SLIDE.p_bc)
    T = _slide_displacement()
    p, z = SLIDE.displacement_p, SLIDE.displacement_omega_hat
    degrees = rb.Trans(p) @ rb.Rot(z, 90.0)                      # Rot(z, 90): 90 radians, not 90 degrees
    rot_first = rb.Rot(z, SLIDE.displacement_theta) @ rb.Trans(p)  # Rot Trans: the translation rotated too
    in_degrees = ("your T turns by 90 radians: Rot(z, 90) takes theta in radians (np.sin(90), np.cos(90)), and "
                  "the slide's theta = 90 deg is np.pi / 2")
    rot_trans = ("your T is Rot(z, 90 deg) Trans(p), which rotates the translation too: the slide's T is "
                 "Trans(p) Rot(omega_hat, theta), rotate first, then translate (the first step on the right)")
    inverse = rb.trans_inv
    return Spec(
        "worked_numbers",
        "T_bc, T_cb, T_sb_fixed, T_sb_body",
        "Representing a Configuration; Changing the Reference Frame; Displacing a Vector or a Frame",
        "04_using_transforms",
        (
            _value_group("T_bc", T_bc, "T_bc = T_bs T_sc = T_sb^-1 T_sc",
                         "slide 'Changing the Reference Frame': T_bc = T_bs T_sc, and T_bs = T_sb^-1",
                         [(inverse(T_sc) @ T_sb, "this is T_cb = T_sc^-1 T_sb, {b} seen from {c}: T_bc = T_sb^-1 T_sc "
                                                 "(the inner subscripts cancel: T_bs T_sc)"),
                          (T_sc @ inverse(T_sb), "this is T_sc T_sb^-1, whose subscripts do not chain: T_bc = T_bs T_sc "
                                                 "= T_sb^-1 T_sc")]),
            _value_group("T_cb", inverse(T_bc), "T_cb = T_bc^-1",
                         "slide 'Representing a Configuration': T_de = T_ed^-1, so T_cb = T_bc^-1",
                         [(T_bc, "this is T_bc itself: T_cb = T_bc^-1, {b} seen from {c}"),
                          (rb.rp_to_trans(SLIDE.R_bc.T, -SLIDE.p_bc), "your position is -p_bc: the inverse's is "
                           "-R_bc^T p_bc, the origin of {b} in the axes of {c}")]),
            _value_group("T_sb_fixed", SLIDE.T_sb_fixed, "T_sb' = T T_sb",
                         "slide 'Displacing a Vector or a Frame in Fixed Frame': T_sb' = T T_sb",
                         [(SLIDE.T_sb_body, "this is T_sb T, the body-frame displacement: in the fixed frame T "
                                            "multiplies from the left, T_sb' = T T_sb"),
                          (degrees @ T_sb, in_degrees), (rot_first @ T_sb, rot_trans)]),
            _value_group("T_sb_body", SLIDE.T_sb_body, "T_sb'' = T_sb T",
                         "slide 'Displacing a Vector or a Frame in Body Frame': T_sb'' = T_sb T",
                         [(SLIDE.T_sb_fixed, "this is T T_sb, the fixed-frame displacement: in the body frame T "
                                             "multiplies from the right, T_sb'' = T_sb T"),
                          (T_sb @ degrees, in_degrees), (T_sb @ rot_first, rot_trans)]),
        ),
        kind="values",
    )


WORKED_NUMBERS = _worked_numbers()

SPECS = (DISPLACE_FIXED, DISPLACE_BODY, WORKED_NUMBERS)
