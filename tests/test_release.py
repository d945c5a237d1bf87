"""The course's notebooks as files: the release is exactly nbgrader's output, nothing leaks, every
function has its stub and its check, no notebook carries outputs."""

from __future__ import annotations

import ast
import json
import re
import shutil
from pathlib import Path

import pytest

from autograder.cases import SPECS
from autograder.course import ASSIGNMENTS, ROOT, assignment_of, check_cells, nbgrader_metadata, release_dir, source_dir
from autograder.release import generate
from autograder.rubric import load

#: Every notebook of the course, in order: the two assignments' (01-04 and 05-06).
STEMS = [stem for stems in ASSIGNMENTS.values() for stem in stems]


def notebook(folder: Path | str, stem: str) -> dict:
    """A notebook of the course; ``folder`` is "solutions" or "release" (or a folder of that assignment)."""
    if folder in ("solutions", "release"):
        folder = (source_dir if folder == "solutions" else release_dir)(assignment=assignment_of(stem))
    return json.loads((folder / f"{stem}.ipynb").read_text())


def source(cell: dict) -> str:
    return "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]


@pytest.mark.parametrize("assignment", list(ASSIGNMENTS))
def test_every_assignments_notebooks_are_there_in_both_folders(assignment):
    assert sorted(p.stem for p in source_dir(assignment=assignment).glob("*.ipynb")) == list(ASSIGNMENTS[assignment])
    assert sorted(p.stem for p in release_dir(assignment=assignment).glob("*.ipynb")) == list(ASSIGNMENTS[assignment])
    assert len(ASSIGNMENTS) == 2 and len(STEMS) == 6


def test_the_committed_release_is_exactly_what_nbgrader_generates(tmp_path):
    shutil.copy(ROOT / "nbgrader_config.py", tmp_path)
    shutil.copytree(ROOT / "solutions", tmp_path / "solutions")
    for assignment, stems in ASSIGNMENTS.items():
        generate(tmp_path, assignment)
        for stem in stems:
            made = (tmp_path / "notebooks" / assignment / f"{stem}.ipynb").read_bytes()
            committed = (release_dir(assignment=assignment) / f"{stem}.ipynb").read_bytes()
            assert made == committed, f"notebooks/{assignment}/{stem}.ipynb is not what `make release` makes"


@pytest.mark.parametrize("folder", ["solutions", "release"])
@pytest.mark.parametrize("stem", STEMS)
def test_no_committed_notebook_carries_outputs_or_execution_counts(folder, stem):
    for cell in notebook(folder, stem)["cells"]:
        if cell["cell_type"] == "code":
            assert cell["outputs"] == [] and cell["execution_count"] is None


@pytest.mark.parametrize("stem", STEMS)
def test_the_release_holds_no_solution_code_and_no_hidden_tests(stem):
    text = json.dumps(notebook("release", stem))
    for marker in ("BEGIN SOLUTION", "END SOLUTION", "BEGIN HIDDEN TESTS", "grade("):
        assert marker not in text
    stubs = [source(c) for c in notebook("release", stem)["cells"] if nbgrader_metadata(c).get("solution")]
    assert stubs and all("raise NotImplementedError()" in s for s in stubs)


def test_every_graded_function_has_its_stub_and_its_check_with_the_rubrics_points():
    rubric = load()
    for spec in SPECS.values():
        solution = notebook("solutions", spec.notebook)
        release = notebook("release", spec.notebook)
        stub = [c for c in release["cells"] if nbgrader_metadata(c).get("grade_id") == spec.name]
        assert len(stub) == 1 and nbgrader_metadata(stub[0])["solution"], spec.name
        if spec.kind == "function":
            assert re.search(rf"^def {spec.name}\(", source(stub[0]), re.M), f"the stub of {spec.name}"
        checks = {f: c for c, f in check_cells(_node(solution).cells)}
        assert spec.name in checks, f"no check cell for {spec.name}"
        cell = checks[spec.name]
        assert cell.metadata.nbgrader["points"] == rubric.function_points(spec.name)
        assert cell.metadata.nbgrader["locked"]
        text = source(cell)
        target = "globals()" if spec.kind == "values" else spec.name
        assert f'check("{spec.name}", {target})' in text
        hidden = text.split("### BEGIN HIDDEN TESTS")[1]
        assert f'grade("{spec.name}", {target})' in hidden


def test_every_exercise_title_states_the_rubrics_points():
    from autograder.release import TITLE, exercise_titles

    rubric = load()
    seen = set()
    for stem in STEMS:
        import nbformat

        path = source_dir(assignment=assignment_of(stem)) / f"{stem}.ipynb"
        for cell, function in exercise_titles(nbformat.read(path, as_version=4)):
            points = float(TITLE.search(source(cell)).group(2))
            assert points == rubric.function_points(function), f"{stem}: the title of {function} says {points}"
            seen.add(function)
    assert seen == set(SPECS)


def _node(data: dict):
    import nbformat

    return nbformat.from_dict(data)


LIBRARIES_RULE = ("scores zero", "scipy.linalg.expm", "Modern Robotics", "rigidbody", "to check your work, is fine")


@pytest.mark.parametrize("stem", [s for s in STEMS if assignment_of(s) == "velocities_and_screws"])
def test_the_second_assignments_how_to_work_states_the_libraries_rule(stem):
    how = source(notebook("solutions", stem)["cells"][1])
    assert all(phrase in how for phrase in LIBRARIES_RULE), how
    first = source(notebook("solutions", "01_exponential_coordinates")["cells"][1])
    assert how.startswith(first.split("*hint*")[0])  # the same explanations as notebooks 1-4


@pytest.mark.parametrize("stem", STEMS)
def test_each_notebook_reads_as_the_style_asks(stem):
    cells = notebook("solutions", stem)["cells"]
    assert cells[0]["cell_type"] == "markdown" and source(cells[0]).startswith(f"# {int(stem[:2])}. ")
    assert "**How to work.**" in source(cells[1])
    setup = next(c for c in cells if c["cell_type"] == "code")
    assert nbgrader_metadata(setup).get("grade_id") == "setup" and nbgrader_metadata(setup).get("locked")
    assert "from autograder import check, grade" in source(setup)
    exercises = [source(c) for c in cells if c["cell_type"] == "markdown" and "**Exercise " in source(c)]
    assert exercises and all(re.search(r"\*\*Exercise \d+ \([\d.]+ points?\)\.\*\*", e) for e in exercises)
    assert any("plt.show()" in source(c) for c in cells), "no figure"
    assert source(cells[-1]).lstrip().startswith("## Summary")


@pytest.mark.parametrize("stem", STEMS)
def test_example_cells_never_call_the_students_functions(stem):
    """In the release those are stubs: an example that called one would fail there."""
    graded = [name for name, spec in SPECS.items() if spec.notebook == stem and spec.kind == "function"]
    for cell in notebook("solutions", stem)["cells"]:
        meta = nbgrader_metadata(cell)
        if cell["cell_type"] != "code" or meta.get("solution") or meta.get("grade"):
            continue
        called = {node.func.id for node in ast.walk(ast.parse(source(cell)))
                  if isinstance(node, ast.Call) and isinstance(node.func, ast.Name)}
        assert not called & set(graded), f"an example calls {called & set(graded)}: {source(cell)[:80]}"
