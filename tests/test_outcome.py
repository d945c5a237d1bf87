"""Results become plain data before anyone judges them: lying objects, subclasses and NaN fail clearly."""

from __future__ import annotations

import numpy as np
import pytest

import rigidbody as rb
from autograder.cases import SPECS
from autograder.engine import grade_spec
from autograder.inprocess import InProcessRunner
from autograder.outcome import Opaque, to_plain
from autograder.rubric import load
from tests.implementations import slides

pytestmark = pytest.mark.filterwarnings("ignore:the matrix subclass:PendingDeprecationWarning")


class LyingEq:
    """Claims to equal everything."""

    def __eq__(self, other):
        return True

    __hash__ = object.__hash__


class LyingArray:
    """Turns into the right answer only when numpy asks."""

    def __init__(self, value):
        self.value = value

    def __array__(self, dtype=None, copy=None):
        return np.asarray(self.value)


class Sub(np.ndarray):
    def __eq__(self, other):
        return np.ones(np.shape(other), bool)


class FloatLiar(float):
    def __sub__(self, other):
        return 0.0


@pytest.mark.parametrize(
    "value, description",
    [
        (LyingEq(), "LyingEq"),
        (LyingArray(np.eye(3)), "LyingArray"),
        (np.eye(3).view(Sub), "subclass of numpy.ndarray"),
        (np.matrix(np.eye(3)), "numpy.matrix"),
        (FloatLiar(1.0), "FloatLiar"),
        ("log3", "a str"),
        (np.array([object()]), "dtype object"),
        (np.zeros(20000), "too large"),
    ],
)
def test_anything_but_plain_data_becomes_opaque(value, description):
    plain = to_plain(value)
    assert isinstance(plain, Opaque)
    assert description in plain.description


def test_plain_data_is_copied_not_shared():
    array = np.eye(3)
    plain = to_plain([array, (1, 2.5, np.float64(3))])
    assert plain[0] is not array and np.array_equal(plain[0], array)
    assert plain[1] == (1, 2.5, 3.0) and type(plain[1][2]) is float


def _grade(func, name="log3"):
    return grade_spec(SPECS[name], InProcessRunner(func), load(), seed=1)


@pytest.mark.parametrize(
    "wrap, says",
    [
        (lambda W: LyingEq(), "got a tests.test_outcome.LyingEq"),
        (lambda W: LyingArray(W), "got a tests.test_outcome.LyingArray"),
        (lambda W: W.view(Sub), "subclass of numpy.ndarray"),
        (lambda W: W.tolist(), "got a list of 3 items (wrap it with np.array(...))"),
        (lambda W: W * np.nan, "NaN or infinity"),
        (lambda W: W.astype(np.float32)[:2], "shape (3, 3), got shape (2, 3)"),
    ],
)
def test_lying_or_wrong_results_fail_with_a_message_that_says_what_came_back(wrap, says):
    result = _grade(lambda R: wrap(slides.log3(R)))
    assert result.score == 0 or all(not g.passed for g in result.groups if g.name != "log3: input not modified")
    slide = next(g for g in result.groups if g.group == "slide examples")
    assert not slide.passed
    assert says in slide.failure.reason


def test_monkeypatching_numpy_in_the_student_code_does_not_change_the_verdict(monkeypatch):
    """The judges' comparisons do not go through np.allclose or np.testing."""
    monkeypatch.setattr(np, "allclose", lambda *a, **k: True)
    monkeypatch.setattr(np.testing, "assert_allclose", lambda *a, **k: None)
    monkeypatch.setattr(np, "max", lambda *a, **k: 0.0)  # the judges' distance is bound before students run
    result = _grade(lambda R: np.zeros((3, 3)) + 1.0)
    assert [g.group for g in result.groups if g.passed] == ["input not modified"]  # it does not modify R


def test_a_correct_function_is_not_fooled_into_failing_by_integer_results_of_numpy_scalars():
    result = _grade(lambda R: (slides.axis_angle(R)[0], np.float64(slides.axis_angle(R)[1])), "axis_angle")
    assert all(g.passed for g in result.groups if not g.hidden)
    assert rb  # the reference is imported by the grader, never by the student code above
