"""Feedback a student can act on: for each failed group its name, the simplest failing input,
expected against returned, the exception (their own traceback lines only) and a hint tied to the slide.

One line per group, then the details of each *distinct* failure: when every
group fails for the same reason (a stub that still raises
``NotImplementedError``), the explanation is shown once, not ten times.
One model of the report (:class:`Report`, made by :func:`report`), three
renderings of it: plain text (the notebooks' check cells, nbgrader's grade
cells and feedback), HTML (Jupyter) and Markdown (the isolated grader's
``feedback.md``).
"""

from __future__ import annotations

import html
from dataclasses import dataclass

from .engine import Failure, FunctionResult, GroupResult
from .judging import show

SUMMARY_WIDTH = 90


def _returned_text(failure: Failure) -> str:
    outcome = failure.outcome
    if outcome.status == "returned":
        return show(outcome.value)
    return {
        "raised": f"raised {outcome.error}",
        "timeout": f"timed out {outcome.error}".strip(),
        "missing": f"not defined ({outcome.error})" if outcome.error else "not defined",
        "library": outcome.error or "uses a library that computes the answer",
        "crashed": f"crashed ({outcome.error})" if outcome.error else "crashed",
        "skipped": outcome.error or "not run",
    }.get(outcome.status, outcome.status)


def hidden_summary(group: GroupResult) -> str:
    return f"{group.failed} of {group.cases} hidden cases fail"


def summary(failure: Failure) -> str:
    """One line: why the group failed."""
    text = failure.reason if failure.outcome.status == "returned" else _returned_text(failure)
    text = " ".join(text.split())
    return text if len(text) <= SUMMARY_WIDTH else text[: SUMMARY_WIDTH - 3] + "..."


def failure_fields(failure: Failure) -> list[tuple[str, str]]:
    """The rows that explain one failure: input, expected, returned, why, traceback, hint."""
    shown = "\n".join(show(a) for a in failure.args) if failure.args else ""
    rows = [("input", failure.label + ("\n" + shown if shown else ""))]
    rows.append(("expected", f"raises {failure.raises}" if failure.raises else show(failure.expected)))
    rows.append(("returned", _returned_text(failure)))
    if failure.reason and failure.outcome.status == "returned":
        rows.append(("why", failure.reason))
    if failure.outcome.traceback:
        rows.append(("traceback", "\n".join(failure.outcome.traceback)))
    if failure.hint:
        rows.append(("hint", failure.hint))
    return rows


HIDDEN_NOTE = "the cases of a hidden group are not shown"


def _detailed(result: FunctionResult) -> dict[str, str]:
    """Group name -> the group whose details explain it (itself, or an earlier one with the same failure).

    Hidden groups never show their cases (inputs, expected, returned): only
    their hint (:func:`hidden_lines`).
    """
    seen: dict[tuple[str, str], str] = {}
    owner = {}
    for g in result.groups:
        if g.passed or g.failure is None or g.hidden:
            continue
        outcome = g.failure.outcome
        if outcome.status == "returned":
            key = (summary(g.failure), g.failure.hint)
        else:  # the same exception everywhere (a stub, a typo) is explained once
            key = (outcome.status, outcome.error)
        owner[g.group] = seen.setdefault(key, g.group)
    return owner


def _hidden_hints(result: FunctionResult) -> list[GroupResult]:
    """The failed hidden groups whose hint is not shown already (a stub is explained once, not in every group)."""
    owner = _detailed(result)
    shown = {result.groups[k].failure.hint for k, g in enumerate(result.groups)
             if owner.get(g.group) == g.group and g.failure is not None}
    out = []
    for g in result.groups:
        if g.hidden and not g.passed and g.failure is not None and g.failure.hint not in shown:
            shown.add(g.failure.hint)
            out.append(g)
    return out


def _indent(text: str, prefix: str) -> str:
    return ("\n" + prefix).join(text.splitlines())


def public_score(result: FunctionResult) -> tuple[float, float]:
    """The points of the public groups that pass, and of all public groups."""
    public = [g for g in result.groups if not g.hidden]
    return sum(g.points for g in public), sum(g.max_points for g in public)


def check_returns(result: FunctionResult) -> str:
    """What a check cell's number is: the last line of check's report."""
    score, _ = public_score(result)
    if all(g.passed for g in result.groups if not g.hidden):
        return ("check returns None: every public group passes (nbgrader's Validate reads the value a check cell "
                "ends with; None is a pass)")
    return (f"check returns {score:g}: the points of the public groups that pass, the number this cell ends with; "
            "nbgrader's Validate reads it and reports the cell until every public group passes")


HIDDEN_HEADING = "hidden groups -- information only: graded when you submit, not in the number check returns"


# ------------------------------------------------------------------------------- the report: one model


