"""An instructor's whole path through a course, as one instructor who is not root walks it, end to end.

Release, collect (nbgrader's layout, with timestamps), ``nbgrader autograde``
(which grades through the sandbox), the isolated grader into the gradebook,
one student regraded, the rubric changed and the class regraded, ``nbgrader
export``, and a Gradescope bundle run in a Gradescope-like root -- every step
in a course folder of the instructor's own, every command as the instructor,
and the same student's score agreeing wherever it is read.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import sys
import tempfile
import zipfile
from pathlib import Path

import pytest

from autograder.course import ASSIGNMENT, ROOT
from autograder.rubric import load
from autograder.samples import TRANS_INV_NO_MINUS, write_student
from tests import unprivileged

STUDENTS = {"frank": {}, "gina": TRANS_INV_NO_MINUS.edits, "hugo": None}  # solutions, a mistake, the stubs
STAMP = "2026-12-20 10:00:00.000000 UTC"
GINA = 100 - sum(load().weight("trans_inv", g).points
                 for g in ("slide examples", "random", "integer input", "lists and tuples"))


def _scores(path: Path) -> dict[str, float]:
    """student -> total, from a grades.csv (the isolated grader's or nbgrader's export)."""
    with open(path) as stream:
        rows = list(csv.DictReader(stream))
    key = "student" if "student" in rows[0] else "student_id"
    total = "total" if "total" in rows[0] else "raw_score"
    return {row[key]: float(row[total]) for row in rows}


@pytest.fixture(scope="module")
def walked():
    reason = unprivileged.unavailable()
    if reason:
        pytest.skip(reason)
    base = Path(tempfile.mkdtemp(prefix="coursekit-path-"))
    course, home = base / "course", base / "home"
    home.mkdir()
    course.mkdir()
    shutil.copytree(ROOT / "solutions", course / "solutions")
    shutil.copy(ROOT / "nbgrader_config.py", course)
    shutil.copy(ROOT / "autograder" / "rubric.toml", course / "rubric.toml")
    for student, edits in STUDENTS.items():  # collected into nbgrader's layout
        folder = write_student(course / "submitted" / student / ASSIGNMENT, edits)
        (folder / "timestamp.txt").write_text(STAMP)
    (course / "students.csv").write_text("id\n" + "\n".join(STUDENTS) + "\n")
    unprivileged.give(base)
    steps: dict[str, object] = {}

    def run(*args, cwd=course, check=True):
        return unprivileged.run(["python", *args], cwd, home, check=check)

    try:
        run("-m", "nbgrader", "generate_assignment", ASSIGNMENT, "--force")
        run("-m", "nbgrader", "db", "student", "import", "students.csv")
        steps["autograde"] = run("-m", "nbgrader", "autograde", ASSIGNMENT)
        run("-m", "nbgrader", "export", "--to", "after-autograde.csv")
        grade = ["-m", "autograder", "grade", str(course / "submitted"), "--out", str(course / "grading"), "--quiet"]
        steps["grade"] = run(*grade, "--seed", "3", "--gradebook", str(course / "gradebook.db"), cwd=ROOT)
        steps["class after grading"] = (course / "grading" / "grades.csv").read_text()
        steps["regrade one"] = run("-m", "autograder", "grade", str(course / "submitted" / "gina"), "--out",
                                   str(course / "grading"), "--quiet", "--force", cwd=ROOT)
        steps["class after regrading one"] = (course / "grading" / "grades.csv").read_text()
        rubric = (course / "rubric.toml").read_text()
        (course / "rubric.toml").write_text(rubric.replace("matrix_logarithm = 100", "matrix_logarithm = 101")
                                            .replace('[skew]\n"slide examples" = 1\n', '[skew]\n"slide examples" = 2\n'))
        steps["rubric changed"] = run(*grade, "--rubric", str(course / "rubric.toml"), cwd=ROOT)
        run("-m", "nbgrader", "export", "--to", "exported.csv")
        # Gradescope: the bundle built by the instructor, run in a root laid out as Gradescope's
        run("-m", "autograder", "gradescope", "--out", str(base / "autograder.zip"), cwd=ROOT)
        root = base / "gradescope"
        with zipfile.ZipFile(base / "autograder.zip") as bundle:
            bundle.extractall(root / "source")
        shutil.copytree(course / "submitted" / "gina" / ASSIGNMENT, root / "submission")
        (root / "results").mkdir()
        unprivileged.give(base)
        steps["gradescope"] = unprivileged.run(
            ["bash", str(root / "source" / "run_autograder")], root, home, check=False,
            env={"AUTOGRADER_ROOT": str(root), "AUTOGRADER_PYTHON": sys.executable})
        steps["gradescope results"] = json.loads((root / "results" / "results.json").read_text())
        yield course, steps
    finally:
        shutil.rmtree(base, ignore_errors=True)


def test_nbgrader_autograde_and_the_isolated_grader_agree(walked):
    course, steps = walked
    assert "Traceback" not in steps["autograde"].stderr
    assert "Gradebook: 3 students' scores written" in steps["grade"].stdout
    expected = {"frank": 100, "gina": GINA, "hugo": 0}
    assert _scores(course / "after-autograde.csv") == expected  # nbgrader, grading through the sandbox
    assert _scores(course / "exported.csv") == expected  # the isolated grader's, written into the gradebook
    assert "3 graded" in steps["grade"].stdout


def test_regrading_one_student_keeps_the_whole_class(walked):
    course, steps = walked
    assert "1 graded" in steps["regrade one"].stdout
    assert steps["class after regrading one"] == steps["class after grading"]


def test_a_rubric_change_regrades_everyone_and_says_so(walked):
    course, steps = walked
    assert "3 regraded" in steps["rubric changed"].stdout
    assert _scores(course / "grading" / "grades.csv") == {"frank": 101, "gina": GINA + 1, "hugo": 0}
    results = json.loads((course / "grading" / "frank" / "results.json").read_text())
    assert results["max_score"] == 101 and results["extra_data"]["submitted_at"].startswith("2026-12-20T10:00")


def test_the_gradescope_bundle_grades_as_the_course_does(walked):
    _, steps = walked
    assert steps["gradescope"].returncode == 0, steps["gradescope"].stderr[-2000:]
    assert steps["gradescope results"]["score"] == GINA
