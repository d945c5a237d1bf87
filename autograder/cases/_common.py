"""Groups every function has: its examples and random, integer input, lists and tuples, input not modified.

:func:`slide_and_random` makes the first two from the function's own cases,
judge and hint: the first is named :data:`SLIDE_EXAMPLES` in the first
assignment, whose numbers are the slides', and :data:`WORKED_EXAMPLES` in the
second, whose numbers are the book's and the notebooks' (it has no slides).

Each of the other three takes a few example inputs (as float arrays) -- and,
for integer input and lists and tuples, the function's own judge -- and makes
the group from them, so that a mistake in one of these respects loses the
points of that group only.

The integer and the lists groups carry each input's float twin as a *probe*
(run, not scored, not shown): their diagnosis compares the two.  A function
that is wrong on the float version too is told so -- "convert first" would
send the student after a cause they do not have -- and only a failure the
float twin does not share is blamed on integers or lists.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from ..judging import distance, same_form
from ..model import Case, Diagnose, Group, Judge, Judged, Verdict


#: The first group of a first-assignment function: the slides' numbers.
SLIDE_EXAMPLES = "slide examples"
#: The first group of a second-assignment function: the book's and the notebooks' worked numbers.
WORKED_EXAMPLES = "worked examples"


def slide_and_random(examples: Callable[[], Sequence[Case]],
                     random: Callable[[np.random.Generator], Sequence[Case]],
                     judge: Judge, hint: str, diagnose: Diagnose | None = None,
                     name: str = SLIDE_EXAMPLES) -> tuple[Group, Group]:
    """The two groups a function's spec opens with: the worked numbers (group ``name``), then random inputs.

    Both are judged alike and share the hint (and the diagnosis, if any): the
    random group asks what the examples ask, on inputs no one chose.
    """
    return (
        Group(name, lambda rng: examples(), judge, hint, kind="slide", diagnose=diagnose),
        Group("random", random, judge, hint, kind="random", diagnose=diagnose),
    )


def as_lists(value):
    """Nested Python lists of floats (ints stay ints) for an array; other values unchanged."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    return value


def as_tuples(value):
    """Nested tuples for an array; other values unchanged."""
    if isinstance(value, np.ndarray):
        if value.ndim == 0:
            return value.item()
        return tuple(as_tuples(row) for row in value) if value.ndim > 1 else tuple(value.tolist())
    return value


def as_integers(value):
    """An integer array for an array of whole numbers; other values unchanged."""
    if isinstance(value, np.ndarray):
        assert np.array_equal(value, np.round(value)), "integer cases need whole numbers"
        return value.astype(np.int64)
    if isinstance(value, float) and value.is_integer():
        return int(value)
    return value


def _converted(cases: Sequence[Case], convert: Callable, suffix: str) -> list[Case]:
    """Each case converted, followed by its float original as a probe (the twin of the diagnosis)."""
    out = []
    for case in cases:
        out.append(Case(f"{case.label}, {suffix}", tuple(convert(a) for a in case.args), case.expected,
                        case.truth, case.raises))
        out.append(Case(case.label, case.args, case.expected, case.truth, case.raises, probe=True))
    return out


def _twin_of(judged: Sequence[Judged], index: int) -> Judged | None:
    following = index + 1
    if following < len(judged) and judged[following].case.probe:
        return judged[following]
    return None


def ran(outcome) -> bool:
    """Whether a call ran the student's own code to an end: returned, or raised anything but the stub's error."""
    if outcome.status == "returned":
        return True
    return outcome.status == "raised" and outcome.exception_types[:1] != ("NotImplementedError",)


def _first_failure(judged: Sequence[Judged]) -> tuple[int, Judged] | None:
    for k, j in enumerate(judged):
        if not j.case.probe and not j.verdict.ok:
            return k, j
    return None


def _same_value(a, b) -> bool:
    """Whether two returned values are the same numbers (whatever their dtypes)."""
    try:
        if isinstance(a, (tuple, list)) and isinstance(b, (tuple, list)):
            return len(a) == len(b) and all(_same_value(x, y) for x, y in zip(a, b))
        return np.shape(a) == np.shape(b) and distance(a, b) == 0.0
    except (TypeError, ValueError):
        return False


def _integer_dtype(value) -> bool:
    if isinstance(value, np.ndarray):
        return value.dtype.kind in "iub"
    if isinstance(value, (tuple, list)):
        return any(_integer_dtype(v) for v in value)
    return False


def _not_the_conversion(j: Judged, twin: Judged, what: str) -> str:
    same = (j.outcome.status == twin.outcome.status == "returned" and _same_value(j.outcome.value, twin.outcome.value))
    if j.outcome.status == twin.outcome.status == "raised" and j.outcome.error == twin.outcome.error:
        same = True
    how = "the same way (the same result)" if same else "too"
    return (f"this is not about {what}: the float version of this input ({twin.case.label}) fails {how}, so the "
            "function is wrong on floats as well -- fix what the other failing groups show first")