@dataclass(frozen=True)
class Row:
    """One group's line: pass or fail, points, and in one phrase why it failed."""

    group: str
    hidden: bool
    passed: bool
    points: float
    max_points: float
    why: str = ""
    informational: bool = False  # a hidden group in the students' check: shown, not counted


@dataclass(frozen=True)
class Detail:
    """What explains one failure: its fields (input, expected, returned, why, traceback, hint)."""

    group: str
    name: str  # "function: group"
    failed: int
    cases: int
    fields: tuple[tuple[str, str], ...]
    hidden: bool = False
    others: int = 0  # more groups failing the same way

    @property
    def stored(self) -> bool:
        """A failure kept as the text of a results.json test (one field with no name)."""
        return len(self.fields) == 1 and self.fields[0][0] == ""


@dataclass(frozen=True)
class Report:
    """The report of one function, whatever renders it: text (check and grade cells), HTML, Markdown."""

    function: str
    head: str
    points: str
    seed: int
    rows: tuple[Row, ...]
    informational: tuple[Row, ...] = ()
    details: tuple[Detail, ...] = ()
    note: str = ""
    footer: str = ""
    score: float = 0.0
    max_score: float = 0.0

    # ---------------------------------------------------------------- renderings

    def text(self) -> str:
        lines = [f"{self.head}   ({self.points}; seed {self.seed})"]
        if self.note:
            lines.append(f"  {self.note}")
        width = max((len(r.group) + (9 if r.hidden else 0) for r in (*self.rows, *self.informational)), default=10)
        lines += [_row_text(row, width) for row in self.rows]
        if self.informational:
            lines.append(f"  {HIDDEN_HEADING}:")
            lines += [_row_text(row, width) for row in self.informational]
        for detail in self.details:
            if detail.stored:  # kept as results.json's text, its counts inside
                lines += ["", f"  {detail.name}:"] + ["    " + line for line in detail.fields[0][1].splitlines()]
                continue
            if detail.hidden:
                lines.append(f"\n  {detail.group} (hidden): {detail.failed} of {detail.cases} hidden cases fail "
                             f"({HIDDEN_NOTE})")
            else:
                also = (f" (and {detail.others} more group{'s' if detail.others > 1 else ''} failing the same way)"
                        if detail.others else "")
                lines.append(f"\n  {detail.group}: {detail.failed} of {detail.cases} cases fail{also}")
            for key, value in detail.fields:
                lines.append(f"    {key + ':':10s} " + _indent(value, " " * 15) if key else "    " + _indent(value, "    "))
        if self.footer:
            lines.append("\n  " + self.footer)
        return "\n".join(lines)

    def html(self) -> str:
        rows = [_row_html(row) for row in self.rows]
        if self.informational:
            rows.append(f"<tr><td></td><td colspan='3' style='text-align:left;color:#57606a'><em>"
                        f"{html.escape(HIDDEN_HEADING)}</em></td></tr>")
            rows += [_row_html(row) for row in self.informational]
        details = []
        for detail in self.details:
            if detail.hidden:
                hint = dict(detail.fields).get("hint", "")
                details.append(f"<details open><summary><b>{html.escape(detail.group)}</b> (hidden): {detail.failed} "
                               f"of {detail.cases} hidden cases fail ({HIDDEN_NOTE})</summary><p>hint: "
                               f"{html.escape(hint)}</p></details>")
                continue
            items = "".join(
                f"<tr><td style='text-align:left;vertical-align:top;color:#57606a'>{key}</td>"
                f"<td style='text-align:left'><pre style='margin:0;white-space:pre-wrap'>{html.escape(value)}</pre>"
                "</td></tr>" for key, value in detail.fields)
            details.append(f"<details open><summary><b>{html.escape(detail.group)}</b>: {detail.failed} of "
                           f"{detail.cases} cases fail</summary><table>{items}</table></details>")
        note = f"<p>{html.escape(self.note)}</p>" if self.note else ""
        footer = f"<p style='color:#57606a'>{html.escape(self.footer)}</p>" if self.footer else ""
        return (f"<div><p><b>{html.escape(self.head)}</b> &mdash; {self.points} "
                f"<span style='color:#57606a'>(seed {self.seed})</span></p>{note}"
                f"<table>{''.join(rows)}</table>{''.join(details)}{footer}</div>")

    def markdown(self) -> str:
        lines = [f"### `{self.function}`: {self.score:g} / {self.max_score:g}", ""]
        if self.note:
            lines += [self.note, ""]
        for row in (*self.rows, *self.informational):
            why = f" — {row.why}" if row.why else ""
            lines.append(f"- **{'PASS' if row.passed else 'FAIL'}** {row.group}{' *(hidden)*' if row.hidden else ''}: "
                         f"{row.points:g} / {row.max_points:g}{why}")
        for detail in self.details:
            if detail.hidden:
                hint = dict(detail.fields).get("hint", "")
                lines += ["", f"**{detail.name}** (hidden) — {detail.failed} of {detail.cases} hidden cases fail "
                          f"({HIDDEN_NOTE})", "", f"- hint: {hint}"]
                continue
            lines += ["", f"**{detail.name}** — {detail.failed} of {detail.cases} cases fail", ""]
            for key, value in detail.fields:
                if key in ("input", "expected", "returned", "traceback"):
                    lines += [f"- {key}:", "", "  ```", "  " + _indent(value, "  "), "  ```"]
                else:
                    lines.append(f"- {key}: {value}")
        return "\n".join(lines)


