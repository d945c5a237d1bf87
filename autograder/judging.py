"""Building blocks of the judges: is a result a finite float array of the right shape, how far is it.

Every comparison is made here, with the grader's own numpy, on plain data
(:mod:`autograder.outcome`): never with anything the submission could have
replaced.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Iterable

import numpy as np

from .model import PASS, Verdict
from .outcome import describe

# Bound once, when the grader is imported -- in a notebook that is the locked set-up cell, before any
# student code -- so that a student's later `np.max = ...` or `np.linalg.norm = ...` does not reach
# the judges.  (In the isolated grader the student's code runs in another process anyway.)
_asarray, _abs, _max, _isfinite, _norm = np.asarray, np.abs, np.max, np.isfinite, np.linalg.norm


def float_array(value, shape: tuple[int, ...], what: str = "the result") -> tuple[np.ndarray | None, Verdict]:
    """``(array, PASS)`` when ``value`` is a finite float ndarray of ``shape``, else ``(None, failure)``."""
    if type(value) is not np.ndarray:
        extra = ""
        if isinstance(value, (list, tuple)):
            extra = " (wrap it with np.array(...))"
        return None, Verdict(False, f"{what} should be a numpy.ndarray of shape {shape}, got {describe(value)}{extra}")
    if value.dtype.kind != "f":
        return None, Verdict(
            False,
            f"{what} should be a float array, got dtype {value.dtype}",
            "integer input must give float output: convert it first, e.g. np.asarray(x, dtype=float)",
        )
    if value.shape != shape:
        return None, Verdict(False, f"{what} should have shape {shape}, got shape {value.shape}",
                             shape_hint(what, value.shape, shape))
    if not _isfinite(value).all():
        return None, Verdict(False, f"{what} holds NaN or infinity")
    return value, PASS


def shape_hint(what: str, got: tuple[int, ...], wanted: tuple[int, ...]) -> str:
    """What to do about a result of the wrong shape (the documented shapes are in the exercise)."""
    if len(wanted) == 1 and sorted(got) == [1, wanted[0]]:
        return (f"{what} is a {'column' if got[1] == 1 else 'row'} of shape {got}, not a 1-D vector of shape "
                f"{wanted}: index with a single number (T[:3, 3], not T[:3, 3:]) or use .reshape({wanted[0]})")
    if len(got) == len(wanted) == 1 and got[0] == wanted[0] + 1:
        return f"{what} has one entry too many: shape {got} instead of {wanted} (is the homogeneous 1 still there?)"
    return f"{what} must have shape {wanted}, as the exercise says; yours has shape {got}"


def name_the_mistake(value, right, mistakes, tol: float) -> str:
    """The diagnosis of the mistakes ``(wrong value, hint)`` that ``value`` is (see :func:`is_the_mistake`).

    When two different mistakes give the same value on this input (on T_sb,
    -p and R^T p are the same vector), both are named: naming one would
    assert a cause the value cannot tell.
    """
    hints = []
    for wrong, hint in mistakes:
        if hint not in hints and is_the_mistake(value, wrong, right, tol):
            hints.append(hint)
    if len(hints) > 1:
        return "on this input your result fits more than one mistake: " + "; or ".join(hints)
    return hints[0] if hints else ""


def is_the_mistake(value, wrong, right, tol: float) -> bool:
    """Whether ``value`` equals ``wrong`` (within ``tol``) and ``wrong`` is told apart from ``right``.

    A diagnosis "your result is X" may be given only when X is not also the
    right answer for this case: T_sb is its own inverse, so "this is T^-1 x"
    says nothing on T_sb.
    """
    try:
        return distance(value, wrong) <= tol and distance(wrong, right) > 2 * tol
    except (TypeError, ValueError):
        return False


def citing(where: str) -> Callable[[Callable[..., Verdict]], Callable[..., Verdict]]:
    """A judge's decorator: a failure's hint that names no section (or exercise) of its own ends with ``where``.

    The hints promise the section to reread; a judge whose diagnoses speak of
    one function's formula cites, once, where that function is derived.
    """
    def decorate(judge: Callable[..., Verdict]) -> Callable[..., Verdict]:
        @functools.wraps(judge)
        def judged(case, value, tol: float, *args, **kwargs) -> Verdict:
            verdict = judge(case, value, tol, *args, **kwargs)
            if verdict.ok or not verdict.hint or "section" in verdict.hint or "Exercise" in verdict.hint:
                return verdict
            return Verdict(False, verdict.reason, f"{verdict.hint} ({where})")
        return judged
    return decorate


def within_or_named(value, right, tol: float, mistakes: Callable[[], Iterable[tuple[object, str]]]) -> Verdict:
    """PASS when ``value`` is within ``tol`` of ``right``; else the failure, with the hint that names its mistake.

    ``mistakes()`` gives the ``(wrong value, hint)`` pairs of :func:`name_the_mistake`; it is called on
    a failure only, so that the many cases a function passes never build them.
    """
    verdict = within(value, right, tol)
    if verdict.ok:
        return PASS
    return Verdict(False, verdict.reason, name_the_mistake(value, right, mistakes(), tol))


def real_number(value, what: str = "theta") -> tuple[float | None, Verdict]:
    """A finite real number (a float, an int or a 0-d / 1-element float array)."""
    if type(value) is np.ndarray and value.size == 1 and value.dtype.kind in "iuf":
        value = value.reshape(()).item()
    if type(value) in (float, int) and not isinstance(value, bool):
        number = float(value)
        if math.isfinite(number):
            return number, PASS
        return None, Verdict(False, f"{what} is {number}")
    return None, Verdict(False, f"{what} should be a number, got {describe(value)}")


def pair(value, what: str) -> tuple[tuple | None, Verdict]:
    """A result that must be a pair ``(a, b)`` (a tuple or a list of two items)."""
    if isinstance(value, (tuple, list)) and len(value) == 2:
        return tuple(value), PASS
    return None, Verdict(False, f"the result should be a pair {what}, got {describe(value)}")


def distance(a, b) -> float:
    """``max |a - b|`` over all entries."""
    return float(_max(_abs(_asarray(a, dtype=float) - _asarray(b, dtype=float))))


def within(a, b, tol: float, what: str = "the result", expected_name: str = "expected") -> Verdict:
    """PASS when ``max|a - b| <= tol``."""
    gap = distance(a, b)
    if gap <= tol:
        return PASS
    return Verdict(False, f"{what} differs from {expected_name} by {gap:.3g} (tolerance {tol:g})")


def within_relative(a, b, rtol: float, what: str = "the result") -> Verdict:
    """PASS when ``|a - b| <= rtol |b|`` (Euclidean norms): for tiny values, where absolute error says nothing."""
    a, b = _asarray(a, dtype=float), _asarray(b, dtype=float)
    scale = float(_norm(b))
    error = float(_norm(a - b))
    if error <= rtol * scale:
        return PASS
    relative = error / scale if scale else math.inf
    return Verdict(False, f"{what} has relative error {relative:.3g} (tolerance {rtol:g})")


def show(value) -> str:
    """A value for feedback: arrays with 8 significant digits, on one or a few lines."""
    if type(value) is np.ndarray:
        return np.array2string(value, precision=8, separator=", ", suppress_small=False, max_line_width=100)
    if isinstance(value, (tuple, list)):
        inner = ", ".join(show(v) for v in value)
        return f"({inner})" if isinstance(value, tuple) else f"[{inner}]"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def same_form(value, expected, what: str = "the result") -> Verdict:
    """PASS when ``value`` has the form of ``expected``: float arrays of the same shapes, numbers, pairs.

    For the "input not modified" groups, which judge one property only.
    """
    if type(expected) is np.ndarray:
        return float_array(value, expected.shape, what)[1]
    if isinstance(expected, tuple):
        parts, verdict = pair(value, "of two items") if len(expected) == 2 else (value, PASS)
        if parts is None:
            return verdict
        for k, (item, form) in enumerate(zip(parts, expected)):
            verdict = same_form(item, form, f"item {k} of the result")
            if not verdict.ok:
                return verdict
        return PASS
    if isinstance(expected, float):
        return real_number(value, what)[1]
    return PASS
