"""The isolated grader's scores, written into nbgrader's gradebook (``grade ... --gradebook gradebook.db``).

The gradebook is written as nbgrader's own ``autograde`` writes it, so that
formgrader, ``nbgrader export`` and ``nbgrader generate_feedback`` see the
isolated grader's results as their own:

* the student and the submission are created if needed (as
  ``Gradebook.add_submission`` would, every notebook, grade and comment);
* the submission time is nbgrader's: ``submitted/<student>/<assignment>/timestamp.txt``
  (or that file in the folder that was graded), read with nbgrader's own
  parser; without one the gradebook's time is left as it is (nbgrader does
  the same);
* each grade cell ``check_<function>`` gets the function's score as its
  automatic score and, as ``SaveAutoGrades`` does, needs no manual grade
  unless a grader has already given one; a grade cell the isolated grader
  does not grade is left for a human;
* each solution cell's automatic comment is "No response." when the student
  left it as released (``SaveAutoGrades._add_comment``);
* the late penalty is the course's late-submission plugin's
  (``AssignLatePenalties``, configured in ``nbgrader_config.py``), computed
  from the submission time and the due date as nbgrader computes it;
* ``autograded/<student>/<assignment>/`` gets the student's notebooks, each
  grade cell showing the grader's report for its function, with nbgrader's
  file permissions (read-only, 444, unless the course says otherwise), and
  ``timestamp.txt`` beside them.

All of one student's scores go into the gradebook in one transaction, or
none of them; nothing is written at all unless every folder it needs can be
written.  A notebook that ``nbgrader autograde`` wrote is replaced (it is
read-only, but its folder is the instructor's) and the replacement is
reported; ``nbgrader autograde --force`` makes nbgrader's own again.

The gradebook must already know the assignment: run ``nbgrader
generate_assignment matrix_logarithm`` (``make release``) in the course first.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

import nbformat

from . import feedback
from .course import (ASSIGNMENT, check_cells, checked_function, function_of_check, nbgrader_metadata,
                     release_dir)
from .errors import GradebookError
from .results import Record, function_scores, write_beside
from .submissions import read_timestamp

#: The notebook metadata key that marks an autograded notebook as the isolated grader's.
MARK = "autograder"


def _report(function: str, data: dict) -> str:
    """The text a grade cell shows: one line per group, then what failed."""
    kept = Record.from_json(data)
    return feedback.stored_report(function, kept.tests_of(function), kept.seed,
                                  f"{function}: graded by the isolated grader").text() + "\n"


def _autograded_notebook(name: str, student_dir: Path | None, data: dict,
                         assignment: str = ASSIGNMENT) -> nbformat.NotebookNode:
    """The notebook ``name`` as submitted (or the release's, if it was not), grade cells showing the report."""
    found_in = data.get("extra_data", {}).get("found_in", {})
    candidates = [f"{name}.ipynb"] + sorted({file for file in found_in.values()})
    notebook = None
    for file in candidates:
        if student_dir is not None and (student_dir / file).is_file():
            try:
                candidate = nbformat.read(student_dir / file, as_version=4)
            except Exception:  # noqa: BLE001 -- not readable: try the next, or the release
                continue
            if f"{name}.ipynb" == file or any(checked_function(c) for c in candidate.cells):
                notebook = candidate
                break
    if notebook is None:
        notebook = nbformat.read(release_dir(assignment=assignment) / f"{name}.ipynb", as_version=4)
    scores = function_scores(data)
    for cell, function in check_cells(notebook.cells):
        cell.outputs = [
            nbformat.v4.new_output("stream", name="stdout", text=_report(function, data)),
            nbformat.v4.new_output("execute_result", data={"text/plain": f"{scores.get(function, 0.0):g}"},
                                   execution_count=None),
        ]
    notebook.metadata[MARK] = {"graded_by": "python -m autograder grade",
                               "seed": data.get("extra_data", {}).get("seed")}
    return notebook


def course_config(course: Path):
    """nbgrader's configuration of the course at ``course``, read as nbgrader's commands read it.

    The Jupyter configuration folders' ``nbgrader_config.py`` first (the
    lowest priority), then the course's own.
    """
    from jupyter_core.paths import jupyter_config_path
    from traitlets.config import Config
    from traitlets.config.loader import ConfigFileNotFound, PyFileConfigLoader

    config = Config()
    for folder in [*reversed(jupyter_config_path()), str(course)]:
        try:
            config.merge(PyFileConfigLoader("nbgrader_config.py", path=folder).load_config())
        except ConfigFileNotFound:
            continue
        except Exception as error:  # noqa: BLE001 -- a broken config is the instructor's to fix
            raise GradebookError(f"{folder}/nbgrader_config.py cannot be read: {error}") from None
    return config


def _writable(folder: Path) -> bool:
    """Whether files can be created (and replaced) in ``folder``, made if needed."""
    probe = folder
    while not probe.exists():
        probe = probe.parent
    return probe.is_dir() and os.access(probe, os.W_OK | os.X_OK)


def _is_ours(path: Path) -> bool:
    try:
        return MARK in nbformat.read(path, as_version=4).metadata
    except Exception:  # noqa: BLE001 -- unreadable: not ours
        return False


@dataclass
class _Staged:
    """A file written under a temporary name beside its target, moved into place after the commit."""

    temporary: Path
    target: Path


def _stage(target: Path, text: str, mode: int) -> _Staged:
    return _Staged(write_beside(target, text, mode), target)


def _discard(staged: list[_Staged]) -> None:
    for file in staged:
        try:
            file.temporary.unlink()
        except OSError:
            pass


@dataclass
class _Notes:
    """What :func:`record` did besides writing scores, said in a few lines at the end."""

    replaced: list[str] = field(default_factory=list)
    timed: int = 0
    untimed: list[str] = field(default_factory=list)
    late: list[str] = field(default_factory=list)

    def lines(self, autograded: str) -> list[str]:
        lines = []
        if self.replaced:
            lines.append(f"Gradebook: replaced nbgrader's own autograded notebooks of {len(self.replaced)} "
                         f"student(s) ({', '.join(self.replaced)}) in {autograded}/ with the isolated "
                         "grader's, as read-only as nbgrader left them; `nbgrader autograde --force` "
                         "makes nbgrader's again.")
        if self.timed:
            lines.append(f"Gradebook: submission times of {self.timed} student(s) from their timestamp.txt"
                         + (f"; late: {', '.join(self.late)}." if self.late else "; none late."))
        if self.untimed:
            lines.append(f"Gradebook: no timestamp.txt for {len(self.untimed)} student(s) "
                         f"({', '.join(self.untimed[:5])}{', ...' if len(self.untimed) > 5 else ''}): "
                         "the gradebook keeps the submission time it had (none: no late penalty), "
                         "as nbgrader does.")
        return lines


def _late(seconds: float) -> str:
    days, rest = divmod(int(seconds), 86400)
    hours, rest = divmod(rest, 3600)
    return f"{days} d {hours} h" if days else f"{hours} h {rest // 60} min"


def record(gradebook: Path, rows: list[tuple[str, dict]], folders: dict[str, Path | None],
           echo: Callable[[str], None] = print, assignment: str = ASSIGNMENT) -> int:
    """Write the scores of ``rows`` ``(student, results.json)`` of ``assignment`` into ``gradebook``.

    Returns the number of students recorded.

    ``folders`` maps a student to the folder their notebooks were graded
    from (for their notebooks and ``timestamp.txt``).  What was done besides
    (notebooks of nbgrader's replaced, submission times, late work) is said
    through ``echo``.

    Raises
    ------
    GradebookError
        If the gradebook does not exist or know the assignment, or a folder
        it needs cannot be written (then nothing is written), or a student's
        scores could not be written (then none of that student's are, and
        the students before them are said).
    """
    from nbgrader.api import (Comment, Grade, Gradebook, MissingEntry, Student, SubmittedAssignment,
                              SubmittedNotebook)
    from nbgrader.converters import Autograde
    from nbgrader.coursedir import CourseDirectory
    from nbgrader.preprocessors import AssignLatePenalties
    from nbgrader.utils import compute_checksum, is_task

    if not gradebook.is_file():
        raise GradebookError(f"{gradebook}: no such gradebook (run `nbgrader generate_assignment {assignment}` there first)")
    course = gradebook.resolve().parent
    config = course_config(course)
    coursedir = CourseDirectory(config=config, root=str(course))
    mode = int(str(Autograde(coursedir=coursedir, config=config).permissions), 8)
    penalties = AssignLatePenalties(config=config)
    penalties.init_plugin()

    def autograded(student: str) -> Path:
        return Path(coursedir.format_path(coursedir.autograded_directory, student, assignment))

    unwritable = [str(gradebook)] if not (os.access(gradebook, os.W_OK) and _writable(course)) else []
    unwritable += [str(autograded(student)) for student, _ in rows if not _writable(autograded(student))]
    if unwritable:
        raise GradebookError(f"nothing written: cannot write {', '.join(unwritable[:3])}"
                             f"{' ...' if len(unwritable) > 3 else ''} (permission denied)")

    notes = _Notes()
    recorded: list[str] = []
    with Gradebook(f"sqlite:///{gradebook.resolve()}") as db:
        try:
            entry = db.find_assignment(assignment)
        except MissingEntry:
            raise GradebookError(f"{gradebook} does not know the assignment {assignment}: run "
                                 f"`nbgrader generate_assignment {assignment}` in {course}") from None
        session = db.db
        for student, data in rows:
            folder = folders.get(student)
            timestamp = _timestamp(coursedir, student, folder, assignment)
            target = autograded(student)
            staged: list[_Staged] = []
            try:
                # 1. the files, under temporary names beside their targets: a failure here changes nothing
                written = {}
                for notebook in entry.notebooks:
                    node = _autograded_notebook(notebook.name, folder, data, assignment)
                    written[notebook.name] = node
                    text = nbformat.writes(node)
                    text += "" if text.endswith("\n") else "\n"
                    staged.append(_stage(target / f"{notebook.name}.ipynb", text, mode))
                if timestamp is not None:
                    staged.append(_stage(target / "timestamp.txt", timestamp[1], mode))
                replacing = [s.target for s in staged if s.target.suffix == ".ipynb" and s.target.exists()
                             and not _is_ours(s.target)]

                # 2. the scores, in one transaction (no nbgrader helper that commits on its own)
                if session.get(Student, student) is None:
                    session.add(Student(id=student))
                try:
                    submission = db.find_submission(assignment, student)
                except MissingEntry:
                    # as Gradebook.add_submission mirrors the assignment (without its autoflush SAWarnings)
                    with session.no_autoflush:
                        submission = SubmittedAssignment(assignment=entry,
                                                         student=session.get(Student, student))
                        for notebook in entry.notebooks:
                            submitted = SubmittedNotebook(notebook=notebook, assignment=submission)
                            for cell in notebook.grade_cells:
                                Grade(cell_id=cell.id, notebook=submitted)
                            for cell in [*notebook.solution_cells, *notebook.task_cells]:
                                Comment(cell_id=cell.id, notebook=submitted)
                            for cell in notebook.task_cells:
                                Grade(cell_id=cell.id, notebook=submitted)
                        session.add(submission)
                    session.flush()  # the new grades and comments now know their cells
                if timestamp is not None:
                    submission.timestamp = timestamp[0]
                scores = function_scores(data)
                for submitted in submission.notebooks:
                    cells = {nbgrader_metadata(c).get("grade_id"): c for c in written[submitted.name].cells}
                    for grade in submitted.grades:
                        function = function_of_check(grade.name)
                        if function is None:  # not the isolated grader's: a grader's to give
                            grade.needs_manual_grade = True
                            continue
                        grade.auto_score = scores.get(function, 0.0)
                        grade.needs_manual_grade = grade.manual_score is not None  # as SaveAutoGrades
                    for comment in submitted.comments:
                        cell = cells.get(comment.name)
                        checksum = nbgrader_metadata(cell).get("checksum") if cell is not None else None
                        unchanged = cell is None or (checksum == compute_checksum(cell) and not is_task(cell))
                        comment.auto_comment = "No response." if unchanged else None

                # 3. the late penalty, as AssignLatePenalties computes it from the scores just written
                session.flush()
                session.refresh(submission)
                late = submission.total_seconds_late or 0
                for submitted in submission.notebooks:
                    session.refresh(submitted)
                    submitted.late_submission_penalty = None
                    if late > 0:
                        plugin = penalties.plugin_inst
                        penalty = plugin.late_submission_penalty(student, submitted.score, late)
                        if penalty is not None:  # clamped to [0, score], as AssignLatePenalties does
                            penalty = penalties._check_late_penalty(submitted, penalty)
                            submitted.late_submission_penalty = penalty
                session.commit()
            except Exception as error:  # noqa: BLE001 -- this student's scores are all undone; say who is in
                session.rollback()
                _discard(staged)
                done = f"recorded before it: {', '.join(recorded)}" if recorded else "no student recorded"
                raise GradebookError(f"{student}'s scores are not in the gradebook, nor any after them "
                                     f"({done}): {type(error).__name__}: {error}") from None

            # 4. the files into place (a rename in a folder of the instructor's, read-only file or not)
            for file in staged:
                os.replace(file.temporary, file.target)
            recorded.append(student)
            if replacing:
                notes.replaced.append(student)
            if timestamp is not None:
                notes.timed += 1
            else:
                notes.untimed.append(student)
            if late > 0:
                penalty = sum(nb.late_submission_penalty or 0 for nb in submission.notebooks)
                notes.late.append(f"{student} ({_late(late)} late, penalty {penalty:g})")
    for line in notes.lines(coursedir.autograded_directory):
        echo(line)
    return len(recorded)


def _timestamp(coursedir, student: str, folder: Path | None, assignment: str = ASSIGNMENT) -> tuple[datetime, str] | None:
    """The submission time from ``timestamp.txt`` (the graded folder's, else nbgrader's ``submitted/``).

    Read with nbgrader's own parser; returns the time and the file's text.
    """
    from nbgrader.utils import parse_utc

    places = [folder] if folder is not None else []
    places.append(Path(coursedir.format_path(coursedir.submitted_directory, student, assignment)))
    for place in places:
        path = place / "timestamp.txt"
        text = read_timestamp(place)  # a regular file only: a link could point anywhere
        if text:
            try:
                return parse_utc(text), (path.read_text(encoding="utf-8") if path.is_file() else text)
            except ValueError:
                raise GradebookError(f"{path}: not a time nbgrader can read "
                                     f"({text.strip()[:40]!r})") from None
    return None


def due_date(gradebook: Path, assignment: str = ASSIGNMENT):
    """``assignment``'s due date in ``gradebook`` (a UTC datetime), or None when it has none or cannot be read."""
    from datetime import timezone

    from nbgrader.api import Gradebook, MissingEntry

    if not gradebook.is_file():
        return None
    try:
        with Gradebook(f"sqlite:///{gradebook.resolve()}") as db:
            due = db.find_assignment(assignment).duedate
    except (MissingEntry, Exception):  # noqa: BLE001 -- no due date is what the results then say
        return None
    return None if due is None else due.replace(tzinfo=timezone.utc)