def _row_text(row: Row, width: int) -> str:
    mark = ("pass" if row.passed else "fail") if row.informational else ("PASS" if row.passed else "FAIL")
    name = row.group + (" (hidden)" if row.hidden and not row.informational else "")
    text = f"  {mark}  {name:{width}s}  {row.points:g}/{row.max_points:g}"
    return text + (f"   {row.why}" if row.why else "")


def _row_html(row: Row) -> str:
    colour = "#57606a" if row.informational else ("#1a7f37" if row.passed else "#cf222e")
    mark = "&#10003;" if row.passed else "&#10007;"
    name = html.escape(row.group) + (" <em>(hidden)</em>" if row.hidden and not row.informational else "")
    return (f"<tr><td style='color:{colour};font-weight:bold'>{mark}</td><td style='text-align:left'>{name}</td>"
            f"<td>{row.points:g}/{row.max_points:g}</td><td style='text-align:left;color:#57606a'>"
            f"{html.escape(row.why)}</td></tr>")


def _row(g: GroupResult, informational: bool = False) -> Row:
    why = "" if g.passed or g.failure is None else (hidden_summary(g) if g.hidden else summary(g.failure))
    return Row(g.group, g.hidden, g.passed, g.points, g.max_points, why, informational)


def report(result: FunctionResult, title: str = "", check: bool = False) -> Report:
    """The report of one graded function.

    ``check``: the report of the students' ``check``, whose hidden groups are
    information-only rows (their hints, never their cases) below the public
    ones, and whose last line says what the number the cell ends with is.
    Each *distinct* failure is explained once; hidden groups show their hint,
    never their cases.
    """
    passed = sum(g.passed for g in result.groups)
    head = title or f"{result.function}: {passed} of {len(result.groups)} groups pass"
    if check:
        score, most = public_score(result)
        points = f"public groups: {score:g} of {most:g} points"
    else:
        points = f"{result.score:g} of {result.max_score:g} points"
    owner = _detailed(result)
    details = []
    for g in result.groups:
        if owner.get(g.group) == g.group:
            others = sum(1 for name, first in owner.items() if first == g.group and name != g.group)
            details.append(Detail(g.group, g.name, g.failed, g.cases, tuple(failure_fields(g.failure)), others=others))
    details += [Detail(g.group, g.name, g.failed, g.cases, (("hint", g.failure.hint),), hidden=True)
                for g in _hidden_hints(result)]
    return Report(
        result.function, head, points, result.seed,
        rows=tuple(_row(g) for g in result.groups if not (check and g.hidden)),
        informational=tuple(_row(g, informational=True) for g in result.groups if check and g.hidden),
        details=tuple(details), note=result.note, footer=check_returns(result) if check else "",
        score=result.score, max_score=result.max_score,
    )


def stored_report(function: str, tests, seed: int, title: str = "") -> Report:
    """The report of one function as ``results.json`` keeps it (:class:`autograder.results.TestRecord`\\ s)."""
    score, most = sum(t.score for t in tests), sum(t.max_score for t in tests)
    rows = tuple(Row(t.group, t.hidden, t.passed, t.score, t.max_score) for t in tests)
    details = tuple(Detail(t.group, t.name, 0, 0, (("", t.output),)) for t in tests if not t.passed)
    return Report(function, title or f"{function}: graded", f"{score:g} of {most:g} points", seed, rows,
                  details=details, score=score, max_score=most)


def function_text(result: FunctionResult, title: str = "", check: bool = False) -> str:
    """The text report of one function (check cells and grade cells print this)."""
    return report(result, title, check).text()


def function_html(result: FunctionResult, title: str = "", check: bool = False) -> str:
    """The same report as HTML, for Jupyter."""
    return report(result, title, check).html()


def function_markdown(result: FunctionResult) -> str:
    """The report as Markdown (``feedback.md`` of the isolated grader)."""
    return report(result).markdown()


def group_output(group: GroupResult) -> str:
    """The text of one group's result, for a Gradescope test's ``output``."""
    if group.passed:
        return f"passed ({group.cases} cases)"
    if group.hidden:
        return f"{hidden_summary(group)} ({HIDDEN_NOTE})\nhint: {group.failure.hint if group.failure else ''}"
    lines = [f"{group.failed} of {group.cases} cases fail"]
    if group.failure is not None:
        lines += [f"{key}: " + _indent(value, "  ") for key, value in failure_fields(group.failure)]
    return "\n".join(lines)
