"""The grading core against a corpus of wrong implementations, one classic mistake each.

Every mutant (``tests/mutants.py``) must lose the points of exactly the
groups that should catch it, each with the diagnosis that names its mistake
(a phrase of the hint), and nothing elsewhere; every diagnosis the judges can
give has a mutant that must receive it; the reference and three independent
correct implementations must get full marks, hidden groups included.
"""

from __future__ import annotations

import numpy as np
import pytest

import rigidbody as rb
from autograder import rubric as rubric_module
from autograder.cases import SPECS
from autograder.engine import grade_spec
from autograder.inprocess import InProcessRunner
from tests import mutants as m
from tests.implementations import quaternion, slides, with_scipy

RUBRIC = rubric_module.load()
SEED = 20261214


def namespace_of(module) -> dict:
    return {name: getattr(module, name) for name in dir(module) if not name.startswith("__")}


def grade(namespace: dict, names=None, watch_reference: bool = True, seed: int = SEED, allowed=()):
    results = {}
    for name, spec in SPECS.items():
        if names is not None and name not in names:
            continue
        target = namespace if spec.kind == "values" else namespace.get(name)
        runner = InProcessRunner(target, watch_reference=watch_reference, allowed=allowed)
        results[name] = grade_spec(spec, runner, RUBRIC, seed)
    return results


def failing(result) -> set[str]:
    return {g.group for g in result.groups if not g.passed}


def with_mutant(function: str, implementation) -> dict:
    """The careful student's namespace with one function (or, for the worked numbers, the values) replaced."""
    namespace = namespace_of(slides)
    if SPECS[function].kind == "values":
        namespace.update(implementation())
    else:
        namespace[function] = implementation
    return namespace


# ------------------------------------------------------------------ full marks


def _reference_namespace() -> dict:
    namespace = {name: getattr(rb, name) for name in rb.__all__}
    namespace["rotation_angle"] = lambda R: rb.axis_angle(R)[1]
    T_sb = rb.rp_to_trans(rb.examples.SLIDE.R_sb, rb.examples.SLIDE.p_sb)
    T_sc = rb.rp_to_trans(rb.examples.SLIDE.R_sc, rb.examples.SLIDE.p_sc)
    namespace["T_bc"] = rb.trans_inv(T_sb) @ T_sc
    namespace["T_cb"] = rb.trans_inv(namespace["T_bc"])
    namespace["T_sb_fixed"] = np.array(rb.examples.SLIDE.T_sb_fixed)
    namespace["T_sb_body"] = np.array(rb.examples.SLIDE.T_sb_body)
    namespace["twist_in_space"] = lambda T_sb, V_b: rb.adjoint(T_sb) @ np.asarray(V_b, dtype=float)
    for spec in SPECS.values():
        if spec.kind == "values" and spec.name != "worked_numbers":
            for group in spec.groups:  # the spec's own expected values
                (case, *_) = group.make(None)
                namespace[group.name] = case.expected
    return namespace


@pytest.mark.parametrize("seed", [SEED, 1, 2])
def test_the_reference_gets_full_marks(seed):
    for name, spec in SPECS.items():
        target = _reference_namespace() if spec.kind == "values" else _reference_namespace()[name]
        result = grade_spec(spec, InProcessRunner(target, watch_reference=False), RUBRIC, seed)
        assert failing(result) == set(), f"{name}: {failing(result)}"
        assert result.score == RUBRIC.function_points(name)


#: What each independent implementation needs the rubric to allow (scipy's Rotation computes the answers).
ALLOWED = {with_scipy: ("scipy.spatial.transform", "scipy.linalg.expm", "scipy.linalg.logm")}


@pytest.mark.parametrize("module", [slides, quaternion, with_scipy], ids=lambda m: m.__name__.split(".")[-1])
def test_independent_correct_implementations_get_full_marks(module):
    results = grade(namespace_of(module), allowed=ALLOWED.get(module, ()))
    problems = {name: failing(r) for name, r in results.items() if failing(r)}
    assert problems == {}
    assert sum(r.score for r in results.values()) == RUBRIC.total == 200
    for assignment in ("matrix_logarithm", "velocities_and_screws"):
        assert sum(r.score for name, r in results.items() if SPECS[name].assignment == assignment) == 100


def test_a_library_that_computes_the_answer_scores_zero_unless_the_rubric_allows_it():
    """scipy's Rotation in one line per function: "uses scipy.spatial.transform", nothing scored."""
    results = grade(namespace_of(with_scipy), names={"rodrigues", "exp3", "axis_angle", "log3"})
    for result in results.values():
        assert result.score == 0
        assert {g.failure.outcome.status for g in result.groups} == {"library"}
        assert all("uses scipy.spatial.transform" in g.failure.reason for g in result.groups)
    allowed = grade(namespace_of(with_scipy), names={"log3"}, allowed=("scipy.spatial.transform",))
    assert allowed["log3"].score == RUBRIC.function_points("log3")


def test_the_reference_used_by_a_student_scores_zero():
    results = grade({"log3": rb.log3, "exp3": lambda W: rb.exp3(W)}, names={"log3", "exp3"})
    for result in results.values():
        assert result.score == 0
        assert {g.failure.outcome.status for g in result.groups} == {"library"}


