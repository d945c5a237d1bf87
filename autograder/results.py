"""What the isolated grader writes: per student ``results.json`` (Gradescope's schema) and
``feedback.md``, and a class-wide ``grades.csv``.  Every file is written atomically.

Every result records what graded it (:func:`autograder.fingerprint.fingerprint`:
the rubric, the cases, judges, engine and sandbox, the reference library),
so a rerun can tell a result that is stale from one that is not; ``grades.csv`` is always rebuilt from every
result in the output folder (:func:`read_class`), never from one run alone.
"""

from __future__ import annotations

import csv
import io
import json
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from . import feedback
from .engine import FunctionResult, summed

#: Gradescope's visibility of a test: hidden groups show once grades are published.
VISIBLE, AFTER_PUBLISHED = "visible", "after_published"


@dataclass
class SubmissionResult:
    """Everything graded for one student."""

    student: str
    seed: int
    functions: list[FunctionResult]
    notebooks: list[str] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)
    found_in: dict[str, str] = field(default_factory=dict)
    isolation: str = ""
    execution_time: float = 0.0
    #: Cells of the student's own that did not run, by notebook name (not written to results.json).
    cell_status: dict[str, dict[int, str]] = field(default_factory=dict)
    #: What graded it (:func:`autograder.fingerprint.fingerprint`).
    fingerprint: str = ""
    #: When it was submitted (ISO 8601, UTC), how many seconds after the due date, if known.
    submitted_at: str = ""
    late_seconds: float = 0.0

    score = summed("functions", "score")
    max_score = summed("functions", "max_score")


def write_beside(target: Path, text: str, mode: int | None = None) -> Path:
    """Write ``text`` to a temporary file beside ``target`` (flushed to disk, with ``mode``); its path."""
    target.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            stream.write(text)
            stream.flush()
            os.fsync(stream.fileno())
        if mode is not None:
            os.chmod(temporary, mode)
    except BaseException:
        os.unlink(temporary)
        raise
    return Path(temporary)


