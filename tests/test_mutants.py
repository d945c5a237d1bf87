"""The grading core against a corpus of wrong implementations, one classic mistake each.

Every mutant (``tests/mutants.py``) must lose the points of exactly the
groups its verdict names, each with the diagnosis that names its mistake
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

#: mistake -> (function, implementation, {group that must fail: a phrase its hint must hold}).
MUTANTS = m.corpus()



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
    m.NOT_INTEGERS, m.NOT_LISTS, "your result is an integer array", "the call raises AttributeError",
    "the call changed its input", "not a 1-D vector", "one entry too many", "[omega]^T", "-omega",
    "(1 + cos theta)", "theta converted from degrees", "not squared", "w = unskew(W) itself as the axis",
    "this is R^T", "0/0 = nan", "e^0 is the identity, not the zero matrix", "your result is exactly I",
    "the result holds NaN: at R = I", "theta = 0 is the answer for R = I", m.BRANCH_SKIPPED, m.ACOS_THETA_OFF,
    m.ACOS_NORM, m.WRONG_SIGN, m.GENERAL_AXIS, m.SNAPPED_PI, m.SNAPPED_ZERO, m.ACOS_LOG3,
    m.TWO_CAUSES_OF_ZERO, m.NAN_AT_PI, m.ZERO_AT_PI, m.R33_FORMULA,
    "the call divides by zero (ZeroDivisionError", "rounds to exactly 1 here, so acos gives theta = 0",
    m.LOG_OF_RT, "not the vector omega_hat theta", m.DEGREES, m.BEYOND_PI, "your theta is acos((tr R - 1)/2)",
    "where np.arccos gives nan", "this is pi - theta",
    "sin(theta) = 0 both at theta = 0 (R = I) and at theta = pi", "this is T^T", "with R^T where you used R",
    "the minus sign is missing", "your translation is -p", "fits more than one mistake", m.T_ITSELF,
    "your 1 is the first entry", "divide them by w", "divides by |w|", "it divided by w = 0",
    "raises ZeroDivisionError, and the exercise asks for ValueError", "translation p is missing",
    "homogeneous 4-vector", "your result is R^T x + p", "T multiplies from the left",
    "T multiplies from the right", "your T turns by 90 radians", "this is T_bc itself",
    "rotates the translation too", "this is T_cb = T_sc^-1 T_sb", "your position is -p_bc",
    "subtracts the last term", "theta converted to degrees", "depends on the type of its input",
    "yours is the zero vector", m.NEGATIVE, m.NOT_DIVIDED, m.ZERO_AXIS, m.ZERO_DIVISION_AT_PI, m.NOT_SKEW,
    "your top-left block is R^T", "this R is the transpose", "this p is the bottom row of T",
    "your rotation block is R", "your translation is -R p", m.BOTTOM_ROW, "your last entry is 0",
    "your result multiplies by w", "no Euclidean coordinates, so no value is right",
    "with integer inputs the call raises", "T^-1 applied to x", "the rotation is missing",
    "your result is R (x + p)", "the result must have shape (3, 3)", m.NOT_HALVED,
    "whose subscripts do not chain",
    # the second assignment
    m.READ_AS_V_OMEGA, m.ORDER, "[omega]^T = -[omega]", "[V] is in se(3), not SE(3)", "your omega is -omega",
    "your lower-left block is R [p]", "([p] R)^T", "in the top-right block", "your diagonal blocks are R^T",
    "this is Ad_(T^-1)", "this is Ad_(T_sb^-1) V_b", "you read V_b as (v, omega)",
    "the term [p] R omega_b = p x (R omega_b) is missing", "the sign of the cross product",
    "the pitch term h s_hat is missing", "inf * 0 = nan", m.G_SIGN, "your translation is v theta",
    "G(theta) (v theta)", "theta = ||omega|| = 0 and dividing by it is 0/0", "e^0 = I", m.LOG6_NAN,
    m.SNAPPED_TRANSLATION, m.LOG3_PI_SKIPPED, m.LOG3_DIGITS, m.P_ONLY,
    "If a test like theta < eps chose the pure-translation branch", "not v theta",
    "the sign of the [omega_hat] / 2 term", "this is S_s theta, the screw in the fixed frame",
    "this is S_b theta, the screw in the body frame", "this takes {c} to {b}", m.RIGHT_STEP,
    "this is the separate interpolation of p and R", "your rotation block is R_OG^T",
    "the frame is left-handed", "this is X_OG X_WO, the factors in the wrong order", m.DROPPED_ROTATION,
    m.LOG6_SNAPPED_PI,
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
