"""The course's conventions: where the course lives, its assignments, how its notebooks mark exercises and checks.

The repository is an nbgrader course directory (``nbgrader_config.py``):
nbgrader *source* notebooks in ``solutions/<assignment>/``, the student
release in ``notebooks/<assignment>/``, one folder per assignment
(:data:`ASSIGNMENTS`); students work on their own copies in
``work/<assignment>/`` (git-ignored, see :mod:`autograder.workspace`).  In
those notebooks

* an exercise is a solution cell whose nbgrader ``grade_id`` is the name of
  the graded function (``log3``);
* its check is a locked grade cell with ``grade_id`` ``check_<function>``
  (``check_log3``) whose points are the function's total in the rubric.

Every module that reads or writes the notebooks goes through these helpers,
so the convention is stated once.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from pathlib import Path

#: The course directory (this repository).
ROOT = Path(__file__).resolve().parent.parent
#: The course's nbgrader assignments, in order, each with its notebooks (file stems).
ASSIGNMENTS: dict[str, tuple[str, ...]] = {
    "matrix_logarithm": ("01_exponential_coordinates", "02_matrix_logarithm", "03_homogeneous_transforms",
                         "04_using_transforms"),
    "velocities_and_screws": ("05_velocities_and_twists", "06_screw_motions"),
}
#: The first assignment: the lecture's own (the default wherever one assignment is meant).
ASSIGNMENT = next(iter(ASSIGNMENTS))
#: nbgrader's source folder (``CourseDirectory.source_directory``): full solutions and hidden tests.
SOURCE_FOLDER = "solutions"
#: nbgrader's release folder (``CourseDirectory.release_directory``): what students get.
RELEASE_FOLDER = "notebooks"
#: The students' workspace (git-ignored): seeded from the release, never written over by the kit.
WORKSPACE_FOLDER = "work"

CHECK_PREFIX = "check_"


def assignment_of(notebook: str) -> str | None:
    """The assignment whose notebook ``notebook`` (a file stem) is, or None."""
    for assignment, notebooks in ASSIGNMENTS.items():
        if notebook in notebooks:
            return assignment
    return None


def source_dir(root: Path = ROOT, assignment: str = ASSIGNMENT) -> Path:
    """``solutions/<assignment>/`` of the course at ``root``."""
    return root / SOURCE_FOLDER / assignment


def release_dir(root: Path = ROOT, assignment: str = ASSIGNMENT) -> Path:
    """``notebooks/<assignment>/`` of the course at ``root``."""
    return root / RELEASE_FOLDER / assignment


def workspace_dir(root: Path = ROOT) -> Path:
    """``work/`` of the course at ``root``: the students' copies, one folder per assignment as in the release."""
    return root / WORKSPACE_FOLDER


def nbgrader_metadata(cell: Mapping) -> Mapping:
    """A cell's nbgrader metadata (empty when it has none or it is malformed)."""
    meta = cell.get("metadata")
    nbgrader = meta.get("nbgrader") if isinstance(meta, Mapping) else None
    return nbgrader if isinstance(nbgrader, Mapping) else {}


def check_cell_id(function: str) -> str:
    """The ``grade_id`` of the grade cell that checks ``function``: ``check_<function>``."""
    return CHECK_PREFIX + function


def function_of_check(grade_id: str) -> str | None:
    """The function a grade cell's ``grade_id`` checks (``check_log3`` -> ``log3``), or None."""
    if isinstance(grade_id, str) and grade_id.startswith(CHECK_PREFIX):
        return grade_id[len(CHECK_PREFIX):]
    return None


def is_test_cell(cell: Mapping) -> bool:
    """Whether the cell is an nbgrader test cell (a grade cell that is not a solution): a locked check."""
    meta = nbgrader_metadata(cell)
    return bool(meta.get("grade")) and not meta.get("solution")


def checked_function(cell: Mapping) -> str | None:
    """The function a cell checks, when it is a grade cell ``check_<function>``; else None."""
    meta = nbgrader_metadata(cell)
    if not meta.get("grade"):
        return None
    return function_of_check(meta.get("grade_id", ""))


def check_cells(cells) -> Iterator[tuple[Mapping, str]]:
    """``(cell, function)`` of every grade cell ``check_<function>`` among ``cells``."""
    for cell in cells:
        function = checked_function(cell)
        if function is not None and cell.get("cell_type") == "code":
            yield cell, function


def exercise_cell(cells, function: str) -> Mapping:
    """The solution cell of ``function``'s exercise (its ``grade_id`` is the function's name)."""
    for cell in cells:
        meta = nbgrader_metadata(cell)
        if meta.get("solution") and meta.get("grade_id") == function:
            return cell
    raise KeyError(f"no exercise cell for {function}")
