"""The grading data model: a case, a judge's verdict, a group of cases, a graded item's spec.

A :class:`Spec` is one graded item of the notebooks (a function such as
``log3``, or the worked numbers of notebook 4); it has :class:`Group`\\ s --
"slide examples", "random", "theta = pi about x", ... -- and each group makes
its :class:`Case`\\ s from a ``numpy.random.Generator`` (:func:`group_rng`),
says how a returned value is judged (a :data:`Judge` giving a
:class:`Verdict`), and carries the hint a student sees when it fails.

This module imports nothing of the grader: the cases (:mod:`autograder.cases`),
the judges, the engine and everything above build on it.
"""

from __future__ import annotations

import zlib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np


@dataclass(frozen=True)
class Case:
    """One input and what is known about its answer.

    Attributes
    ----------
    label : str
        The input in the lecture's words ("R = Rot(x, pi)").
    args : tuple
        The arguments exactly as the student's function receives them (plain
        data: arrays, lists, tuples, floats).  The only part of a case that
        ever enters the student's process.
    expected : object
        The reference answer, shown in feedback and used by most judges.
    truth : mapping
        Whatever else a judge needs (the exact exponential coordinates ...).
    raises : str
        The exception type the call must raise instead of returning
        (``"ValueError"`` for ``w = 0``), or ``""``.
    probe : bool
        Run, but neither scored nor shown: an input whose outcome helps a
        group's diagnosis (the float twin of an integer input, Rot(z, pi)
        beside Rot(x, pi)).
    """

    label: str
    args: tuple
    expected: object = None
    truth: Mapping = field(default_factory=dict)
    raises: str = ""
    probe: bool = False


@dataclass(frozen=True)
class Verdict:
    """A judge's decision on one returned value.

    ``reason`` says what is wrong ("exp3 of the result differs from R by
    0.41"); ``hint``, when set, replaces the group's hint because the judge
    recognised the mistake from the returned value ("this is R^T, the
    rotation by -theta").  A hint never names a cause the value contradicts.
    """

    ok: bool
    reason: str = ""
    hint: str = ""


PASS = Verdict(True)

#: A judge: (case, returned plain data, tolerance) -> Verdict.
Judge = Callable[[Case, object, float], Verdict]


@dataclass(frozen=True)
class Judged:
    """One case of a group, what the call did (an :class:`~autograder.outcome.Outcome`) and its verdict."""

    case: Case
    outcome: object
    verdict: Verdict


#: A group's diagnosis, from all its judged cases (probes included, in order) and the tolerance:
#: the hint that names the mistake, or "" when none fits.  It sees what one judge cannot: how the
#: function did on the float twin of an integer input, or on Rot(z, pi) beside Rot(x, pi).
Diagnose = Callable[[Sequence[Judged], float], str]


@dataclass(frozen=True)
class Group:
    """A named group of cases of one function, scored all or nothing.

    Attributes
    ----------
    name : str
        Unique within its function ("theta = pi about x").  The test name in
        results is ``"<function>: <name>"``.
    make : callable
        ``make(rng) -> list of Case``; the simplest case first (feedback shows
        the first failing one).
    judge : Judge
    hint : str
        What to look at when the group fails, tied to the slide: the
        fallback when neither the group's ``diagnose`` nor the judge names
        the mistake, so it states what the group asks, never a cause.
    kind : {"slide", "random", "edge", "robustness"}
        ``"slide"`` (the worked numbers: the slides', or the book's), ``"random"``, ``"edge"`` (edge
        cases from the slides) or ``"robustness"`` (beyond the slides).
    hidden : bool
        Not run by the students' ``check``; graded only.
    checks_mutation : bool
        Also fail when the call changed its arguments.
    diagnose : Diagnose or None
        The group's own diagnosis of a failure (see :data:`Diagnose`).
    """

    name: str
    make: Callable[[np.random.Generator], Sequence[Case]]
    judge: Judge
    hint: str
    kind: Literal["slide", "random", "edge", "robustness"] = "edge"
    hidden: bool = False
    checks_mutation: bool = False
    diagnose: Diagnose | None = None


@dataclass(frozen=True)
class Spec:
    """One graded item: a function of the DESIGN table, or a set of named values.

    Attributes
    ----------
    name : str
        The student-facing name (``log3``), or the item's name (``worked_numbers``).
    signature : str
        How the notebook states it (``log3(R)``).
    slide : str
        Where the lecture teaches it.
    notebook : str
        The notebook (file stem) whose stub it is.
    groups : tuple of Group
    kind : {"function", "values"}
        ``"function"``: each case calls ``name(*case.args)``.  ``"values"``:
        each case reads the variable ``case.args[0]`` of the notebook.
    """

    name: str
    signature: str
    slide: str
    notebook: str
    groups: tuple[Group, ...]
    kind: Literal["function", "values"] = "function"

    @property
    def assignment(self) -> str:
        """The nbgrader assignment its notebook belongs to."""
        from .course import assignment_of

        assignment = assignment_of(self.notebook)
        if assignment is None:
            raise ValueError(f"{self.name}: its notebook {self.notebook} is in no assignment of autograder.course")
        return assignment

    def group(self, name: str) -> Group:
        for group in self.groups:
            if group.name == name:
                return group
        raise KeyError(f"{self.name} has no group {name!r}")


def group_rng(seed: int, function: str, group: str) -> np.random.Generator:
    """The generator of one group: independent of every other group, fixed by ``seed``.

    Adding, removing or reordering groups never changes another group's cases.
    """
    return np.random.default_rng([seed, zlib.crc32(f"{function}: {group}".encode())])
