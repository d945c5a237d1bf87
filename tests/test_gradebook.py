"""The isolated grader's scores in nbgrader's gradebook, written as nbgrader writes them.

Read back with ``nbgrader export``; ``nbgrader generate_feedback`` renders the
grader's reports; a student first recorded by the grader needs no manual
grading; all of a student's scores or none; and, run by an instructor who is
not root on a course nbgrader has already autograded (its files read-only),
the notebooks are replaced with a message and the submission times give
nbgrader's late penalty.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from autograder.cases import specs_of
from autograder.course import ASSIGNMENT, ROOT
from autograder.errors import GradebookError
from autograder.rubric import load
from autograder.samples import TRANS_INV_NO_MINUS, build, write_student
from tests import unprivileged

STUDENTS = ["reference", "pi-trap-r33", "inverse-no-minus", "bare-release"]


def _nbgrader(course: Path, *args):
    env = dict(os.environ, PATH=str(Path(sys.executable).parent) + os.pathsep + os.environ["PATH"])
    return subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=course, env=env,
                          capture_output=True, text=True, check=True)


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    course = tmp_path_factory.mktemp("course")
    shutil.copy(ROOT / "nbgrader_config.py", course)
    shutil.copytree(ROOT / "solutions", course / "solutions")
    _nbgrader(course, "generate_assignment", ASSIGNMENT, "--force")
    samples = tmp_path_factory.mktemp("samples")
    build(samples, STUDENTS)
    out = tmp_path_factory.mktemp("out")
    done = subprocess.run([sys.executable, "-m", "autograder", "grade", str(samples), "--out", str(out), "--seed", "5",
                           "--quiet", "--gradebook", str(course / "gradebook.db")], capture_output=True, text=True,
                          cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert "Gradebook: 4 students' scores written" in done.stdout
    assert "Warning" not in done.stderr, done.stderr  # not even the SAWarnings of nbgrader's add_submission
    return course, out


def test_nbgrader_export_reads_the_isolated_graders_scores(course):
    path, out = course
    _nbgrader(path, "export", "--to", "exported.csv")
    with open(path / "exported.csv") as stream:
        exported = {row["student_id"]: float(row["raw_score"]) for row in csv.DictReader(stream)}
    ours = {s: json.loads((out / s / "results.json").read_text())["score"] for s in STUDENTS}
    assert exported == ours
    assert exported["reference"] == 100 and exported["bare-release"] == 0


def test_generate_feedback_renders_the_graders_reports(course):
    path, _ = course
    _nbgrader(path, "generate_feedback", ASSIGNMENT)
    pages = list((path / "feedback" / "pi-trap-r33" / ASSIGNMENT).glob("*.html"))
    assert len(pages) == 4
    html = (path / "feedback" / "pi-trap-r33" / ASSIGNMENT / "02_matrix_logarithm.html").read_text()
    assert "graded by the isolated grader" in html and "FAIL  theta = pi about x" in html


def test_a_gradebook_without_the_assignment_is_a_clear_error(tmp_path):
    samples = tmp_path / "samples"
    build(samples, ["reference"])
    done = subprocess.run([sys.executable, "-m", "autograder", "grade", str(samples), "--out", str(tmp_path / "out"),
                           "--quiet", "--gradebook", str(tmp_path / "missing.db")], capture_output=True, text=True,
                          cwd=ROOT)
    assert done.returncode == 2
    assert "no such gradebook" in done.stderr and (tmp_path / "out" / "reference" / "results.json").exists()


def _gradebook(course: Path):
    from nbgrader.api import Gradebook

    return Gradebook(f"sqlite:///{course / 'gradebook.db'}")


def test_a_student_first_recorded_by_the_grader_needs_no_manual_grading(course):
    """As SaveAutoGrades: a score from the grader needs no human; a stub left as released is "No response."."""
    path, _ = course
    with _gradebook(path) as db:
        for student in STUDENTS:
            submission = db.find_submission(ASSIGNMENT, student)
            assert not submission.needs_manual_grade, student
            grades = [g for nb in submission.notebooks for g in nb.grades]
            assert len(grades) == len(specs_of(ASSIGNMENT)) and not any(g.needs_manual_grade for g in grades)
            assert all(g.auto_score is not None for g in grades)
        untouched = [c.auto_comment for nb in db.find_submission(ASSIGNMENT, "bare-release").notebooks
                     for c in nb.comments]
        answered = [c.auto_comment for nb in db.find_submission(ASSIGNMENT, "reference").notebooks
                    for c in nb.comments]
    assert untouched and set(untouched) == {"No response."}
    assert set(answered) == {None}


def _scores(course: Path, student: str) -> list:
    with _gradebook(course) as db:
        return sorted((g.notebook.name, g.name, g.auto_score) for nb in db.find_submission(ASSIGNMENT, student).notebooks
                      for g in nb.grades)


@pytest.mark.parametrize("fail_at", ["a notebook file", "the scores"])
def test_all_of_a_students_scores_or_none(course, tmp_path, monkeypatch, fail_at):
    """A failure in the middle of a student leaves the gradebook and autograded/ as they were."""
    from autograder import gradebook

    source, out = course
    copy = tmp_path / "course"
    shutil.copytree(source, copy)
    before = _scores(copy, "pi-trap-r33")
    files = {p: p.read_bytes() for p in (copy / "autograded" / "pi-trap-r33").rglob("*") if p.is_file()}
    better = json.loads((out / "reference" / "results.json").read_text())  # pi-trap-r33 regraded at 100
    calls = []
    if fail_at == "a notebook file":
        stage = gradebook._stage

        def failing_stage(*args, **kwargs):
            calls.append(1)
            if len(calls) == 3:
                raise OSError(28, "No space left on device")
            return stage(*args, **kwargs)

        monkeypatch.setattr(gradebook, "_stage", failing_stage)
    else:
        import nbgrader.utils

        checksum = nbgrader.utils.compute_checksum

        def failing_checksum(cell):
            calls.append(1)
            if len(calls) == 5:  # after the first notebooks' grades are set
                raise RuntimeError("the disk went away")
            return checksum(cell)

        monkeypatch.setattr(nbgrader.utils, "compute_checksum", failing_checksum)
    with pytest.raises(GradebookError, match="pi-trap-r33's scores are not in the gradebook"):
        gradebook.record(copy / "gradebook.db", [("pi-trap-r33", better)], {"pi-trap-r33": None}, echo=lambda _: None)
    assert calls
    assert _scores(copy, "pi-trap-r33") == before
    after = {p: p.read_bytes() for p in (copy / "autograded" / "pi-trap-r33").rglob("*") if p.is_file()}
    assert after == files  # no notebook replaced, no temporary file left


# -- an instructor who is not root -----------------------------------------------------------------

DUE = "2025-03-01 12:00:00 UTC"
ON_TIME, LATE = "2025-03-01 11:59:00.000000 UTC", "2025-03-03 09:30:00.000000 UTC"
#: What the missing minus of -R^T p costs (the groups that catch it), by the rubric.
NO_MINUS_LOSES = sum(load().weight("trans_inv", g).points
                     for g in ("slide examples", "random", "integer input", "lists and tuples"))


@pytest.fixture(scope="module")
def instructors_course():
    """A course of the instructor's own: nbgrader has autograded alice (read-only files), then the grader runs.

    alice: the solutions, on time, already autograded by nbgrader; bob: the
    trans_inv mistake, two days late; carol: the solutions, no timestamp.txt.
    The course gives late work zero (``LateSubmissionPlugin.penalty_method``).
    """
    reason = unprivileged.unavailable()
    if reason:
        pytest.skip(reason)
    import tempfile

    base = Path(tempfile.mkdtemp(prefix="coursekit-instructor-"))
    try:
        course, home = base / "course", base / "home"
        home.mkdir()
        course.mkdir()
        shutil.copytree(ROOT / "solutions", course / "solutions")
        (course / "nbgrader_config.py").write_text((ROOT / "nbgrader_config.py").read_text()
                                                   + '\nc.LateSubmissionPlugin.penalty_method = "zero"\n')
        for student, edits, stamp in (("alice", {}, ON_TIME), ("bob", TRANS_INV_NO_MINUS.edits, LATE),
                                      ("carol", {}, None)):
            folder = write_student(course / "submitted" / student / ASSIGNMENT, edits)
            if stamp:
                (folder / "timestamp.txt").write_text(stamp)
        (course / "students.csv").write_text("id\nalice\nbob\ncarol\n")
        unprivileged.give(base)

        def nbgrader(*args):
            return unprivileged.run(["python", "-m", "nbgrader", *args], course, home)

        nbgrader("generate_assignment", ASSIGNMENT, "--force")
        nbgrader("db", "assignment", "add", ASSIGNMENT, f"--duedate={DUE}")
        nbgrader("db", "student", "import", "students.csv")
        nbgrader("autograde", ASSIGNMENT, "--student", "alice")
        autograded = course / "autograded" / "alice" / ASSIGNMENT
        modes = {p.name: p.stat().st_mode & 0o777 for p in autograded.glob("*.ipynb")}
        assert len(modes) == 4 and set(modes.values()) == {0o444}  # what made the old writer fail half-way
        done = unprivileged.run(["python", "-m", "autograder", "grade", str(course / "submitted"), "--out",
                                 str(course / "grading"), "--seed", "5", "--quiet", "--gradebook",
                                 str(course / "gradebook.db")], ROOT, home, check=False)
        nbgrader("export", "--to", "exported.csv")
        nbgrader("generate_feedback", ASSIGNMENT, "--student", "alice")
        yield course, done
    finally:
        shutil.rmtree(base, ignore_errors=True)


def test_an_instructor_who_is_not_root_records_the_whole_class(instructors_course):
    course, done = instructors_course
    assert done.returncode == 0, done.stderr[-3000:]
    assert "Gradebook: 3 students' scores written" in done.stdout
    assert "Traceback" not in done.stderr
    for student in ("alice", "bob", "carol"):
        assert len(_scores(course, student)) == len(specs_of(ASSIGNMENT))
    assert {s for _, _, s in _scores(course, "carol")} != {None}


def test_nbgraders_read_only_notebooks_are_replaced_and_said_so(instructors_course):
    import nbformat

    course, done = instructors_course
    assert "replaced nbgrader's own autograded notebooks of 1 student(s) (alice)" in done.stdout
    for student in ("alice", "bob", "carol"):
        for path in (course / "autograded" / student / ASSIGNMENT).glob("*.ipynb"):
            assert path.stat().st_mode & 0o777 == 0o444, path  # as read-only as nbgrader leaves them
            assert "autograder" in nbformat.read(path, as_version=4).metadata, path
    html = (course / "feedback" / "alice" / ASSIGNMENT / "02_matrix_logarithm.html").read_text()
    assert "graded by the isolated grader" in html


def test_submission_times_give_nbgraders_late_penalty_in_the_export(instructors_course):
    course, done = instructors_course
    with open(course / "exported.csv") as stream:
        rows = {row["student_id"]: row for row in csv.DictReader(stream)}
    assert rows["bob"]["timestamp"].startswith("2025-03-03 09:30:00")
    raw = 100 - NO_MINUS_LOSES  # the mistake's groups of trans_inv
    assert float(rows["bob"]["raw_score"]) == raw and float(rows["bob"]["late_submission_penalty"]) == raw
    assert float(rows["bob"]["score"]) == 0  # the course's policy: late work scores zero
    assert rows["alice"]["timestamp"].startswith("2025-03-01 11:59:00")
    assert float(rows["alice"]["late_submission_penalty"]) == 0 and float(rows["alice"]["score"]) == 100
    assert rows["carol"]["timestamp"] == "" and float(rows["carol"]["score"]) == 100
    assert f"late: bob (1 d 21 h late, penalty {100 - NO_MINUS_LOSES:g})" in done.stdout
    assert "no timestamp.txt for 1 student(s) (carol)" in done.stdout
    assert (course / "autograded" / "bob" / ASSIGNMENT / "timestamp.txt").read_text() == LATE
