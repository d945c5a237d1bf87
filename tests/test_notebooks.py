"""The notebooks run: every solution notebook top to bottom without an error (all its checks pass and
its figures render), every release notebook with errors only in its stubs and their check cells."""

from __future__ import annotations

import json
import time

import nbformat
import pytest
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError

from autograder.course import ASSIGNMENTS, assignment_of, release_dir, source_dir

#: Every notebook of the course, both assignments.
STEMS = [stem for stems in ASSIGNMENTS.values() for stem in stems]


def path_of(stem: str, release: bool = False):
    folder = (release_dir if release else source_dir)(assignment=assignment_of(stem))
    return folder / f"{stem}.ipynb"


def run(path, allow_errors: bool, tmp_path, monkeypatch):
    monkeypatch.delenv("MPLBACKEND", raising=False)  # the inline backend, as in JupyterLab
    notebook = nbformat.read(path, as_version=4)
    client = NotebookClient(notebook, timeout=120, kernel_name="python3", allow_errors=allow_errors,
                            resources={"metadata": {"path": str(tmp_path)}})
    started = time.perf_counter()
    client.execute()
    return notebook, time.perf_counter() - started


def errors(notebook) -> list[tuple[int, str]]:
    found = []
    for index, cell in enumerate(notebook.cells):
        for output in cell.get("outputs", []):
            if output.output_type == "error":
                found.append((index, output.ename))
    return found


def text_of(cell) -> str:
    parts = []
    for output in cell.get("outputs", []):
        if output.output_type == "stream":
            parts.append(output.text)
        elif "data" in output and "text/plain" in output.data:
            parts.append(output.data["text/plain"])
    return "\n".join(parts)


@pytest.mark.parametrize("stem", STEMS)
def test_each_solution_notebook_runs_clean_with_every_check_passing(stem, tmp_path, monkeypatch, capsys):
    try:
        notebook, seconds = run(path_of(stem), False, tmp_path, monkeypatch)
    except CellExecutionError as error:
        pytest.fail(f"{stem} raised: {str(error)[:2000]}")
    with capsys.disabled():
        print(f"\n  {stem}: ran in {seconds:.1f} s")
    figures = sum("image/png" in o.get("data", {}) for c in notebook.cells for o in c.get("outputs", []))
    assert figures >= 1, "no figure rendered"
    for cell in notebook.cells:
        meta = cell.metadata.get("nbgrader", {})
        if meta.get("grade"):
            output = text_of(cell)
            assert "all public checks pass" in output, output[:500]
            assert "graded" in output and "FAIL" not in output, output[:2000]
            assert cell.outputs[-1].output_type == "execute_result"
            assert float(cell.outputs[-1].data["text/plain"]) == meta["points"]
        if cell.cell_type == "code":
            assert not any(o.output_type == "stream" and o.name == "stderr" for o in cell.outputs), cell.source[:80]


@pytest.mark.parametrize("stem", STEMS)
def test_each_release_notebook_errs_only_in_its_stubs_and_checks(stem, tmp_path, monkeypatch):
    notebook, _ = run(path_of(stem, release=True), True, tmp_path, monkeypatch)
    for index, name in errors(notebook):
        meta = notebook.cells[index].metadata.get("nbgrader", {})
        assert meta.get("solution") or meta.get("grade"), f"cell {index} raised {name}: {notebook.cells[index].source[:120]}"
        assert name == "NotImplementedError"
    checks = [c for c in notebook.cells if c.metadata.get("nbgrader", {}).get("grade")]
    assert checks and all("this is still the stub" in json.dumps(c.outputs) for c in checks)
