"""The grading cases as data: every function of the DESIGN table, named groups, reproducible seeds."""

from __future__ import annotations

import math

import numpy as np
import pytest

import rigidbody as rb
from autograder.cases import SPECS, spec
from autograder.model import group_rng
from autograder.outcome import to_plain

DESIGN_FUNCTIONS = [
    "skew", "unskew", "rodrigues", "exp3", "axis_angle", "log3", "rotation_angle", "rp_to_trans", "trans_to_rp",
    "trans_inv", "to_homogeneous", "from_homogeneous", "transform_point", "displace_fixed", "displace_body",
    # the second assignment (Chapter 3 continued: velocities, twists, screw motions)
    "vec_to_se3", "se3_to_vec", "adjoint", "twist_in_space", "screw_to_axis", "exp6", "log6",
]
WORKED_VALUES = {"worked_numbers", "screw_bc", "grasp_pose"}


def test_every_function_of_the_design_table_is_graded():
    assert [name for name in SPECS if name in DESIGN_FUNCTIONS] == DESIGN_FUNCTIONS
    assert set(SPECS) == set(DESIGN_FUNCTIONS) | WORKED_VALUES
    assert {name for name, s in SPECS.items() if s.kind == "values"} == WORKED_VALUES


def test_each_assignment_has_its_own_specs_in_the_order_of_its_notebooks():
    from autograder.cases import specs_of

    first, second = specs_of("matrix_logarithm"), specs_of("velocities_and_screws")
    assert list(first)[-1] == "worked_numbers" and list(second)[0] == "vec_to_se3"
    assert set(first) | set(second) == set(SPECS) and not set(first) & set(second)
    assert {s.notebook for s in second.values()} == {"05_velocities_and_twists", "06_screw_motions"}


def test_the_screw_cases_hold_the_lectures_special_cases():
    import math as _math

    screw = spec("screw_to_axis")
    (finite, *_) = screw.group("h = infinity (a pure translation)").make(group_rng(0, "screw_to_axis", "h"))
    assert finite.args[2] == _math.inf and np.array_equal(finite.expected[:3], np.zeros(3))
    (translation, *_) = spec("exp6").group("omega = 0 (a pure translation)").make(group_rng(0, "exp6", "x"))
    assert not np.any(translation.args[0][:3, :3]) and np.any(translation.args[0][:3, 3])
    log6 = spec("log6")
    pis = log6.group("theta = pi about other axes").make(group_rng(0, "log6", "pi"))
    assert {float(np.trace(c.args[0][:3, :3])) + 1 for c in pis if "computed" in c.label} == \
        {2 ** -52, -(2 ** -52), -4 * 2 ** -52}
    assert pis[-1].probe and not any(c.probe for c in pis[:-1])
    tiny = log6.group("tiny theta").make(group_rng(0, "log6", "tiny theta"))
    assert min(c.truth["theta"] for c in tiny) <= 1e-12 and log6.group("tiny theta").hidden


@pytest.mark.parametrize("name", list(SPECS))
def test_each_spec_has_slide_examples_named_groups_and_hints(name):
    s = SPECS[name]
    kinds = {g.kind for g in s.groups}
    assert "slide" in kinds
    for g in s.groups:
        assert g.hint, f"{name}: {g.name} has no hint"
        assert g.kind in {"slide", "random", "edge", "robustness"}
        assert g.hidden == (g.kind == "robustness")
    if s.kind == "function":
        assert {"integer input", "lists and tuples", "input not modified"} <= {g.name for g in s.groups}
        assert "random" in kinds


@pytest.mark.parametrize("name", list(SPECS))
def test_cases_are_reproducible_from_the_seed_and_differ_between_seeds(name):
    s = SPECS[name]
    for g in s.groups:
        a = g.make(group_rng(5, name, g.name))
        b = g.make(group_rng(5, name, g.name))
        assert len(a) == len(b) > 0
        for x, y in zip(a, b):
            assert x.label == y.label
            for u, v in zip(x.args, y.args):
                assert np.array_equal(np.asarray(u), np.asarray(v))
        if g.kind == "random":
            c = g.make(group_rng(6, name, g.name))
            assert not all(np.array_equal(np.asarray(x.args[0]), np.asarray(y.args[0])) for x, y in zip(a, c))