def test_scipy_expm_in_exp6_scores_zero_unless_the_rubric_allows_it():
    result = grade(namespace_of(with_scipy), names={"exp6"})["exp6"]
    assert result.score == 0 and all("uses scipy.linalg.expm" in g.failure.reason for g in result.groups)
    allowed = grade(namespace_of(with_scipy), names={"exp6"}, allowed=("scipy.linalg.expm",))["exp6"]
    assert allowed.score == RUBRIC.function_points("exp6")


def test_log6_by_subtraction_with_an_exact_branch_passes():
    """The book's 1/theta - cot(theta/2)/2 by subtraction loses the coefficient's digits for small theta, but
    log6's result multiplies them by theta^2: right by meaning to full precision (notebook 6, section 7)."""
    result = grade(with_mutant("log6", m.log6_by_subtraction_exact_branch), names={"log6"})["log6"]
    assert failing(result) == set()


def test_a_general_matrix_inverse_passes_trans_inv():
    """np.linalg.inv is right by meaning on every transform: the rubric gives trans_inv's lesson no points."""
    result = grade(with_mutant("trans_inv", m.trans_inv_general), names={"trans_inv"})["trans_inv"]
    assert failing(result) == set()


# ------------------------------------------------------------------ the mutants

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



def wrong_on_floats(phrase: str, *groups: str, integers: bool = True, lists: bool = True) -> dict[str, str]:
    """The expected failures of a mistake that every float input shows.

    Parameters
    ----------
    phrase
        What the hint must say on the slide examples, the random cases and ``groups``.
    *groups
        The spec's edge groups that catch the mistake too.
    integers, lists
        Whether the integer and the list-and-tuple groups fail as well; they are told that the mistake
        is not about their inputs (the float version fails too).

    Returns
    -------
    dict
        group that must fail -> a phrase its hint must hold.
    """
    expected = dict.fromkeys(("slide examples", "random", *groups), phrase)
    if integers:
        expected["integer input"] = NOT_INTEGERS
    if lists:
        expected["lists and tuples"] = NOT_LISTS
    return expected


