"""``python -m autograder grade PATH... --out DIR``: grade a class with the isolated grader.

Every submission is graded in a sandbox of its own (:mod:`autograder.isolated`,
:mod:`autograder.isolation`); the cases, judges and rubric are the grading
core's, applied here, in the grader's own process.  ``--jobs`` submissions
are graded side by side.  Results are written atomically per submission, so
an interrupted run loses nothing: a rerun skips every student whose
``results.json`` is there and was graded with the same rubric, cases and kit
(its fingerprint), regrades those whose fingerprint differs, and reuses the
seed of the first run (kept in ``DIR/run.json``), so the final ``grades.csv``
is the one an uninterrupted run would have written.  ``grades.csv`` holds
every student graded into DIR, whichever run graded them.
"""

from __future__ import annotations

import json
import os
import queue
import sys
import threading
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

from . import classview, ipynb
from .cases import specs_of
from .course import ASSIGNMENT, ASSIGNMENTS, assignment_of
from .engine import fresh_seed
from .errors import UsageError
from .fingerprint import fingerprint
from .isolated import grade_submission, sandbox_settings, shipped_cells
from .isolation import Isolation, Limits, probe, warning
from .libraries import sandbox_blocks
from .model import Case, Group, Spec, group_rng
from .results import (Record, SubmissionResult, grades_csv, read_class, read_results, write_atomically,
                      write_submission)
from .rubric import Rubric
from .sandbox import plain
from .submissions import Submission


class CaseBook:
    """Every group's cases for one seed, made once and shared by all submissions (read-only)."""

    def __init__(self, seed: int, specs: Mapping[str, Spec]) -> None:
        self.seed = seed
        self.cases = {
            (spec.name, group.name): list(group.make(group_rng(seed, spec.name, group.name)))
            for spec in specs.values()
            for group in spec.groups
        }
        self._tagged: dict[tuple[str, str], list] = {}
        self._lock = threading.Lock()

    def __call__(self, spec: Spec, group: Group, seed: int) -> list[Case]:
        return self.cases[(spec.name, group.name)]

    def tagged(self, spec: Spec, group: Group, cases) -> list:
        """The group's inputs as the sandbox is sent them (plain data, JSON-ready), made once for the class."""
        key = (spec.name, group.name)
        with self._lock:
            if key not in self._tagged:
                self._tagged[key] = [plain.tag(tuple(case.args)) for case in self.cases[key]]
            return self._tagged[key]


def parse_time(text: str) -> datetime | None:
    """A time as nbgrader writes it (``2026-12-23 18:57:58.123456 UTC``) or as ISO 8601; naive means UTC."""
    from dateutil import parser

    try:
        moment = parser.parse(text)
    except (ValueError, OverflowError):
        return None
    return moment.replace(tzinfo=timezone.utc) if moment.tzinfo is None else moment.astimezone(timezone.utc)


def infer_assignment(submissions: list[Submission]) -> str:
    """The assignment whose notebooks the submissions hold (by their names); the first one if none says.

    Raises
    ------
    UsageError
        If they hold notebooks of several assignments.
    """
    found = {assignment_of(path.stem) for s in submissions for path in s.notebooks} - {None}
    if len(found) > 1:
        raise UsageError(f"these submissions hold notebooks of {len(found)} assignments ({', '.join(sorted(found))}): "
                         "say which one with --assignment")
    return found.pop() if found else ASSIGNMENT


def other_assignment(submission: Submission, assignment: str) -> str | None:
    """What to tell a student whose notebooks all belong to another assignment than ``assignment``, or None."""
    theirs = {assignment_of(path.stem) for path in submission.notebooks}
    if not submission.notebooks or assignment in theirs or None in theirs:
        return None
    return (f"this is {assignment}, whose notebooks are {', '.join(n + '.ipynb' for n in ASSIGNMENTS[assignment])}; "
            f"the submission holds {', '.join(sorted(p.name for p in submission.notebooks))}, the notebooks of "
            f"{', '.join(sorted(theirs))}: was it submitted to the wrong assignment?")


def grade_one(submission: Submission, rubric: Rubric, book: CaseBook, isolation: Isolation, limits: Limits,
              shipped: frozenset[str] = frozenset(), due: datetime | None = None,
              specs: Mapping[str, Spec] | None = None) -> SubmissionResult:
    """Grade one student's submission (of the assignment ``specs`` belong to) in a sandbox of its own."""
    specs = specs if specs is not None else specs_of(ASSIGNMENT)
    settings = sandbox_settings(limits, isolation, *sandbox_blocks(rubric.allowed_libraries))
    notebooks = [ipynb.read(path) for path in submission.notebooks]
    problems = list(submission.problems)
    wrong = other_assignment(submission, next(iter(specs.values())).assignment)
    if wrong:
        problems.append(wrong)
    result = grade_submission(submission.student, notebooks, specs, rubric, book.seed, book, book.tagged,
                              isolation, limits, settings, shipped, problems)
    result.fingerprint = fingerprint(rubric.path)
    submitted = parse_time(submission.timestamp) if submission.timestamp else None
    if submitted is not None:
        result.submitted_at = submitted.isoformat()
        if due is not None:
            result.late_seconds = max(0.0, (submitted - due).total_seconds())
    return result