def write_atomically(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` so that a reader sees the old file or the new one, never half of one."""
    temporary = write_beside(path, text)
    try:
        os.replace(temporary, path)
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise


@dataclass(frozen=True)
class TestRecord:
    """One group's result as ``results.json`` holds it: a Gradescope test named ``function: group``."""

    function: str
    group: str
    kind: str
    hidden: bool
    score: float
    max_score: float
    output: str

    @property
    def name(self) -> str:
        return f"{self.function}: {self.group}"

    @property
    def passed(self) -> bool:
        return self.score >= self.max_score

    def to_json(self) -> dict:
        return {"name": self.name, "score": self.score, "max_score": self.max_score,
                "status": "passed" if self.passed else "failed", "output": self.output,
                "visibility": AFTER_PUBLISHED if self.hidden else VISIBLE, "tags": [self.function, self.kind]}

    @classmethod
    def from_json(cls, data: dict) -> TestRecord:
        """A test as written by :meth:`to_json` (ValueError for anything else)."""
        try:
            function, kind = data["tags"][:2]
            name = str(data["name"])
            if not name.startswith(f"{function}: "):
                raise ValueError(f"a test named {name!r} is not of {function}")
            return cls(str(function), name[len(function) + 2:], str(kind), data["visibility"] == AFTER_PUBLISHED,
                       float(data["score"]), float(data["max_score"]), str(data.get("output", "")))
        except (KeyError, TypeError, ValueError) as error:
            raise ValueError(f"not a test of the kit's results.json ({error})") from None


@dataclass(frozen=True)
class Record:
    """One submission's ``results.json`` (Gradescope's schema, with the kit's own facts in ``extra_data``)."""

    student: str
    seed: int
    score: float
    max_score: float
    tests: tuple[TestRecord, ...]
    output: str = ""
    execution_time: float = 0.0
    notebooks: tuple[str, ...] = ()
    found_in: dict[str, str] = field(default_factory=dict)
    isolation: str = ""
    fingerprint: str = ""
    submitted_at: str = ""
    late_seconds: float = 0.0

    def function_scores(self) -> dict[str, float]:
        """Each function's points."""
        scores: dict[str, float] = {}
        for test in self.tests:
            scores[test.function] = scores.get(test.function, 0.0) + test.score
        return scores

    def tests_of(self, function: str) -> list[TestRecord]:
        return [test for test in self.tests if test.function == function]

    def to_json(self) -> dict:
        return {
            "score": self.score,
            "max_score": self.max_score,
            "execution_time": round(self.execution_time, 3),
            "output": self.output,
            "visibility": VISIBLE,
            "stdout_visibility": "hidden",
            "extra_data": {
                "student": self.student, "seed": self.seed, "notebooks": list(self.notebooks),
                "found_in": self.found_in, "isolation": self.isolation, "fingerprint": self.fingerprint,
                "submitted_at": self.submitted_at, "late_seconds": self.late_seconds,
            },
            "tests": [test.to_json() for test in self.tests],
        }

    @classmethod
    def from_json(cls, data: dict) -> Record:
        """A ``results.json`` as :meth:`to_json` writes it (ValueError for anything else)."""
        try:
            extra = data.get("extra_data", {})
            return cls(
                str(extra.get("student", "")), int(extra.get("seed", 0)), float(data["score"]),
                float(data["max_score"]), tuple(TestRecord.from_json(t) for t in data["tests"]),
                str(data.get("output", "")), float(data.get("execution_time", 0.0)),
                tuple(extra.get("notebooks", ())), dict(extra.get("found_in", {})), str(extra.get("isolation", "")),
                str(extra.get("fingerprint", "")), str(extra.get("submitted_at", "")),
                float(extra.get("late_seconds", 0.0)),
            )
        except (AttributeError, KeyError, TypeError, ValueError) as error:
            raise ValueError(f"not the kit's results.json ({error})") from None


def record(result: SubmissionResult) -> Record:
    """What is kept of a graded submission: one test per group, named ``function: group``."""
    tests = tuple(TestRecord(function.function, group.group, group.kind, group.hidden, group.points,
                             group.max_points, feedback.group_output(group))
                  for function in result.functions for group in function.groups)
    summary = f"{result.score:g} of {result.max_score:g} points (seed {result.seed})"
    if result.problems:
        summary += "\n" + "\n".join(result.problems)
    return Record(result.student, result.seed, result.score, result.max_score, tests, summary,
                  result.execution_time, tuple(result.notebooks), dict(result.found_in), result.isolation,
                  result.fingerprint, result.submitted_at, result.late_seconds)


def gradescope(result: SubmissionResult) -> dict:
    """The Gradescope ``results.json`` of one submission."""
    return record(result).to_json()


def feedback_markdown(result: SubmissionResult) -> str:
    lines = [
        f"# Feedback for {result.student}",
        "",
        f"**{result.score:g} of {result.max_score:g} points.**  Seed of the random cases: {result.seed} "
        "(the same seed gives the same cases).",
        "",
    ]
    if result.notebooks:
        lines += ["Notebooks graded: " + ", ".join(f"`{n}`" for n in result.notebooks), ""]
    if result.submitted_at:
        late = f", {_duration(result.late_seconds)} after the due date" if result.late_seconds > 0 else ""
        lines += [f"Submitted {result.submitted_at}{late}.", ""]
    if result.problems:
        lines += ["## Problems with the submission", ""] + [f"- {p}" for p in result.problems] + [""]
    lines += ["| function | points |", "| --- | --- |"]
    lines += [f"| `{f.function}` | {f.score:g} / {f.max_score:g} |" for f in result.functions]
    lines.append("")
    for function in result.functions:
        lines += [feedback.function_markdown(function), ""]
    return "\n".join(lines)


def write_submission(out: Path, result: SubmissionResult) -> None:
    folder = out / result.student
    write_atomically(folder / "feedback.md", feedback_markdown(result))
    # results.json last: its presence means "graded" (a rerun skips it)
    write_atomically(folder / "results.json", json.dumps(gradescope(result), indent=1) + "\n")


def _duration(seconds: float) -> str:
    minutes = int(seconds // 60)
    days, minutes = divmod(minutes, 24 * 60)
    hours, minutes = divmod(minutes, 60)
    parts = [f"{days} d"] * bool(days) + [f"{hours} h"] * bool(hours) + [f"{minutes} min"]
    return " ".join(parts) if seconds >= 60 else f"{seconds:.0f} s"


def read_class(out: Path) -> list[tuple[str, dict]]:
    """``(student, results.json)`` of every student graded into ``out``, by student."""
    rows = []
    for path in sorted(Path(out).glob("*/results.json")):
        data = read_results(path)
        if data is not None:
            rows.append((path.parent.name, data))
    return rows


def read_results(path: Path) -> dict | None:
    """A results.json, or None if it is missing or damaged (then the student is graded again)."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        Record.from_json(data)
    except (OSError, ValueError):
        return None
    return data


def function_scores(results: dict) -> dict[str, float]:
    """Each function's points in a ``results.json``."""
    return Record.from_json(results).function_scores()


def grades_csv(rows: list[tuple[str, dict]], functions: list[str]) -> str:
    """``grades.csv``: a row per student, a column per function, the total and the maximum."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["student", *functions, "total", "max_score"])
    for student, results in rows:
        kept = Record.from_json(results)
        scores = kept.function_scores()
        writer.writerow([student, *(f"{scores.get(f, 0.0):g}" for f in functions), f"{kept.score:g}",
                         f"{kept.max_score:g}"])
    return buffer.getvalue()
