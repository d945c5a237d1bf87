"""The class view: ``OUT/class.md`` and ``OUT/class.png``, on real graded output and on results made by hand."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from autograder import classview
from autograder.course import ROOT


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """The sample class, as an instructor makes it: ``samples DIR``, then ``grade DIR --out OUT``."""
    samples, out = tmp_path_factory.mktemp("samples"), tmp_path_factory.mktemp("out")
    for args in (["samples", str(samples)], ["grade", str(samples), "--out", str(out), "--seed", "3", "--quiet"]):
        done = subprocess.run([sys.executable, "-m", "autograder", *args], capture_output=True, text=True, cwd=ROOT)
        assert done.returncode == 0, done.stderr
    assert f"The class at a glance: {out / 'class.md'}" in done.stdout
    return out


def _results(out: Path) -> dict[str, dict]:
    return {p.parent.name: json.loads(p.read_text()) for p in out.glob("*/results.json")}


def test_grade_writes_the_page_and_a_png_figure(graded):
    from matplotlib.image import imread

    page = (graded / "class.md").read_text()
    assert page.startswith("# The class at a glance")
    assert "![score distribution, every group's pass rate, the most frequent diagnoses](class.png)" in page
    image = imread(graded / "class.png")
    assert image.shape[0] > 800 and image.shape[1] > 1200  # one figure, three panels, every group labelled
    assert image.std() > 0.05  # not blank


def test_every_groups_counts_add_up_to_the_class(graded):
    results = _results(graded)
    view = classview.collect(graded)
    assert sorted(view.students) == sorted(results)
    names = {t["name"] for data in results.values() for t in data["tests"]}
    assert set(view.groups) == names
    for name, stats in view.groups.items():
        passed = sum(any(t["name"] == name and t["score"] >= t["max_score"] for t in data["tests"])
                     for data in results.values())
        assert (stats.passed, stats.students) == (passed, len(results)), name


def test_stubs_are_kept_apart_from_misunderstandings(graded):
    view = classview.collect(graded)
    assert not any("NotImplementedError" in d.hint for d in view.diagnoses.values())
    assert view.unwritten["log3"] == 1  # bare-release only
    assert view.groups["log3: slide examples"].unwritten == 1


def test_the_pi_trap_is_among_the_top_diagnoses_with_its_slide(graded):
    page = (graded / "class.md").read_text()
    diagnoses = page.split("## Most frequent diagnoses")[1].split("\n## ")[0]
    rows = [row for row in diagnoses.splitlines() if row.startswith("| ") and row[2].isdigit()]
    assert len(rows) == classview.TOP
    pi = [row for row in rows if "use the formula whose r_kk is largest" in row]  # the theta = pi trap
    assert pi and all("Matrix Logarithm of Rotations" in row for row in pi)
    students = [int(row.split("|")[1]) for row in rows]
    assert students == sorted(students, reverse=True)
    slides = page.split("## Slides to revisit")[1].split("\n## ")[0]
    assert slides.split("| --- |")[-1].split("\n")[1].startswith("| Matrix Logarithm of Rotations |")


def _test(name: str, score: float, top: float, output: str = "", hidden: bool = False) -> dict:
    return {"name": name, "score": score, "max_score": top, "output": output, "tags": [name.split(":")[0], "edge"],
            "visibility": "after_published" if hidden else "visible"}


def test_counts_on_a_class_made_by_hand(tmp_path):
    hint = "hint: this is R^T, the rotation by -theta"
    classes = {
        "ann": [_test("exp3: random", 2, 2), _test("log3: theta = pi about x", 0, 1, "why: NaN\n" + hint)],
        "ben": [_test("exp3: random", 0, 2, "returned: raised NotImplementedError\nhint: this is still the stub"),
                _test("log3: theta = pi about x", 0, 1, hint)],
        "cat": [_test("exp3: random", 0, 2, "hint: another mistake"), _test("log3: theta = pi about x", 1, 1)],
    }
    for student, tests in classes.items():
        score = sum(t["score"] for t in tests)
        (tmp_path / student).mkdir()
        (tmp_path / student / "results.json").write_text(json.dumps({"score": score, "max_score": 3, "tests": tests}))
    (tmp_path / "broken").mkdir()
    (tmp_path / "broken" / "results.json").write_text("{ not json")
    view = classview.collect(tmp_path)
    assert view.students == ["ann", "ben", "cat"] and view.scores == [2, 0, 1]
    exp3, log3 = view.groups["exp3: random"], view.groups["log3: theta = pi about x"]
    assert (exp3.passed, exp3.failed, exp3.unwritten) == (1, 1, 1)
    assert (log3.passed, log3.failed, log3.unwritten) == (1, 2, 0)
    top = view.top_diagnoses()
    assert [(d.hint, sorted(d.students)) for d in top] == [
        ("this is R^T, the rotation by -theta", ["ann", "ben"]), ("another mistake", ["cat"])]
    assert view.lost == {"log3": 2, "exp3": 2} and view.unwritten == {"exp3": 1}
    page = classview.write(tmp_path).read_text()
    assert "3 students; mean 1.0, median 1.0 of 3 points" in page
    assert "| 2 | this is R^T, the rotation by -theta | log3: theta = pi about x (2) | Matrix Logarithm of Rotations |" in page
    assert (tmp_path / "class.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_an_empty_folder_gets_a_page_and_no_figure(tmp_path):
    assert classview.write(tmp_path).read_text() == "# The class at a glance\n\nNo results yet.\n"
    assert not (tmp_path / "class.png").exists()
