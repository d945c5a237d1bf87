"""The students' workspace ``work/``: seeded from the release, never written over by the kit.

A student's notebook, saved through the lab's contents API as JupyterLab
saves it, survives ``make release`` and ``make demo`` (run for real, in a
copy of the course); the lab and Validate cannot write into ``notebooks/``;
a newer release is offered and taken only on request, the student's copy
kept; work found in ``notebooks/`` is rescued before the release is
regenerated.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from autograder import workspace
from autograder.course import ASSIGNMENT, ASSIGNMENTS, ROOT, nbgrader_metadata
from tests.jupyter import VENV, Lab, copy_course, python_env

ANSWER = "def log3(R):\n    # my own log3, written in the lab\n    return R\n"


def _snapshot(folder: Path) -> dict[str, tuple[bytes, int]]:
    return {p.relative_to(folder).as_posix(): (p.read_bytes(), p.stat().st_mtime_ns)
            for p in sorted(folder.rglob("*")) if p.is_file()}


def _make(course: Path, target: str) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    env.update(python_env(course))
    done = subprocess.run(["make", "--no-print-directory", "-C", str(course), "-o", f"{VENV}/.installed", target,
                           f"VENV={VENV}"], capture_output=True, text=True, env=env, timeout=1200)
    assert done.returncode == 0, f"make {target}:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done


def _answer(notebook: dict, function: str) -> dict:
    return next(c for c in notebook["cells"] if nbgrader_metadata(c).get("grade_id") == function)


def test_a_notebook_saved_in_the_lab_survives_make_release_and_make_demo(tmp_path):
    course = copy_course(tmp_path / "course")
    done = subprocess.run([sys.executable, "-c", "import autograder.course as c; print(c.ROOT)"],
                          env={**os.environ, **python_env(course)}, capture_output=True, text=True, cwd=tmp_path)
    assert done.stdout.strip() == str(course)  # the copy's kit runs, not the installed one
    release = _snapshot(course / "notebooks")
    lab = Lab("lab", course, tmp_path, {"VENV": VENV}, python_env(course))
    try:
        assert f"copied into work/: {ASSIGNMENT}/02_matrix_logarithm.ipynb (from the release)" in lab.output()
        path = f"/api/contents/{ASSIGNMENT}/02_matrix_logarithm.ipynb"
        status, model = lab.request("GET", path)
        assert status == 200, model
        notebook = model["content"]
        _answer(notebook, "log3")["source"] = ANSWER
        status, reply = lab.request("PUT", path, {"type": "notebook", "format": "json", "content": notebook})
        assert status == 200, reply
        for outside in ("/api/contents/notebooks", "/api/contents/solutions", f"/api/contents/..%2Fnotebooks%2F{ASSIGNMENT}"):
            status, _ = lab.request("GET", outside)
            assert status in (400, 403, 404), outside  # the release is not the lab's to write
    finally:
        lab.stop()
    saved = course / "work" / ASSIGNMENT / "02_matrix_logarithm.ipynb"
    edited = saved.read_bytes()
    assert b"my own log3, written in the lab" in edited
    assert _snapshot(course / "notebooks") == release
    for target in ("release", "demo"):
        done = _make(course, target)
        assert saved.read_bytes() == edited, f"make {target} changed the student's notebook"
    assert all((course / "grading" / "results" / a / "reference" / "results.json").is_file()  # the demo did run
                   for a in ASSIGNMENTS)
    assert {k: v[0] for k, v in _snapshot(course / "notebooks").items()} == {k: v[0] for k, v in release.items()}
    assert "up to date with the release" in _make(course, "workspace").stdout


def test_validate_never_writes_into_the_release(tmp_path):
    """nbgrader's Validate on a workspace notebook, from the course as the lab's server runs it."""
    work = tmp_path / "work"
    workspace.sync(work)
    release = _snapshot(ROOT / "notebooks")
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env["PATH"]
    done = subprocess.run([sys.executable, "-m", "nbgrader", "validate", str(work / ASSIGNMENT / "03_homogeneous_transforms.ipynb")],
                          cwd=ROOT, env=env, capture_output=True, text=True)
    assert "VALIDATION FAILED" in done.stdout, done.stdout[-2000:]
    assert _snapshot(ROOT / "notebooks") == release


def _edit_answer(path: Path, function: str, source: str) -> None:
    notebook = nbformat.read(path, as_version=4)
    _answer(notebook, function).source = source
    nbformat.write(notebook, path)


def _release_copy(tmp_path: Path) -> Path:
    release = tmp_path / "notebooks"
    shutil.copytree(ROOT / "notebooks", release)
    return release


def test_a_newer_release_is_offered_and_taken_only_on_request(tmp_path):
    release, work = _release_copy(tmp_path), tmp_path / "work"
    assert len(workspace.sync(work, release).seeded) == sum(map(len, ASSIGNMENTS.values()))  # every notebook
    name = f"{ASSIGNMENT}/02_matrix_logarithm.ipynb"
    _edit_answer(work / name, "log3", ANSWER)
    mine = (work / name).read_bytes()
    assert workspace.sync(work, release).newer == []

    newer = nbformat.read(release / name, as_version=4)  # the maintainers fix a paragraph
    paragraph = next(c for c in newer.cells if c.cell_type == "markdown" and "theta" in c.source)
    paragraph.source += "\n\n(A clearer sentence in the newer release.)"
    nbformat.write(newer, release / name)
    status = workspace.sync(work, release)
    assert status.newer == [name] and status.seeded == []
    assert (work / name).read_bytes() == mine  # offered, not imposed
    assert 'make workspace TAKE="02_matrix_logarithm"' in "\n".join(status.lines())

    lines = workspace.take(["02_matrix_logarithm"], work, release)
    assert "with 1 of your answers carried over" in lines[0]
    taken = nbformat.read(work / name, as_version=4)
    assert any("A clearer sentence in the newer release." in c.source for c in taken.cells)
    assert _answer(taken, "log3").source == ANSWER
    kept = list((work / "kept" / ASSIGNMENT).glob("02_matrix_logarithm-*.ipynb"))
    assert len(kept) == 1 and kept[0].read_bytes() == mine
    assert workspace.sync(work, release).newer == []


def test_a_copy_the_kit_did_not_make_is_judged_by_its_cells(tmp_path):
    release, work = _release_copy(tmp_path), tmp_path / "work"
    (work / ASSIGNMENT).mkdir(parents=True)
    shutil.copy(release / ASSIGNMENT / "01_exponential_coordinates.ipynb", work / ASSIGNMENT)
    _edit_answer(work / ASSIGNMENT / "01_exponential_coordinates.ipynb", "skew", "def skew(omega):\n    return 0\n")
    old = nbformat.read(release / ASSIGNMENT / "03_homogeneous_transforms.ipynb", as_version=4)
    old.cells = [c for c in old.cells if c.cell_type != "markdown"][:-1] + old.cells[-1:]  # an older release
    nbformat.write(old, work / ASSIGNMENT / "03_homogeneous_transforms.ipynb")
    status = workspace.sync(work, release)
    assert status.seeded == [f"{ASSIGNMENT}/02_matrix_logarithm.ipynb", f"{ASSIGNMENT}/04_using_transforms.ipynb",
                             *(f"{a}/{stem}.ipynb" for a, stems in ASSIGNMENTS.items() if a != ASSIGNMENT
                               for stem in stems)]  # the missing ones, the other assignment's too
    assert status.newer == [f"{ASSIGNMENT}/03_homogeneous_transforms.ipynb"]


def test_the_make_target_takes_a_newer_release(tmp_path):
    work = tmp_path / "work"
    workspace.sync(work)
    done = subprocess.run(["make", "--no-print-directory", "-C", str(ROOT), "-o", ".venv/.installed", "workspace",
                           f"WORK={work}", "TAKE=04_using_transforms"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "04_using_transforms.ipynb: the current release, with 0 of your answers carried over" in done.stdout
    assert len(list((work / "kept").rglob("*.ipynb"))) == 1


def test_work_found_in_the_release_is_rescued_before_it_is_regenerated(tmp_path, capsys):
    from autograder.release import main

    course = tmp_path / "course"
    course.mkdir()
    shutil.copy(ROOT / "nbgrader_config.py", course)
    shutil.copytree(ROOT / "solutions", course / "solutions")
    shutil.copytree(ROOT / "notebooks", course / "notebooks")
    edited = course / "notebooks" / ASSIGNMENT / "02_matrix_logarithm.ipynb"
    _edit_answer(edited, "log3", ANSWER)  # a student who worked in notebooks/, saved without running
    run = course / "notebooks" / ASSIGNMENT / "01_exponential_coordinates.ipynb"
    ran = nbformat.read(run, as_version=4)
    ran.cells[2].execution_count, ran.cells[2].outputs = 1, [nbformat.v4.new_output("stream", text="hi\n")]
    nbformat.write(ran, run)
    (course / "work" / ASSIGNMENT).mkdir(parents=True)
    theirs = course / "work" / ASSIGNMENT / "01_exponential_coordinates.ipynb"
    theirs.write_text("{ their own, not to be touched")
    assert main(course) == 0
    said = capsys.readouterr().out
    assert said.count("had work in it") == 2
    assert _answer(nbformat.read(course / "work" / ASSIGNMENT / edited.name, as_version=4), "log3").source == ANSWER
    assert theirs.read_text() == "{ their own, not to be touched"
    kept = list((course / "work" / "kept" / ASSIGNMENT).glob("01_exponential_coordinates-*.ipynb"))
    assert len(kept) == 1 and nbformat.read(kept[0], as_version=4).cells[2].outputs
    for path in (edited, run):  # and the release is nbgrader's again
        assert path.read_bytes() == (ROOT / "notebooks" / ASSIGNMENT / path.name).read_bytes()