def _diagnose_conversion(what: str, advice: str) -> Callable[[Sequence[Judged], float], str]:
    """The diagnosis of the integer and the lists groups: compare the failure with its float twin."""

    def diagnose(judged: Sequence[Judged], tol: float) -> str:
        found = _first_failure(judged)
        if found is None:
            return ""
        index, j = found
        twin = _twin_of(judged, index)
        if twin is None or not ran(j.outcome) or not ran(twin.outcome):
            return ""  # a stub, a time-out, a missing function: the engine's hint says so
        if not twin.verdict.ok:
            return _not_the_conversion(j, twin, what)
        outcome = j.outcome
        if outcome.status == "returned" and _integer_dtype(outcome.value):
            return (f"only {what} fail (the float version passes): your result is an integer array, so integer "
                    f"input went through to the output; {advice}")
        if outcome.status == "raised":
            return f"only {what} fail (the float version passes): with {what} the call raises {outcome.error}; {advice}"
        if outcome.status == "returned":
            return (f"only {what} fail (the float version passes, this result differs): something in the function "
                    f"depends on the type of its input; {advice}")
        return ""

    return diagnose


INTEGER_ADVICE = (
    "convert the input first, e.g. np.asarray(x, dtype=float) (an array made from integer input stays "
    "integer: floats written into it are truncated, and in-place x /= ... fails)"
)
LISTS_ADVICE = (
    "convert the input first, e.g. np.asarray(x, dtype=float) (lists have no .T or [:, k], and + or * on a "
    "list concatenates or repeats it)"
)


def integer_input(examples: Callable[[], Sequence[Case]], judge: Judge, what: str) -> Group:
    """The inputs of ``examples`` as integer arrays (the slide's ``R_b`` is integer)."""
    return Group(
        "integer input",
        lambda rng: _converted(examples(), as_integers, "as integers"),
        judge,
        f"{what} may come as integer arrays (the slides' R_b, R_sb, ... are integers); the result must be the "
        "same float array as for the float version of the input",
        kind="edge",
        diagnose=_diagnose_conversion("integer inputs", INTEGER_ADVICE),
    )


def lists_and_tuples(examples: Callable[[], Sequence[Case]], judge: Judge) -> Group:
    """The inputs of ``examples`` as nested lists, then as nested tuples."""

    def make(rng):
        cases = examples()
        return _converted(cases, as_lists, "as lists") + _converted(cases, as_tuples, "as tuples")

    return Group(
        "lists and tuples",
        make,
        judge,
        "inputs may be nested lists or tuples instead of arrays; the result must be the same float array as for "
        "the array version of the input",
        kind="edge",
        diagnose=_diagnose_conversion("lists and tuples", LISTS_ADVICE),
    )


def _form_only(case: Case, value, tol: float) -> Verdict:
    return same_form(value, case.expected)


def _changed_entries(before, after) -> str:
    """Where an argument changed: "entries [0, 2], [1, 2]" or "its type"."""
    try:
        a, b = np.asarray(before, dtype=float), np.asarray(after, dtype=float)
    except (TypeError, ValueError):
        return "its value"
    if a.shape != b.shape:
        return f"its shape ({a.shape} -> {b.shape})"
    changed = np.argwhere(~((a == b) | (np.isnan(a) & np.isnan(b))))
    shown = ", ".join("[" + ", ".join(str(int(i)) for i in index) + "]" for index in changed[:3])
    more = f" and {len(changed) - 3} more" if len(changed) > 3 else ""
    return f"entr{'y' if len(changed) == 1 else 'ies'} {shown}{more}"


def _diagnose_mutation(names: Sequence[str]) -> Callable[[Sequence[Judged], float], str]:
    def diagnose(judged: Sequence[Judged], tol: float) -> str:
        found = _first_failure(judged)
        if found is None:
            return ""
        j = found[1]
        after = j.outcome.args_after
        if j.outcome.status != "returned" or after is None or j.verdict.reason != "the call modified its input":
            return ""  # a form problem or an exception: the judge's hint (or the fallback) says what it is
        for k, (before, now) in enumerate(zip(j.case.args, after)):
            if not _same_value(before, now) or type(before) is not type(now):
                name = names[k] if k < len(names) else f"argument {k + 1}"
                return (f"the call changed its input {name} in place ({_changed_entries(before, now)}): for "
                        "example `R -= ...`, `x[0] = ...` or `np.divide(x, w, out=x)` on the caller's array, or "
                        "np.asarray(x), which is no copy for a float array; work on a copy, e.g. np.array(x, dtype=float)")
        return ""

    return diagnose


def input_not_modified(make_random: Callable[[np.random.Generator], Sequence[Case]],
                       names: Sequence[str] = ()) -> Group:
    """Random float-array inputs that must come back unchanged.

    The group judges this one property: the call returns a result of the
    documented form (not necessarily right -- the other groups judge that) and
    leaves its arguments as they were; so a wrong function loses nothing
    here, and a function that is only wrong here loses nothing elsewhere.
    ``names`` are the arguments' names, for the diagnosis.
    """
    return Group(
        "input not modified",
        make_random,
        _form_only,
        "this group checks two things only: that the call leaves its arguments unchanged, and that it returns "
        "the documented form (float arrays of the documented shapes)",
        kind="edge",
        checks_mutation=True,
        diagnose=_diagnose_mutation(tuple(names)),
    )