@pytest.mark.parametrize("name", [n for n, s in SPECS.items() if s.kind == "function"])
def test_inputs_are_plain_data(name):
    for g in SPECS[name].groups:
        for case in g.make(group_rng(1, name, g.name)):
            for arg in case.args:
                plain = to_plain(arg)
                assert type(plain) is type(arg) or isinstance(arg, float)


def test_the_edge_cases_of_the_slides_are_there():
    log3 = spec("log3")
    case, probe = log3.group("theta = pi about x").make(group_rng(0, "log3", "theta = pi about x"))
    assert probe.probe and not case.probe  # Rot((1, 2, 2)/3, pi), for the diagnosis only
    R = case.args[0]
    assert R[2, 2] == -1.0 and np.array_equal(R, np.diag([1.0, -1.0, -1.0]))
    (identity,) = log3.group("R = I").make(group_rng(0, "log3", "R = I"))
    assert np.array_equal(identity.args[0], np.eye(3))
    ints = log3.group("integer input").make(group_rng(0, "log3", "integer input"))
    assert all(case.args[0].dtype == np.int64 for case in ints if not case.probe)
    assert all(case.args[0].dtype == np.float64 for case in ints if case.probe)  # the float twins
    lists = log3.group("lists and tuples").make(group_rng(0, "log3", "lists and tuples"))
    assert {type(case.args[0]) for case in lists if not case.probe} == {list, tuple}


def test_random_rotations_stay_away_from_0_and_pi_and_fixed_cases_hold_the_ends():
    from autograder.cases.logarithm import RANDOM_GAP

    for seed in (3, 4):
        cases = spec("axis_angle").group("random").make(group_rng(seed, "axis_angle", "random"))
        thetas = [rb.axis_angle(c.args[0])[1] for c in cases]
        assert RANDOM_GAP * (1 - 1e-12) <= min(thetas) and max(thetas) <= math.pi - RANDOM_GAP * (1 - 1e-12)
        # one fixed rotation at each end of the random range, the same for every seed
        assert [c.label for c in cases[-2:]] == [c.label for c in spec("axis_angle").group("random").make(
            group_rng(seed + 10, "axis_angle", "random"))[-2:]]
        assert sorted(abs(t - math.pi / 2) for t in thetas)[-1] == pytest.approx(math.pi / 2 - RANDOM_GAP)


def test_the_ladders_near_0_and_pi_are_fixed_and_reach_1e_12():
    for name in ("theta near pi", "tiny theta", "theta just below pi"):
        a = spec("axis_angle").group(name).make(group_rng(1, "axis_angle", name))
        b = spec("axis_angle").group(name).make(group_rng(2, "axis_angle", name))
        assert [x.label for x in a] == [x.label for x in b]
        assert all(np.array_equal(x.args[0], y.args[0]) for x, y in zip(a, b))
    near = spec("axis_angle").group("theta near pi").make(group_rng(3, "axis_angle", "theta near pi"))
    assert sorted(math.pi - c.truth["theta"] for c in near) == pytest.approx([1e-3, 2e-3, 5e-3, 1e-2])
    below = spec("axis_angle").group("theta just below pi").make(group_rng(3, "axis_angle", "theta just below pi"))
    gaps = sorted(math.pi - c.truth["theta"] for c in below)
    assert gaps[0] < 1e-11 and gaps[-1] <= 1.0001e-4
    tiny = spec("log3").group("tiny theta").make(group_rng(3, "log3", "tiny theta"))
    assert min(c.truth["theta"] for c in tiny) <= 1e-12


def test_rotations_by_pi_whose_trace_rounds_either_way_are_fixed_cases():
    cases = spec("log3").group("theta = pi about other axes").make(group_rng(9, "log3", "theta = pi about other axes"))
    traces = {float(np.trace(c.args[0])) + 1 for c in cases if "computed" in c.label}
    assert traces == {2 ** -52, -(2 ** -52), -4 * 2 ** -52}  # -1 + 2.2e-16, -1 - 2.2e-16, -1 - 8.9e-16
    assert any(c.probe for c in cases) and not any(c.probe for c in cases[:-1])


def test_unknown_names_get_a_clear_error():
    with pytest.raises(KeyError, match="no graded function named 'log4'; the graded names are: skew"):
        spec("log4")