#: mutant -> (function, implementation, {group that must fail: a phrase its hint must hold})
MUTANTS = {
    "skew transposed": ("skew", m.skew_transposed, wrong_on_floats("[omega]^T")),
    "skew keeps integers": ("skew", m.skew_keeps_integers, {
        "integer input": "only integer inputs fail (the float version passes): your result is an integer array"}),
    "unskew reads the wrong entries": ("unskew", m.unskew_wrong_entries, wrong_on_floats("-omega")),
    "rodrigues with (1 + cos)": ("rodrigues", m.rodrigues_one_plus_cos, wrong_on_floats(
        # (not "lists and tuples": its angles are 90 deg, where 1 + cos = 1 - cos)
        "(1 + cos theta)", "theta = 0", "theta = pi", lists=False)),
    "rodrigues converts theta from degrees": ("rodrigues", m.rodrigues_converts_degrees, wrong_on_floats(
        "theta converted from degrees", "theta = pi")),
    "rodrigues without the square": ("rodrigues", m.rodrigues_no_square, wrong_on_floats(
        "not squared", "theta = pi")),
    "exp3 does not normalise the axis": ("exp3", m.exp3_unnormalised, wrong_on_floats(
        "w = unskew(W) itself as the axis", "theta = pi", "tiny theta")),
    "exp3 reads the axis of W^T": ("exp3", m.exp3_axis_from_transpose, wrong_on_floats(
        "this is R^T", "tiny theta")),
    "exp3 divides by zero at W = 0": ("exp3", m.exp3_divides_by_zero, {"W = 0": "0/0 = nan"}),
    "exp3 returns the zero matrix at W = 0": ("exp3", m.exp3_zero_matrix_at_zero, {
        "W = 0": "e^0 is the identity, not the zero matrix"}),
    "exp3 returns I below a threshold": ("exp3", m.exp3_identity_below_threshold, {
        "tiny theta": "your result is exactly I for this tiny theta"}),
    "axis_angle NaN at R = I": ("axis_angle", m.axis_angle_nan_at_identity, {
        "R = I": "the result holds NaN: at R = I"}),
    "axis_angle takes R - R^T = 0 for R = I": ("axis_angle", m.axis_angle_identity_by_symmetry, {
        "theta = pi about x": "theta = 0 is the answer for R = I", "theta = pi about y": "theta = 0 is the answer for R = I",
        "theta = pi about z": "theta = 0 is the answer for R = I",
        "theta = pi about other axes": "theta = 0 is the answer for R = I"}),
    "axis_angle with acos unclipped": ("axis_angle", m.axis_angle_unclipped_acos, {
        "theta = pi about other axes": BRANCH_SKIPPED, "tiny theta": ACOS_THETA_OFF, "theta just below pi": ACOS_NORM}),
    "axis_angle without the sign near pi": ("axis_angle", m.axis_angle_wrong_sign_near_pi, {
        "random": WRONG_SIGN, "theta near pi": WRONG_SIGN, "theta just below pi": WRONG_SIGN}),
    "axis_angle with the general axis near pi": ("axis_angle", m.axis_angle_general_axis_near_pi, {
        "theta just below pi": GENERAL_AXIS}),
    "axis_angle with an exact trace test": ("axis_angle", m.axis_angle_exact_trace, {
        "theta = pi about other axes": BRANCH_SKIPPED, "tiny theta": ACOS_THETA_OFF, "theta just below pi": ACOS_NORM}),
    "axis_angle with |tr R + 1| < 1e-4": ("axis_angle", m.axis_angle_trace_tolerance_1e4, {
        "theta near pi": SNAPPED_PI, "tiny theta": SNAPPED_ZERO, "theta just below pi": SNAPPED_PI}),
    "axis_angle with |cos theta + 1| < 1e-4": ("axis_angle", m.axis_angle_cosine_tolerance_1e4, {
        "theta near pi": SNAPPED_PI, "tiny theta": SNAPPED_ZERO, "theta just below pi": SNAPPED_PI}),
    "axis_angle with |tr R + 1| < 1e-6": ("axis_angle", m.axis_angle_trace_tolerance_1e6, {
        "theta near pi": SNAPPED_PI, "tiny theta": SNAPPED_ZERO, "theta just below pi": SNAPPED_PI}),
    "axis_angle with |tr R + 1| < 1e-9": ("axis_angle", m.axis_angle_trace_tolerance_1e9, {
        "tiny theta": SNAPPED_ZERO, "theta just below pi": ACOS_NORM}),
    "axis_angle with np.isclose": ("axis_angle", m.axis_angle_isclose, {
        "theta near pi": SNAPPED_PI, "tiny theta": SNAPPED_ZERO, "theta just below pi": SNAPPED_PI}),
    "axis_angle with np.allclose(R, I)": ("axis_angle", m.axis_angle_allclose_identity, {
        "tiny theta": ACOS_THETA_OFF, "theta just below pi": ACOS_NORM}),
    "log3 textbook with acos": ("log3", m.log3_textbook_acos, {
        "tiny theta": SNAPPED_ZERO, "theta just below pi": ACOS_LOG3}),
    "log3 as Modern Robotics' MatrixLog3": ("log3", m.log3_modern_robotics, {
        "theta = pi about other axes": BRANCH_SKIPPED, "tiny theta": TWO_CAUSES_OF_ZERO,
        "theta just below pi": ACOS_LOG3}),
    "log3 with an exact trace test": ("log3", m.log3_exact_trace, {
        "theta = pi about other axes": BRANCH_SKIPPED, "tiny theta": TWO_CAUSES_OF_ZERO,
        "theta just below pi": ACOS_LOG3}),
    "log3 with only the general formula (atan2)": ("log3", m.log3_general_only, {
        "R = I": "the result holds NaN: at R = I", "theta = pi about x": NAN_AT_PI, "theta = pi about y": NAN_AT_PI,
        "theta = pi about z": NAN_AT_PI, "theta = pi about other axes": NAN_AT_PI, "theta just below pi": GENERAL_AXIS}),
    "log3 with only the general formula (acos)": ("log3", m.log3_general_acos_only, {
        "R = I": "the call divides by zero (ZeroDivisionError", "theta = pi about x": ZERO_AT_PI,
        "theta = pi about y": ZERO_AT_PI, "theta = pi about z": ZERO_AT_PI, "theta = pi about other axes": ZERO_AT_PI,
        "tiny theta": "rounds to exactly 1 here, so acos gives theta = 0 and sin(theta) = 0",
        "theta just below pi": ACOS_LOG3}),
    "log3 with only the r33 formula at pi": ("log3", m.log3_r33_formula_only, {
        "theta = pi about x": R33_FORMULA, "theta = pi about y": R33_FORMULA}),
    "log3 snapping with np.isclose(tr R, -1)": ("log3", m.log3_isclose_snaps, {
        "theta near pi": SNAPPED_PI, "theta just below pi": SNAPPED_PI}),
    "log3 with |tr R + 1| < 1e-6": ("log3", m.log3_trace_tolerance_1e6, {
        "theta near pi": SNAPPED_PI, "tiny theta": SNAPPED_ZERO, "theta just below pi": SNAPPED_PI}),
    "log3 with |tr R + 1| < 1e-9": ("log3", m.log3_trace_tolerance_1e9, {
        "tiny theta": SNAPPED_ZERO, "theta just below pi": ACOS_LOG3}),
    "log3 with np.allclose(R, I)": ("log3", m.log3_allclose_identity, {"tiny theta": TWO_CAUSES_OF_ZERO}),
    "log3 with R^T - R": ("log3", m.log3_transposed_difference, {
        "slide examples": LOG_OF_RT, "random": WRONG_SIGN, "theta near pi": WRONG_SIGN, "integer input": NOT_INTEGERS,
        "lists and tuples": NOT_LISTS, "tiny theta": LOG_OF_RT, "theta just below pi": WRONG_SIGN}),
    "log3 returns the vector": ("log3", m.log3_returns_the_vector, {
        **{g.name: "not the vector omega_hat theta" for g in SPECS["log3"].groups},
        "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS,
        "input not modified": "the result must have shape (3, 3)"}),
    "log3 in degrees": ("log3", m.log3_degrees, {
        **{g.name: DEGREES for g in SPECS["log3"].groups if g.name not in ("R = I", "input not modified")},
        "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS}),
    "log3 returns theta in (pi, 2 pi)": ("log3", m.log3_beyond_pi, wrong_on_floats(
        BEYOND_PI, "theta near pi", "tiny theta", "theta just below pi")),
    "log3 needs arrays": ("log3", m.log3_needs_arrays, {
        "lists and tuples": "only lists and tuples fail (the float version passes): with lists and tuples the call "
                            "raises AttributeError"}),
    "rotation_angle by acos": ("rotation_angle", m.rotation_angle_acos, {
        "tiny theta": "your theta is acos((tr R - 1)/2)", "theta just below pi": "your theta is acos((tr R - 1)/2)"}),
    "rotation_angle by acos, unclipped": ("rotation_angle", m.rotation_angle_unclipped_acos, {
        "theta = pi": "lies a rounding error outside [-1, 1], where np.arccos gives nan",
        "tiny theta": "your theta is acos((tr R - 1)/2)", "theta just below pi": "your theta is acos((tr R - 1)/2)"}),
    "rotation_angle by asin": ("rotation_angle", m.rotation_angle_asin, {
        **wrong_on_floats("this is pi - theta", "theta near pi", "theta just below pi"),
        "theta = pi": "sin(theta) = 0 both at theta = 0 (R = I) and at theta = pi"}),
    "rotation_angle in degrees": ("rotation_angle", m.rotation_angle_degrees, {
        **{g.name: DEGREES for g in SPECS["rotation_angle"].groups if g.name not in ("R = I", "input not modified")},
        "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS}),
    "rp_to_trans transposed": ("rp_to_trans", m.rp_to_trans_transposed, wrong_on_floats("this is T^T")),
    "trans_to_rp returns a (3, 1) column": ("trans_to_rp", m.trans_to_rp_column, {
        **wrong_on_floats("1-D"),
        "input not modified": "is a column of shape (3, 1), not a 1-D vector"}),
    "trans_inv uses R instead of R^T": ("trans_inv", m.trans_inv_R_not_RT, wrong_on_floats(
        "with R^T where you used R", lists=False)),
    "trans_inv without the minus sign": ("trans_inv", m.trans_inv_no_minus, wrong_on_floats(
        "the minus sign is missing")),
    "trans_inv with -p": ("trans_inv", m.trans_inv_unrotated, {
        **wrong_on_floats("your translation is -p"),
        # on T_sb, -p and R^T p are the same vector: both mistakes are named there
        "slide examples": "fits more than one mistake"}),
    "trans_inv returns T": ("trans_inv", m.trans_inv_returns_T, wrong_on_floats(T_ITSELF)),
    "trans_inv modifies its input": ("trans_inv", m.trans_inv_in_place, {
        "input not modified": "the call changed its input T in place"}),
    "to_homogeneous prepends the 1": ("to_homogeneous", m.to_homogeneous_prepends, {
        "slide examples": "your 1 is the first entry", "2-D points": "your 1 is the first entry",
        "3-D points": "your 1 is the first entry", "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS}),
    "from_homogeneous does not divide by w": ("from_homogeneous", m.from_homogeneous_no_division, {
        "w != 1 (up to scale)": "divide them by w"}),
    "from_homogeneous divides by |w|": ("from_homogeneous", m.from_homogeneous_abs_w, {
        "w != 1 (up to scale)": "divides by |w|"}),
    "from_homogeneous divides by w = 0": ("from_homogeneous", m.from_homogeneous_divides_by_zero, {
        "w = 0": "your result holds inf or nan: it divided by w = 0"}),
    "from_homogeneous raises ZeroDivisionError": ("from_homogeneous", m.from_homogeneous_zero_division_error, {
        "w = 0": "the call raises ZeroDivisionError, and the exercise asks for ValueError"}),
    "from_homogeneous divides in place": ("from_homogeneous", m.from_homogeneous_in_place, {
        "input not modified": "the call changed its input xh in place"}),
    "transform_point forgets p": ("transform_point", m.transform_point_no_translation, wrong_on_floats(
        "translation p is missing")),
    "transform_point keeps the homogeneous 1": ("transform_point", m.transform_point_homogeneous, {
        **wrong_on_floats("homogeneous 4-vector"),
        "input not modified": "one entry too many"}),
    "transform_point keeps integers": ("transform_point", m.transform_point_keeps_integers, {
        "integer input": "only integer inputs fail (the float version passes): your result is an integer array"}),
    "transform_point uses R^T": ("transform_point", m.transform_point_transposed, {
        # the slides' R_sb and R_sc are symmetric: only random transforms tell R^T from R
        "random": "your result is R^T x + p"}),
    "displace_fixed and displace_body swapped (fixed)": (
        "displace_fixed", m.displace_fixed_swapped,
        wrong_on_floats("T multiplies from the left", "pure rotation and pure translation")),
    "displace_fixed and displace_body swapped (body)": (
        "displace_body", m.displace_body_swapped,
        wrong_on_floats("T multiplies from the right", "pure rotation and pure translation")),
    "displace_fixed keeps integers": ("displace_fixed", m.displace_fixed_keeps_integers, {
        "integer input": "only integer inputs fail"}),
    "worked numbers in degrees": ("worked_numbers", m.worked_numbers_degrees, {
        "T_sb_fixed": "your T turns by 90 radians", "T_sb_body": "your T turns by 90 radians"}),
    "worked numbers without the inverse": ("worked_numbers", m.worked_numbers_no_inverse, {
        "T_cb": "this is T_bc itself"}),
    "worked numbers with Rot Trans": ("worked_numbers", m.worked_numbers_rotate_translation, {
        "T_sb_fixed": "rotates the translation too", "T_sb_body": "rotates the translation too"}),
    "worked numbers with T_bc = T_sc^-1 T_sb": ("worked_numbers", m.worked_numbers_unchained, {
        "T_bc": "this is T_cb = T_sc^-1 T_sb"}),
    "worked numbers with T_bc = T_sc T_sb^-1": ("worked_numbers", m.worked_numbers_wrong_order, {
        "T_bc": "whose subscripts do not chain"}),
    "axis_angle not divided by 2 sin theta": ("axis_angle", m.axis_angle_not_halved, wrong_on_floats(
        NOT_HALVED, "tiny theta")),
    "worked numbers with -p_bc": ("worked_numbers", m.worked_numbers_minus_p, {"T_cb": "your position is -p_bc"}),
    "rodrigues subtracting the last term": ("rodrigues", m.rodrigues_minus_square, wrong_on_floats(
        "subtracts the last term", "theta = pi")),
    "rodrigues converts theta to degrees": ("rodrigues", m.rodrigues_converts_to_degrees, wrong_on_floats(
        "theta converted to degrees", "theta = pi")),
    "rodrigues truncating integers": ("rodrigues", m.rodrigues_truncates_integers, {
        "integer input": "depends on the type of its input"}),
    "axis_angle returns the zero axis at R = I": ("axis_angle", m.axis_angle_zero_axis_at_identity, {
        "R = I": "yours is the zero vector"}),
    "axis_angle returns a negative theta": ("axis_angle", m.axis_angle_negative_angle, {
        **{g.name: NEGATIVE for g in SPECS["axis_angle"].groups if g.name not in ("R = I", "input not modified")},
        "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS}),
    "axis_angle not divided by sin theta": ("axis_angle", m.axis_angle_not_divided, wrong_on_floats(
        NOT_DIVIDED, "tiny theta")),
    "axis_angle with only the general formula (acos)": ("axis_angle", m.axis_angle_general_acos_only, {
        "theta = pi about x": ZERO_AXIS, "theta = pi about y": ZERO_AXIS, "theta = pi about z": ZERO_AXIS,
        "theta = pi about other axes": ZERO_AXIS, "tiny theta": ACOS_THETA_OFF, "theta just below pi": ACOS_NORM}),
    "log3 in Python floats, no branches": ("log3", m.log3_general_python_floats, {
        "R = I": "the call divides by zero (ZeroDivisionError", "theta = pi about x": ZERO_DIVISION_AT_PI,
        "theta = pi about y": ZERO_DIVISION_AT_PI, "theta = pi about z": ZERO_DIVISION_AT_PI,
        "theta = pi about other axes": ZERO_DIVISION_AT_PI, "theta just below pi": GENERAL_AXIS}),
    "log3 as omega_hat omega_hat^T theta": ("log3", m.log3_outer_product, {
        **{g.name: NOT_SKEW for g in SPECS["log3"].groups if g.name not in ("R = I", "input not modified")},
        "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS}),
    "rp_to_trans with R^T": ("rp_to_trans", m.rp_to_trans_R_transposed, {
        # the slides' R_sa, R_sb, R_sc are symmetric: only random rotations tell R^T from R
        "random": "your top-left block is R^T", "integer input": NOT_INTEGERS}),
    "trans_to_rp returns R^T": ("trans_to_rp", m.trans_to_rp_transposed_R, {"random": "this R is the transpose"}),
    "trans_to_rp reads p from the bottom row": ("trans_to_rp", m.trans_to_rp_bottom_row, wrong_on_floats(
        "this p is the bottom row of T")),
    "trans_inv with the block R": ("trans_inv", m.trans_inv_block_not_transposed, wrong_on_floats(
        "your rotation block is R", lists=False)),
    "trans_inv with -R p": ("trans_inv", m.trans_inv_translation_with_R, wrong_on_floats(
        "your translation is -R p", lists=False)),
    "trans_inv with a bottom row of zeros": ("trans_inv", m.trans_inv_bottom_row_zero, wrong_on_floats(
        BOTTOM_ROW, "T = I")),
    "to_homogeneous appends 0": ("to_homogeneous", m.to_homogeneous_appends_zero, {
        "slide examples": "your last entry is 0", "2-D points": "your last entry is 0",
        "3-D points": "your last entry is 0", "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS}),
    "from_homogeneous multiplies by w": ("from_homogeneous", m.from_homogeneous_multiplies, {
        "w != 1 (up to scale)": "your result multiplies by w"}),
    "from_homogeneous returns a value at w = 0": ("from_homogeneous", m.from_homogeneous_drops_w_at_zero, {
        "w = 0": "no Euclidean coordinates, so no value is right"}),
    "from_homogeneous divides an integer array in place": (
        "from_homogeneous", m.from_homogeneous_divides_integers_in_place, {
            "integer input": "only integer inputs fail (the float version passes): with integer inputs the call raises"}),
    "transform_point applies T^-1": ("transform_point", m.transform_point_inverse, wrong_on_floats(
        "T^-1 applied to x", lists=False)),
    "transform_point without the rotation": (
        "transform_point", m.transform_point_no_rotation, wrong_on_floats("the rotation is missing")),
    "transform_point rotates p too": ("transform_point", m.transform_point_rotates_p, wrong_on_floats(
        "your result is R (x + p)")),
    # ---------------------------------------------------------------- notebook 5
    "vec_to_se3 reads V as (v, omega)": ("vec_to_se3", m.vec_to_se3_wrong_order, {
        "slide examples": READ_AS_V_OMEGA, "random": READ_AS_V_OMEGA, "omega = 0 (a pure translation)": ORDER,
        "v = 0 (a pure rotation)": ORDER, "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS}),
    "vec_to_se3 with [omega]^T": ("vec_to_se3", m.vec_to_se3_transposed_omega, wrong_on_floats(
        "[omega]^T = -[omega]", "v = 0 (a pure rotation)")),
    "vec_to_se3 with the bottom row of a transform": ("vec_to_se3", m.vec_to_se3_bottom_one, {
        "slide examples": "[V] is in se(3), not SE(3)", "random": "[V] is in se(3), not SE(3)",
        "omega = 0 (a pure translation)": "[V] is in se(3), not SE(3)", "v = 0 (a pure rotation)": "[V] is in se(3)",
        "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS}),
    "se3_to_vec returns (v, omega)": ("se3_to_vec", m.se3_to_vec_wrong_order, wrong_on_floats(
        ORDER, "omega = 0 (a pure translation)")),
    "se3_to_vec reads above the diagonal": ("se3_to_vec", m.se3_to_vec_above_diagonal, wrong_on_floats(
        "your omega is -omega")),
    "adjoint with R [p]": ("adjoint", m.adjoint_R_p, wrong_on_floats(
        # (not "R = I": there R [p] = [p] R, and not p = 0)
        "your lower-left block is R [p]")),
    "adjoint with ([p] R)^T": ("adjoint", m.adjoint_pR_transposed, wrong_on_floats(
        "([p] R)^T", "R = I (a pure translation)")),
    "adjoint of twists written (v, omega)": ("adjoint", m.adjoint_v_omega, wrong_on_floats(
        "in the top-right block", "R = I (a pure translation)")),
    "adjoint with R^T": ("adjoint", m.adjoint_R_transposed, wrong_on_floats(
        "your diagonal blocks are R^T", "p = 0 (a pure rotation)")),
    "adjoint of T^-1": ("adjoint", m.adjoint_of_the_inverse, {
        "slide examples": "this is Ad_(T^-1)", "random": "this is Ad_(T^-1)", "p = 0 (a pure rotation)": "Ad_(T^-1)",
        "R = I (a pure translation)": "this is Ad_(T^-1)", "integer input": NOT_INTEGERS,
        "lists and tuples": NOT_LISTS}),
    "twist_in_space with Ad_(T_sb^-1)": ("twist_in_space", m.twist_in_space_inverse, {
        "slide examples": "this is Ad_(T_sb^-1) V_b", "random": "this is Ad_(T_sb^-1) V_b",
        "v_b = 0 (a pure rotation)": "this is Ad_(T_sb^-1) V_b", "R_sb = I (a pure translation)": "Ad_(T_sb^-1) V_b",
        "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS}),
    "twist_in_space reads V_b as (v, omega)": (
        "twist_in_space", m.twist_in_space_wrong_order,
        wrong_on_floats("you read V_b as (v, omega)", "T_sb = I", "v_b = 0 (a pure rotation)",
                        "R_sb = I (a pure translation)")),
    "twist_in_space without p x omega": ("twist_in_space", m.twist_in_space_no_p, {
        **wrong_on_floats("is missing", "v_b = 0 (a pure rotation)", "R_sb = I (a pure translation)"),
        "random": "the term [p] R omega_b = p x (R omega_b) is missing"}),
    # ---------------------------------------------------------------- notebook 6
    "screw_to_axis with s_hat x q": ("screw_to_axis", m.screw_to_axis_cross_sign, wrong_on_floats(
        "the sign of the cross product", "h = 0 (a pure rotation)")),
    "screw_to_axis without the pitch": ("screw_to_axis", m.screw_to_axis_no_pitch, wrong_on_floats(
        "the pitch term h s_hat is missing")),
    "screw_to_axis with the formula at h = inf": ("screw_to_axis", m.screw_to_axis_formula_at_infinity, {
        "h = infinity (a pure translation)": "inf * 0 = nan"}),
    "exp6 with a wrong sign in G": ("exp6", m.exp6_G_minus_sign, wrong_on_floats(
        G_SIGN, "h = 0 (a pure rotation)", "theta = pi", "theta > pi", "tiny theta")),
    "exp6 without G": ("exp6", m.exp6_translation_without_G, wrong_on_floats(
        "your translation is v theta", "h = 0 (a pure rotation)", "theta = pi", "theta > pi", "tiny theta")),
    "exp6 with G applied to v theta": ("exp6", m.exp6_not_divided, {
        "slide examples": "G(theta) (v theta)", "random": "G(theta) (v theta)", "h = 0 (a pure rotation)": "(v theta)",
        "theta = pi": "G(theta) (v theta)", "theta > pi": "G(theta) (v theta)", "integer input": NOT_INTEGERS,
        "lists and tuples": NOT_LISTS, "tiny theta": "G(theta) (v theta)"}),
    "exp6 with a threshold (NearZero)": ("exp6", m.exp6_threshold, {"tiny theta": DROPPED_ROTATION}),
    "exp6 divides by theta = 0": ("exp6", m.exp6_divides_by_zero, {
        "omega = 0 (a pure translation)": "theta = ||omega|| = 0 and dividing by it is 0/0",
        "[S] theta = 0": "e^0 = I", "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS}),
    "log6 by subtraction, no case for R = I": ("log6", m.log6_by_subtraction, {
        "R = I (a pure translation)": LOG6_NAN, "T = I": LOG6_NAN, "integer input": NOT_INTEGERS}),
    "log6 with a threshold (NearZero)": ("log6", m.log6_threshold, {"tiny theta": SNAPPED_TRANSLATION}),
    "log6 as Modern Robotics' MatrixLog6": ("log6", m.log6_modern_robotics, {
        "theta = pi about other axes": LOG3_PI_SKIPPED, "tiny theta": SNAPPED_TRANSLATION,
        "theta just below pi": LOG3_DIGITS}),
    "log6 on a log3 snapping with np.isclose": ("log6", m.log6_on_a_snapping_log3, {
        "theta near pi": LOG6_SNAPPED_PI, "theta just below pi": LOG6_SNAPPED_PI}),
    "log6 with v theta = p": ("log6", m.log6_translation_p, {
        **wrong_on_floats(P_ONLY, "theta = pi about x, y, z", "theta = pi about other axes", "theta near pi",
                          "theta just below pi"),
        "tiny theta": "If a test like theta < eps chose the pure-translation branch"}),
    "log6 returns v, not v theta": ("log6", m.log6_not_times_theta, wrong_on_floats(
        "not v theta", "theta = pi about x, y, z", "theta = pi about other axes", "theta near pi",
        "tiny theta", "theta just below pi")),
    "log6 with + [omega] / 2": ("log6", m.log6_half_sign, {
        "slide examples": "the sign of the [omega_hat] / 2 term", "random": "the sign of the [omega_hat] / 2 term",
        "theta = pi about x, y, z": "[omega_hat] / 2", "theta = pi about other axes": "[omega_hat] / 2",
        "theta near pi": "[omega_hat] / 2", "integer input": NOT_INTEGERS, "lists and tuples": NOT_LISTS,
        "tiny theta": "[omega_hat] / 2", "theta just below pi": "[omega_hat] / 2"}),
    "screw_bc in the wrong frames": ("screw_bc", m.screw_bc_frames_swapped, {
        "S_theta_b": "this is S_s theta, the screw in the fixed frame",
        "S_theta_s": "this is S_b theta, the screw in the body frame", "T_half": RIGHT_STEP}),
    "screw_bc from {c} to {b}": ("screw_bc", m.screw_bc_reversed, {
        "S_theta_b": "this takes {c} to {b}", "T_half": RIGHT_STEP}),
    "screw_bc with p and R interpolated apart": ("screw_bc", m.screw_bc_separate_interpolation, {
        "T_half": "this is the separate interpolation of p and R"}),
    "grasp_pose with x_G, y_G, z_G as rows": ("grasp_pose", m.grasp_pose_rows, {
        "X_OG": "your rotation block is R_OG^T", "X_WG": RIGHT_STEP}),
    "grasp_pose left-handed": ("grasp_pose", m.grasp_pose_left_handed, {
        "X_OG": "the frame is left-handed", "X_WG": RIGHT_STEP}),
    "grasp_pose composed in the wrong order": ("grasp_pose", m.grasp_pose_wrong_order, {
        "X_WG": "this is X_OG X_WO, the factors in the wrong order"}),
}


@pytest.mark.parametrize("mutant", list(MUTANTS))
def test_each_mutant_loses_exactly_the_groups_that_should_catch_it_with_its_diagnosis(mutant):
    function, implementation, expected = MUTANTS[mutant]
    result = grade(with_mutant(function, implementation), names={function})[function]
    assert failing(result) == set(expected)
    for group in result.groups:
        if not group.passed:
            assert expected[group.group] in group.failure.hint, (group.name, group.failure.hint)
    assert result.score == RUBRIC.function_points(function) - sum(
        RUBRIC.weight(function, g).points for g in expected
    )


#: Every diagnosis the judges give (a phrase of its text), and so a mutant that must receive it.
DIAGNOSES = [
    NOT_INTEGERS, NOT_LISTS, "your result is an integer array", "the call raises AttributeError",
    "the call changed its input", "not a 1-D vector", "one entry too many",
    "[omega]^T", "-omega", "(1 + cos theta)", "theta converted from degrees", "not squared",
    "w = unskew(W) itself as the axis", "this is R^T", "0/0 = nan", "e^0 is the identity, not the zero matrix",
    "your result is exactly I",
    "the result holds NaN: at R = I", "theta = 0 is the answer for R = I", BRANCH_SKIPPED, ACOS_THETA_OFF, ACOS_NORM,
    WRONG_SIGN, GENERAL_AXIS, SNAPPED_PI, SNAPPED_ZERO, ACOS_LOG3, TWO_CAUSES_OF_ZERO, NAN_AT_PI, ZERO_AT_PI,
    R33_FORMULA, "the call divides by zero (ZeroDivisionError", "rounds to exactly 1 here, so acos gives theta = 0",
    LOG_OF_RT, "not the vector omega_hat theta", DEGREES, BEYOND_PI,
    "your theta is acos((tr R - 1)/2)", "where np.arccos gives nan", "this is pi - theta",
    "sin(theta) = 0 both at theta = 0 (R = I) and at theta = pi",
    "this is T^T", "with R^T where you used R", "the minus sign is missing", "your translation is -p",
    "fits more than one mistake", T_ITSELF, "your 1 is the first entry", "divide them by w", "divides by |w|",
    "it divided by w = 0", "raises ZeroDivisionError, and the exercise asks for ValueError",
    "translation p is missing", "homogeneous 4-vector", "your result is R^T x + p",
    "T multiplies from the left", "T multiplies from the right", "your T turns by 90 radians", "this is T_bc itself",
    "rotates the translation too", "this is T_cb = T_sc^-1 T_sb", "your position is -p_bc",
    "subtracts the last term", "theta converted to degrees", "depends on the type of its input",
    "yours is the zero vector", NEGATIVE, NOT_DIVIDED, ZERO_AXIS, ZERO_DIVISION_AT_PI, NOT_SKEW,
    "your top-left block is R^T", "this R is the transpose", "this p is the bottom row of T",
    "your rotation block is R", "your translation is -R p", BOTTOM_ROW, "your last entry is 0",
    "your result multiplies by w", "no Euclidean coordinates, so no value is right",
    "with integer inputs the call raises", "T^-1 applied to x", "the rotation is missing", "your result is R (x + p)",
    "the result must have shape (3, 3)", NOT_HALVED, "whose subscripts do not chain",
    # the second assignment
    READ_AS_V_OMEGA, ORDER, "[omega]^T = -[omega]", "[V] is in se(3), not SE(3)", "your omega is -omega",
    "your lower-left block is R [p]", "([p] R)^T", "in the top-right block", "your diagonal blocks are R^T",
    "this is Ad_(T^-1)", "this is Ad_(T_sb^-1) V_b", "you read V_b as (v, omega)",
    "the term [p] R omega_b = p x (R omega_b) is missing", "the sign of the cross product",
    "the pitch term h s_hat is missing", "inf * 0 = nan", G_SIGN, "your translation is v theta", "G(theta) (v theta)",
    "theta = ||omega|| = 0 and dividing by it is 0/0", "e^0 = I", LOG6_NAN, SNAPPED_TRANSLATION, LOG3_PI_SKIPPED,
    LOG3_DIGITS, P_ONLY, "If a test like theta < eps chose the pure-translation branch", "not v theta",
    "the sign of the [omega_hat] / 2 term", "this is S_s theta, the screw in the fixed frame",
    "this is S_b theta, the screw in the body frame", "this takes {c} to {b}", RIGHT_STEP,
    "this is the separate interpolation of p and R", "your rotation block is R_OG^T", "the frame is left-handed",
    "this is X_OG X_WO, the factors in the wrong order", DROPPED_ROTATION, LOG6_SNAPPED_PI,
]


@pytest.mark.parametrize("diagnosis", DIAGNOSES)
def test_every_diagnosis_has_a_mutant_that_must_receive_it(diagnosis):
    assert any(diagnosis in phrase for _, _, expected in MUTANTS.values() for phrase in expected.values())


def test_a_mistake_no_diagnosis_fits_gets_the_groups_hint():
    def rodrigues_always_identity(omega_hat, theta):
        return np.eye(3)

    result = grade(with_mutant("rodrigues", rodrigues_always_identity), names={"rodrigues"})["rodrigues"]
    slide = next(g for g in result.groups if g.group == "slide examples")
    assert slide.failure.hint == SPECS["rodrigues"].group("slide examples").hint


def test_the_issue_cases_no_longer_name_a_cause_the_student_does_not_have():
    """The mistakes of the issue each get a hint that fits the value they returned, and not the old one."""
    hints = {}
    for mutant in ("log3 as Modern Robotics' MatrixLog3", "log3 with only the general formula (acos)",
                   "log3 snapping with np.isclose(tr R, -1)", "trans_to_rp returns a (3, 1) column",
                   "transform_point keeps integers", "skew transposed", "worked numbers in degrees"):
        function, implementation, _ = MUTANTS[mutant]
        result = grade(with_mutant(function, implementation), names={function})[function]
        hints[mutant] = {g.group: g.failure.hint for g in result.groups if not g.passed}
    # the theta = pi branch is there; rounding made the exact test miss it
    assert "divide" not in hints["log3 as Modern Robotics' MatrixLog3"]["theta = pi about other axes"]
    # no theta = pi branch at all: the zero log, not a division by zero in the r33 formula
    assert "r33" not in hints["log3 with only the general formula (acos)"]["theta = pi about x"]
    # atan2 and the symmetric part, snapping by np.isclose: not told about acos
    assert "acos" not in hints["log3 snapping with np.isclose(tr R, -1)"]["theta near pi"]
    assert "changed its input" not in hints["trans_to_rp returns a (3, 1) column"]["input not modified"]
    assert "T^-1" not in hints["transform_point keeps integers"]["integer input"]
    assert "convert" not in hints["skew transposed"]["integer input"]
    assert hints["worked numbers in degrees"]["T_sb_fixed"] != SPECS["worked_numbers"].group("T_sb_fixed").hint


def test_every_graded_function_has_a_mutant_and_every_mutant_a_graded_function():
    """A function added to the cases without a classic mistake of its own would be graded on trust."""
    assert {function for function, _, _ in MUTANTS.values()} == set(SPECS)


@pytest.mark.parametrize("mutant", [name for name, (function, _, _) in MUTANTS.items()
                                    if SPECS[function].assignment == "velocities_and_screws"
                                    and SPECS[function].kind == "function"])
def test_the_second_assignments_diagnoses_name_the_section_to_reread(mutant):
    """The notebooks promise it: a hint says what the result shows and which section to reread."""
    function, implementation, _ = MUTANTS[mutant]
    result = grade(with_mutant(function, implementation), names={function})[function]
    for group in result.groups:
        if not group.passed and group.group not in ("integer input", "lists and tuples"):  # those: "as on floats"
            assert "section" in group.failure.hint or "Exercise" in group.failure.hint, (group.group, group.failure.hint)
