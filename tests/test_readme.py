"""The README's instructions for instructors, run word for word on a copy of the course.

The shell blocks of "For instructors" -- nbgrader's path, the isolated
grader, the Gradescope bundles -- are read out of README.md and run as they
stand, in a copy of the course with three collected submissions (the
solutions, a classic mistake, the untouched stubs; one of them late), and
what each block promises is checked: nbgrader's export and feedback, the
isolated grader's class file, two bundles that are up to date.
"""

from __future__ import annotations

import csv
import json
import os
import re
import subprocess
from pathlib import Path

import pytest

from autograder.course import ASSIGNMENT, ASSIGNMENTS, ROOT
from autograder.samples import write_student
from tests.jupyter import VENV, copy_course, python_env
from tests.test_course_path import GINA, STUDENTS  # the solutions, a mistake, the stubs

README = (ROOT / "README.md").read_text()
ON_TIME, LATE = "2025-03-01 11:00:00.000000 UTC", "2025-03-02 12:00:00.000000 UTC"  # the README's due date: 03-01 12:00


def shell_blocks(section: str) -> list[str]:
    """The ```sh blocks of the README's section ``section`` (a ``## `` heading), in order."""
    text = README.split(f"\n## {section}\n", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"^```sh\n(.*?)^```$", text, re.S | re.M)


@pytest.fixture(scope="module")
def followed(tmp_path_factory):
    course = copy_course(tmp_path_factory.mktemp("course"))
    (course / ".venv").symlink_to(VENV)  # what the README's `make` set up
    for student, edits in STUDENTS.items():  # handed out and collected, as the block's comment says
        folder = write_student(course / "submitted" / student / ASSIGNMENT, edits)
        (folder / "timestamp.txt").write_text(LATE if student == "gina" else ON_TIME)
    (course / "students.csv").write_text("id\n" + "\n".join(STUDENTS) + "\n")
    env = dict(os.environ, HOME=str(tmp_path_factory.mktemp("home")), **python_env(course))
    env.pop("MPLBACKEND", None)
    for block in shell_blocks("For instructors"):
        done = subprocess.run(["bash", "-euo", "pipefail", "-c", block], cwd=course, env=env, capture_output=True,
                              text=True, timeout=900)
        assert done.returncode == 0, f"{block}\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return course


def test_the_instructors_section_has_the_three_blocks_it_describes():
    blocks = shell_blocks("For instructors")
    assert len(blocks) == 3
    assert "nbgrader autograde matrix_logarithm" in blocks[0] and "autograder grade submitted/" in blocks[1]
    assert all(f"--assignment {a}" in blocks[2] for a in ASSIGNMENTS)


def test_nbgraders_path_as_written_grades_exports_and_gives_feedback(followed):
    course = followed
    with open(course / "grades.csv") as stream:
        rows = {row["student_id"]: row for row in csv.DictReader(stream)}
    assert {s: float(r["raw_score"]) for s, r in rows.items()} == {"frank": 100, "gina": GINA, "hugo": 0}
    assert rows["gina"]["timestamp"].startswith("2025-03-02 12:00") and rows["gina"]["duedate"].startswith("2025-03-01")
    for student in STUDENTS:
        assert sorted(p.name for p in (course / "feedback" / student / ASSIGNMENT).glob("*.html")) == \
            [f"{stem}.html" for stem in ASSIGNMENTS[ASSIGNMENT]]
    assert not (course / "notebooks" / ASSIGNMENT / "timestamp.txt").exists()


def test_the_isolated_grader_as_written_writes_the_class_and_when_each_submitted(followed):
    course = followed
    with open(course / "grading" / "grades.csv") as stream:
        assert {row["student"]: float(row["total"]) for row in csv.DictReader(stream)} == \
            {"frank": 100, "gina": GINA, "hugo": 0}
    for student in STUDENTS:
        assert (course / "grading" / student / "feedback.md").is_file()
    results = json.loads((course / "grading" / "gina" / "results.json").read_text())
    assert results["extra_data"]["submitted_at"].startswith("2025-03-02T12:00")


def test_the_gradescope_bundles_as_written_are_up_to_date(followed):
    course = followed
    for assignment in ASSIGNMENTS:
        bundle = course / f"{assignment}.zip"
        check = subprocess.run([str(Path(VENV) / "bin" / "python"), "-m", "autograder", "gradescope", "--check",
                                str(bundle)], cwd=course, env=dict(os.environ, **python_env(course)),
                               capture_output=True, text=True)
        assert check.returncode == 0 and "is up to date" in check.stdout, check.stdout + check.stderr
