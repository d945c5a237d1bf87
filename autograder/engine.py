"""Grade one function: make each group's cases, run them, judge the outcomes, score by the rubric.

The engine does not know how the student's code runs.  A *runner* does: the
in-process runner of the notebooks' cells (:mod:`autograder.inprocess`) or
the isolated grader's sandbox (:mod:`autograder.sandbox`).  Both hand back
:class:`~autograder.outcome.Outcome`\\ s of plain data, so the same cases,
judges and rubric give the same score whichever ran the code.
"""

from __future__ import annotations

import secrets
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from .model import Case, Group, Judged, Spec, Verdict, group_rng
from .outcome import Opaque, Outcome
from .rubric import Rubric


class Runner(Protocol):
    """Runs the student's code on the cases of one group."""

    def run(self, spec: Spec, group: Group, cases: Sequence[Case]) -> list[Outcome]:
        """One outcome per case, in order (``"skipped"`` for cases not run)."""


#: CPU seconds one call of a graded function may take (and twice that in wall-clock time).
CALL_SECONDS = 2.0
#: Wall-clock seconds all the calls of one function may take together; then it is stopped and its
#: remaining groups are not run.
FUNCTION_BUDGET = 10.0
#: Groups of one function that may end in a time-out before its remaining groups are not run.
TIMED_OUT_GROUPS = 2


class Budget:
    """How much more a runner may spend on one function: the same rule for both engines.

    A function that keeps timing out, or uses up its time (wall-clock time,
    so sleeping counts), is stopped and not run on its remaining groups (they
    fail with the reason): one infinite loop costs a few seconds, not seconds
    times groups, and both engines give it the same score.
    """

    def __init__(self, seconds: float = FUNCTION_BUDGET, timed_out_groups: int = TIMED_OUT_GROUPS) -> None:
        self.seconds = seconds
        self.timed_out_groups = timed_out_groups
        self.spent = 0.0
        self.timeouts = 0

    def refusal(self) -> str:
        """Why the next group is not run, or ""."""
        if self.timeouts >= self.timed_out_groups:
            return f"not run: the function timed out in {self.timeouts} groups"
        if self.spent > self.seconds:
            return f"not run: the function used up its {self.seconds:g} s of grading time"
        return ""

    def left(self) -> float:
        """Seconds the function may still take."""
        return max(0.0, self.seconds - self.spent)

    def spend(self, seconds: float, outcomes: Sequence[Outcome]) -> None:
        self.spent += seconds
        if any(o.status == "timeout" for o in outcomes):
            self.timeouts += 1


def fresh_seed() -> int:
    """A new seed for a grading run (written into every result, so a failure can be reproduced)."""
    return secrets.randbits(32)


@dataclass(frozen=True)
class Failure:
    """The first (simplest) failing case of a group, with what is needed to explain it."""

    label: str
    args: tuple
    expected: object
    outcome: Outcome
    reason: str
    hint: str
    raises: str = ""


def summed(parts: str, points: str) -> property:
    """A read-only property: the sum of the attribute ``points`` over the items of the attribute ``parts``."""
    return property(lambda self: sum(getattr(part, points) for part in getattr(self, parts)),
                    doc=f"The sum of ``{points}`` over ``{parts}``.")


@dataclass(frozen=True)
class GroupResult:
    """How one group went: all its cases passed (full points) or not (zero)."""

    function: str
    group: str
    kind: str
    hidden: bool
    max_points: float
    tolerance: float
    cases: int
    failed: int
    failure: Failure | None = None

    @property
    def name(self) -> str:
        """The test name of results: ``"log3: theta = pi about x"``."""
        return f"{self.function}: {self.group}"

    @property
    def passed(self) -> bool:
        return self.failed == 0 and self.cases > 0

    @property
    def points(self) -> float:
        return self.max_points if self.passed else 0.0


@dataclass(frozen=True)
class FunctionResult:
    """All groups of one function, and the seed that made the random cases."""

    function: str
    seed: int
    groups: tuple[GroupResult, ...]
    note: str = ""
    extra: dict = field(default_factory=dict, compare=False)

    score = summed("groups", "points")
    max_score = summed("groups", "max_points")


def same_plain(a, b) -> bool:
    """Whether two plain values are identical: same types, shapes, dtypes and entries."""
    if type(a) is not type(b):
        return False
    if type(a) is np.ndarray:
        return a.shape == b.shape and a.dtype == b.dtype and bool(np.array_equal(a, b, equal_nan=True))
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(same_plain(x, y) for x, y in zip(a, b))
    if isinstance(a, Opaque):
        return a == b
    return a == b or (a != a and b != b)  # NaN == NaN here


