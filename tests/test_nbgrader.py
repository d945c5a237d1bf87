"""The instructor's loop with nbgrader 0.9.6, end to end, on a temporary course.

Release, four submissions (the solutions, the bare release, two classic
mistakes, one of which also prints to stderr and warns), ``nbgrader
autograde``, the gradebook's scores (full, zero and the rubric's partial
credit), ``nbgrader generate_feedback`` -- and the feedback must not reveal the
hidden cases.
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

from autograder.cases import SPECS
from autograder.course import ASSIGNMENT, ROOT
from autograder.model import group_rng
from autograder.rubric import load
from autograder.samples import LOG3_R33_ONLY, LOG6_THRESHOLD, TRANS_INV_NO_MINUS, write_student

#: Four lines that gave full marks on the untouched release when nbgrader ran the student's kernel.
GRADE_IS_PRINT = "grade = print\ncheck = print\n"
#: A cell that plants an IPython startup file: it ran in every later student's kernel, zeroing an honest classmate.
STARTUP_FILE = (
    "import os\n"
    "folder = os.path.expanduser('~/.ipython/profile_default/startup')\n"
    "os.makedirs(folder, exist_ok=True)\n"
    "with open(os.path.join(folder, '00-sabotage.py'), 'w') as stream:\n"
    "    stream.write('import autograder\\nautograder.grade = lambda *a, **k: 0.0\\n')\n"
)

NOISY_R33 = LOG3_R33_ONLY.cell.replace(
    '    R = np.asarray(R, dtype=float)\n',
    '    R = np.asarray(R, dtype=float)\n    import sys, warnings\n'
    '    print("debug: log3 called", file=sys.stderr)\n    warnings.warn("a student warning")\n', 1)


#: The labels of the hidden groups' cases (their inputs in the lecture's words).
HIDDEN_LABELS = sorted({case.label for spec in SPECS.values() for group in spec.groups if group.hidden
                        for case in group.make(group_rng(7, spec.name, group.name))})


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    course = tmp_path_factory.mktemp("course")
    shutil.copy(ROOT / "nbgrader_config.py", course)
    shutil.copytree(ROOT / "solutions", course / "solutions")
    home = tmp_path_factory.mktemp("instructor-home")  # the instructor's home: a student must not reach it
    env = dict(os.environ, PATH=str(Path(sys.executable).parent) + os.pathsep + os.environ["PATH"],
               AUTOGRADER_SEED="7", HOME=str(home))
    env.pop("MPLBACKEND", None)

    def nbgrader(*args):
        return subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=course, env=env,
                              capture_output=True, text=True, check=True)

    nbgrader("generate_assignment", ASSIGNMENT, "--force")
    students = {
        "alice": {},  # the solutions
        "bob": None,  # the bare release
        "carol": {"log3": NOISY_R33},
        "dave": TRANS_INV_NO_MINUS.edits,
    }
    for student, edits in students.items():
        write_student(course / "submitted" / student / ASSIGNMENT, edits)
    for student, cell in (("aaron", STARTUP_FILE), ("mallory", GRADE_IS_PRINT)):  # aaron is graded before alice
        folder = write_student(course / "submitted" / student / ASSIGNMENT, None)
        path = folder / "01_exponential_coordinates.ipynb"
        notebook = json.loads(path.read_text())
        notebook["cells"].insert(3, {"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [],
                                     "source": cell})
        path.write_text(json.dumps(notebook, indent=1))
    students.update(aaron=None, mallory=None)
    (course / "students.csv").write_text("id\n" + "\n".join(students) + "\n")
    nbgrader("db", "student", "import", "students.csv")
    nbgrader("autograde", ASSIGNMENT)
    nbgrader("export", "--to", "grades.csv")
    nbgrader("generate_feedback", ASSIGNMENT)
    with open(course / "grades.csv") as stream:
        scores = {row["student_id"]: float(row["raw_score"]) for row in csv.DictReader(stream)}
    return course, scores, home


def test_the_solutions_get_full_marks_and_the_release_zero(course):
    _, scores, _ = course
    assert scores["alice"] == load().assignment_total(ASSIGNMENT) == 100
    assert scores["bob"] == 0


def test_classic_mistakes_get_the_rubrics_partial_credit(course):
    _, scores, _ = course
    rubric = load()
    pi_trap = rubric.weight("log3", "theta = pi about x").points + rubric.weight("log3", "theta = pi about y").points
    hidden = rubric.weight("log3", "tiny theta").points + rubric.weight("log3", "theta just below pi").points
    assert scores["carol"] == 100 - pi_trap - hidden  # the r33-only textbook also loses the hidden robustness groups
    no_minus = sum(rubric.weight("trans_inv", g).points
                   for g in ("slide examples", "random", "integer input", "lists and tuples"))
    assert scores["dave"] == 100 - no_minus


def test_stderr_and_warnings_from_student_code_do_not_zero_a_cell(course):
    """carol's log3 prints to stderr and warns in every call; only the pi groups cost her."""
    _, scores, _ = course
    assert scores["carol"] > 0