def run_seed(out: Path, seed: int | None, force: bool) -> int:
    """The seed of this grading run: given, or the one a previous (interrupted) run stored, or fresh."""
    path = out / "run.json"
    stored = None
    try:
        stored = json.loads(path.read_text()).get("seed")
    except (OSError, ValueError, AttributeError):
        pass
    if seed is None:
        seed = stored if isinstance(stored, int) and not force else fresh_seed()
    write_atomically(path, json.dumps({"seed": seed}) + "\n")
    return seed


class Progress:
    """A progress bar of the class on stderr (rich's: a live bar on a terminal, a line at the end elsewhere)."""

    def __init__(self, total: int, enabled: bool = True) -> None:
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn
        from rich.progress import Progress as Bar

        self.lock = threading.Lock()
        self.bar = None
        if enabled and total > 1:
            self.bar = Bar(TextColumn("grading"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                           TextColumn("{task.description}"), console=Console(stderr=True), transient=False)
            self.task = self.bar.add_task("", total=total)
            self.bar.start()
        self.left = total

    def step(self, student: str) -> None:
        with self.lock:
            self.left -= 1
            if self.bar is not None:
                self.bar.update(self.task, advance=1, description=student)
                if self.left == 0:
                    self.bar.stop()


@dataclass
class ClassRun:
    """What one grading run did: its seed, the results of the submissions it was given, and how each came about."""

    seed: int
    rows: list[tuple[str, dict]]
    graded: list[str] = field(default_factory=list)
    regraded: list[str] = field(default_factory=list)  # their results were graded with another rubric, cases or kit
    skipped: list[str] = field(default_factory=list)  # already graded with this rubric, cases and kit
    failed: list[str] = field(default_factory=list)  # the grader failed on them: a rerun tries again
    stale: list[str] = field(default_factory=list)  # students in the output folder, not given, graded otherwise
    class_size: int = 0
    assignment: str = ASSIGNMENT

    def summary(self) -> str:
        parts = [f"{len(self.graded)} graded"]
        if self.regraded:
            parts.append(f"{len(self.regraded)} regraded (graded before with another rubric, cases or kit)")
        if self.skipped:
            parts.append(f"{len(self.skipped)} already graded (--force grades them again)")
        if self.failed:
            parts.append(f"{len(self.failed)} not graded (a rerun tries again)")
        return ", ".join(parts)


def run_class(
    submissions: list[Submission],
    out: Path,
    rubric: Rubric,
    seed: int | None = None,
    jobs: int = 2,
    limits: Limits | None = None,
    force: bool = False,
    progress: bool = True,
    isolation: Isolation | None = None,
    due: datetime | None = None,
    assignment: str | None = None,
) -> ClassRun:
    """Grade ``submissions`` into ``out`` (what is stale or new, or all with ``force``); rebuild ``grades.csv``.

    ``assignment`` is the one graded (by default the one whose notebooks the submissions hold).
    """
    assignment = assignment or infer_assignment(submissions)
    specs = specs_of(assignment)
    limits = limits or Limits()
    isolation = isolation or probe(limits)
    note = warning(isolation)
    if note:
        print(note, file=sys.stderr)
    out.mkdir(parents=True, exist_ok=True)
    seed = run_seed(out, seed, force)
    current = fingerprint(rubric.path)
    run = ClassRun(seed, [])
    todo = []
    for submission in submissions:
        existing = read_results(out / submission.student / "results.json")
        if force or existing is None:
            run.graded.append(submission.student)
            todo.append(submission)
        elif Record.from_json(existing).fingerprint != current:
            run.regraded.append(submission.student)
            todo.append(submission)
        else:
            run.skipped.append(submission.student)
    bar = Progress(len(submissions), progress)
    for _ in run.skipped:
        bar.step("(already graded)")
    if todo:
        book = CaseBook(seed, specs)
        shipped = shipped_cells()
        pending: queue.Queue[Submission] = queue.Queue()
        for submission in todo:
            pending.put(submission)
        failures: list[tuple[str, str]] = []

        def serve() -> None:
            while True:
                try:
                    submission = pending.get_nowait()
                except queue.Empty:
                    return
                try:
                    write_submission(out, grade_one(submission, rubric, book, isolation, limits, shipped, due, specs))
                except Exception as error:  # noqa: BLE001 -- the others are graded; this one is retried next run
                    failures.append((submission.student, f"{type(error).__name__}: {error}"))
                bar.step(submission.student)

        threads = [threading.Thread(target=serve, daemon=True) for _ in range(max(1, min(jobs, len(todo))))]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        for student, failure in failures:
            print(f"not graded (a rerun tries again): {student}: {failure}", file=sys.stderr)
            for names in (run.graded, run.regraded):
                if student in names:
                    names.remove(student)
            run.failed.append(student)
    given = {s.student for s in submissions}
    everyone = read_class(out)
    run.stale = [student for student, data in everyone
                 if student not in given and Record.from_json(data).fingerprint != current]
    run.class_size = len(everyone)
    run.rows = [(student, data) for student, data in everyone if student in given]
    run.assignment = assignment
    write_atomically(out / "grades.csv", grades_csv(everyone, list(specs)))
    return run


def grade_class(submissions: list[Submission], out: Path, rubric: Rubric, **options) -> tuple[int, list[tuple[str, dict]]]:
    """Grade ``submissions`` into ``out``; the seed and ``(student, results.json)`` of every one of them.

    ``options`` are :func:`run_class`'s.
    """
    run = run_class(submissions, out, rubric, **options)
    return run.seed, run.rows


def score_table(rows: list[tuple[str, dict]], assignment: str = ASSIGNMENT) -> str:
    """The class's scores as a text table (rich's): a row per student, a column per function, the total."""
    import io

    from rich import box
    from rich.console import Console
    from rich.table import Table

    from .results import function_scores

    names = list(specs_of(assignment))
    body = []
    for student, data in rows:
        scores = function_scores(data)
        body.append([student, *(f"{scores.get(n, 0.0):g}" for n in names), f"{float(data['score']):g}"])
    headers = ["student", *(name.replace("_", " ") for name in names), "total"]
    table = Table(box=box.SIMPLE_HEAD, pad_edge=False, show_edge=False)
    for k, header in enumerate(headers):  # as narrow as its longest word or cell: a name wraps at its underscores
        width = max([len(word) for word in header.split()] + [len(row[k]) for row in body])
        table.add_column(header, justify="left" if k == 0 else "right", vertical="bottom", max_width=width,
                         no_wrap=k == 0)
    for row in body:
        table.add_row(*row)
    text = io.StringIO()
    Console(file=text, width=1000, color_system=None).print(table)
    return text.getvalue().rstrip("\n")


def main(args) -> int:
    """The ``grade`` verb (arguments parsed by :mod:`autograder.cli`)."""
    from .rubric import load
    from .submissions import discover

    if args.assignment is not None and args.assignment not in ASSIGNMENTS:
        raise UsageError(f"--assignment {args.assignment}: the course's assignments are {', '.join(ASSIGNMENTS)}")
    submissions = discover(args.paths, args.assignment)
    out = Path(args.out)
    rubric = load(args.rubric)
    limits = Limits(call_seconds=args.timeout, cell_seconds=max(10.0, 5 * args.timeout),
                    submission_seconds=args.submission_timeout, landlock=not args.no_landlock,
                    namespaces=not args.no_namespaces)
    due = parse_time(args.due) if args.due else None
    if args.due and due is None:
        from .errors import UsageError

        raise UsageError(f"--due {args.due}: not a date and time (e.g. 2026-12-20 23:59, UTC)")
    if due is None and args.gradebook:
        from .gradebook import due_date

        due = due_date(Path(args.gradebook), args.assignment or infer_assignment(submissions))
    started = time.perf_counter()
    run = run_class(submissions, out, rubric, args.seed, args.jobs, limits, args.force, progress=not args.quiet,
                    due=due, assignment=args.assignment)
    rows = run.rows
    elapsed = time.perf_counter() - started
    print(score_table(rows, run.assignment))
    print(f"\n{run.summary()} in {elapsed:.1f} s (seed {run.seed}; {os.cpu_count()} cores, {args.jobs} jobs).")
    print(f"Feedback: {out}/<student>/feedback.md and results.json; the class ({run.class_size} students): "
          f"{out / 'grades.csv'}")
    if run.stale:
        print(f"note: {len(run.stale)} students in {out} were graded with another rubric, cases or kit and were "
              f"not given here ({', '.join(run.stale[:5])}{' ...' if len(run.stale) > 5 else ''}): grade their "
              "folders again to bring grades.csv up to date", file=sys.stderr)
    print(f"The class at a glance: {classview.write(out)}")
    if args.gradebook:
        from .errors import GradebookError
        from .gradebook import record

        folders = {s.student: (s.notebooks[0].parent if s.notebooks else None) for s in submissions}
        try:
            count = record(Path(args.gradebook), rows, folders, assignment=run.assignment)
        except GradebookError as error:
            raise GradebookError(f"the results are written, but not into the gradebook: {error}") from None
        print(f"Gradebook: {count} students' scores written to {args.gradebook} "
              "(see them with formgrader, `nbgrader export`, `nbgrader generate_feedback`)")
    return 0