_STATUS_REASONS = {
    "timeout": "timed out",
    "crashed": "the process running it crashed",
    "missing": "is not defined",
    "library": "uses a library that computes the answer",
    "skipped": "was not run",
}

STUB_HINT = "this is still the stub: write your code in place of `raise NotImplementedError()`"

#: Hints for what the call did, when it did not return: they replace the group's hint.
STATUS_HINTS = {
    "timeout": "the call did not finish in time: look for a loop that never ends (a `while` whose condition "
    "never changes) or a recursion without a base case",
    "missing": "the function is not defined: is its cell run, and is it still called by the name of the "
    "exercise (the stub's name)?",
    "library": "write the function yourself from the lecture, in numpy: a function that calls a library "
    "computing the answer (the reference rigidbody, scipy's Rotation, scipy.linalg.expm/logm, Modern "
    "Robotics ...) scores zero; use them in cells of your own to check your work",
    "crashed": "the code ended the process that ran it (os._exit, sys.exit, a crash in C code or "
    "running out of memory): only this function lost its points",
}


def judge(group: Group, case: Case, outcome: Outcome, tolerance: float) -> Verdict:
    """The verdict on one case: the group's judge for a returned value, else what the call did."""
    if outcome.status == "returned":
        try:
            verdict = group.judge(case, outcome.value, tolerance)
        except Exception as error:  # noqa: BLE001 -- a judge must never crash grading
            verdict = Verdict(False, f"the result could not be judged ({type(error).__name__}: {error})")
        if verdict.ok and group.checks_mutation and outcome.args_after is not None:
            if not all(same_plain(a, b) for a, b in zip(outcome.args_after, case.args)):
                return Verdict(False, "the call modified its input")
        return verdict
    if outcome.status == "raised":
        if case.raises and case.raises in outcome.exception_types:
            return Verdict(True)
        if outcome.exception_types[:1] == ("NotImplementedError",):
            return Verdict(False, f"raised {outcome.error}", STUB_HINT)
        return Verdict(False, f"raised {outcome.error}")
    if outcome.status == "library" and outcome.error:
        return Verdict(False, outcome.error, STATUS_HINTS["library"])
    reason = _STATUS_REASONS.get(outcome.status, outcome.status)
    return Verdict(False, f"{reason}{': ' + outcome.error if outcome.error else ''}", STATUS_HINTS.get(outcome.status, ""))


def grade_spec(
    spec: Spec,
    runner: Runner,
    rubric: Rubric,
    seed: int | None = None,
    include_hidden: bool = True,
    cases_for: Callable[[Spec, Group, int], Sequence[Case]] | None = None,
) -> FunctionResult:
    """Grade every group of ``spec`` (the public ones only, unless ``include_hidden``).

    A group scores its rubric points when all of its cases pass.  ``seed``
    fixes the random cases (a fresh one when None).  ``cases_for(spec, group,
    seed)`` supplies the cases (the isolated grader makes them once per run);
    by default each group makes them from its own generator.
    """
    seed = fresh_seed() if seed is None else int(seed)
    results = []
    for group in spec.groups:
        if group.hidden and not include_hidden:
            continue
        weight = rubric.weight(spec.name, group.name)
        if cases_for is None:
            cases = list(group.make(group_rng(seed, spec.name, group.name)))
        else:
            cases = list(cases_for(spec, group, seed))
        outcomes = runner.run(spec, group, cases)
        judged = [Judged(c, o, judge(group, c, o, weight.tolerance)) for c, o in zip(cases, outcomes)]
        failures = [j for j in judged if not j.case.probe and not j.verdict.ok]  # probes are never scored
        first = None
        if failures:
            j = failures[0]
            # the hint: the group's diagnosis (it sees every case), else the judge's, else the group's fallback
            hint = (group.diagnose(judged, weight.tolerance) if group.diagnose else "") or j.verdict.hint or group.hint
            first = Failure(j.case.label, j.case.args, j.case.expected, j.outcome, j.verdict.reason, hint, j.case.raises)
        results.append(
            GroupResult(spec.name, group.name, group.kind, group.hidden, weight.points, weight.tolerance,
                        sum(not c.probe for c in cases), len(failures), first)
        )
    return FunctionResult(spec.name, seed, tuple(results))