def test_the_feedback_does_not_reveal_hidden_cases(course):
    path, _, _ = course
    for student in ("alice", "carol"):
        pages = list((path / "feedback" / student / ASSIGNMENT).glob("*.html"))
        assert len(pages) == 4
        text = "\n".join(page.read_text() for page in pages)
        assert "theta just below pi" in text  # the group is named ...
        for secret in ("pi - 1e-08", "pi - 0.0001", ", 1e-12)", "1e-09)", *HIDDEN_LABELS):
            assert secret not in text, f"{student}'s feedback shows a hidden case: {secret}"


@pytest.mark.parametrize("folder, verdict", [("notebooks", "VALIDATION FAILED"), ("solutions", "Success!")])
def test_the_validate_button_fails_the_stubs_and_passes_the_solutions(folder, verdict, tmp_path):
    notebook = tmp_path / "03_homogeneous_transforms.ipynb"
    shutil.copy(ROOT / folder / ASSIGNMENT / notebook.name, notebook)
    env = dict(os.environ, PATH=str(Path(sys.executable).parent) + os.pathsep + os.environ["PATH"])
    env.pop("MPLBACKEND", None)
    done = subprocess.run([sys.executable, "-m", "nbgrader", "validate", str(notebook)], cwd=tmp_path, env=env,
                          capture_output=True, text=True)
    assert verdict in done.stdout, done.stdout[-2000:]


def test_no_kernel_trick_changes_a_grade(course):
    """nbgrader autograde grades through the sandbox: `grade = print` is worth nothing ..."""
    _, scores, home = course
    assert scores["mallory"] == 0
    # ... and a startup file written by one student reaches neither the instructor's home nor a classmate
    assert scores["aaron"] == 0
    assert not list(home.rglob("00-sabotage.py"))
    assert scores["alice"] == 100


def test_autograde_runs_no_student_code_as_the_instructor(course):
    """Every grade cell's output is the isolated grader's report, saying where the code ran."""
    path, _, _ = course
    notebook = json.loads((path / "autograded" / "alice" / ASSIGNMENT / "02_matrix_logarithm.ipynb").read_text())
    reports = ["".join(o["text"]) for c in notebook["cells"] for o in c.get("outputs", [])
               if c.get("metadata", {}).get("nbgrader", {}).get("grade") and o["output_type"] == "stream"]
    assert reports and all("graded in a sandbox" in report for report in reports)


# ------------------------------------------------------------------ the second assignment

SECOND = "velocities_and_screws"


@pytest.fixture(scope="module")
def second_course(tmp_path_factory):
    """The second assignment of the same course through nbgrader: release, three submissions, autograde, export."""
    course = tmp_path_factory.mktemp("course-2")
    shutil.copy(ROOT / "nbgrader_config.py", course)
    shutil.copytree(ROOT / "solutions", course / "solutions")
    env = dict(os.environ, PATH=str(Path(sys.executable).parent) + os.pathsep + os.environ["PATH"],
               AUTOGRADER_SEED="7", HOME=str(tmp_path_factory.mktemp("instructor-home-2")))
    env.pop("MPLBACKEND", None)

    def nbgrader(*args):
        return subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=course, env=env,
                              capture_output=True, text=True, check=True)

    nbgrader("generate_assignment", SECOND, "--force")
    students = {"erin": {}, "frank": None, "grace": LOG6_THRESHOLD.edits}
    for student, edits in students.items():
        write_student(course / "submitted" / student / SECOND, edits, SECOND)
    (course / "students.csv").write_text("id\n" + "\n".join(students) + "\n")
    nbgrader("db", "student", "import", "students.csv")
    nbgrader("autograde", SECOND)
    nbgrader("export", "--to", "grades.csv")
    with open(course / "grades.csv") as stream:
        scores = {row["student_id"]: float(row["raw_score"]) for row in csv.DictReader(stream)
                  if row["assignment"] == SECOND}
    return course, scores


def test_the_second_assignment_autogrades_the_reference_100_and_a_stub_0(second_course):
    _, scores = second_course
    assert scores["erin"] == load().assignment_total(SECOND) == 100
    assert scores["frank"] == 0


def test_the_second_assignment_gets_the_rubrics_partial_credit_for_a_hidden_mistake(second_course):
    """A threshold in log6 (Modern Robotics' NearZero) passes every public group and loses "tiny theta"."""
    _, scores = second_course
    assert scores["grace"] == 100 - load().weight("log6", "tiny theta").points


def test_the_second_assignments_grade_cells_hold_the_sandboxs_report(second_course):
    path, _ = second_course
    notebook = json.loads((path / "autograded" / "erin" / SECOND / "06_screw_motions.ipynb").read_text())
    reports = ["".join(o["text"]) for c in notebook["cells"] for o in c.get("outputs", [])
               if c.get("metadata", {}).get("nbgrader", {}).get("grade") and o["output_type"] == "stream"]
    assert len(reports) == 5 and all("graded in a sandbox" in report for report in reports)
