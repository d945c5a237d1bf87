"""The Gradescope bundle, run as Gradescope runs it: unpacked into a root laid out like /autograder.

``setup.sh`` is run for real (a fresh venv of the grading requirements
alone, installed by pip as Gradescope would), the requirements are checked
against ``environment.txt``, and a bundle built before a rubric change is
told apart by its fingerprint.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import zipfile
from importlib.metadata import distribution
from pathlib import Path

import jsonschema
import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

from autograder.fingerprint import fingerprint
from autograder.gradescope import REQUIREMENTS
from autograder.samples import write_student
from tests import factory
from tests.jupyter import copy_course, python_env

#: Gradescope's results.json format (https://gradescope-autograders.readthedocs.io), what the kit writes.
SCHEMA = {
    "type": "object",
    "required": ["score", "tests"],
    "properties": {
        "score": {"type": "number"},
        "max_score": {"type": "number"},
        "execution_time": {"type": "number"},
        "output": {"type": "string"},
        "visibility": {"enum": ["hidden", "after_due_date", "after_published", "visible"]},
        "stdout_visibility": {"enum": ["hidden", "after_due_date", "after_published", "visible"]},
        "extra_data": {"type": "object"},
        "tests": {
            "type": "array",
            "items": {
                "type": "object",
                "required": ["name", "score", "max_score", "output", "visibility"],
                "properties": {
                    "name": {"type": "string", "pattern": r"^[a-z_0-9]+: .+"},
                    "score": {"type": "number"},
                    "max_score": {"type": "number"},
                    "status": {"enum": ["passed", "failed"]},
                    "output": {"type": "string"},
                    "visibility": {"enum": ["hidden", "after_due_date", "after_published", "visible"]},
                    "tags": {"type": "array", "items": {"type": "string"}},
                },
            },
        },
    },
}


@pytest.fixture(scope="module")
def bundle(tmp_path_factory):
    out = tmp_path_factory.mktemp("bundle") / "autograder.zip"
    done = subprocess.run([sys.executable, "-m", "autograder", "gradescope", "--out", str(out)],
                          capture_output=True, text=True, cwd=factory.ROOT)
    assert done.returncode == 0, done.stderr
    return out


def test_the_bundle_holds_the_scripts_and_the_kit(bundle):
    with zipfile.ZipFile(bundle) as archive:
        names = set(archive.namelist())
        for needed in ("setup.sh", "run_autograder", "bundle.json", REQUIREMENTS, "autograder/__init__.py",
                       "autograder/sandbox/worker.py", "autograder/rubric.toml", "lib/rigidbody/so3.py",
                       "notebooks/matrix_logarithm/02_matrix_logarithm.ipynb"):
            assert needed in names
        assert "environment.txt" not in names  # the development environment is not Gradescope's
        assert not any("__pycache__" in n for n in names)
        assert (archive.getinfo("run_autograder").external_attr >> 16) & 0o111
        setup, run = archive.read("setup.sh").decode(), archive.read("run_autograder").decode()
        assert json.loads(archive.read("bundle.json"))["fingerprint"] == fingerprint()
    assert f"pip install --no-deps --disable-pip-version-check -r {REQUIREMENTS}" in setup
    assert "--upgrade" not in setup and "environment.txt" not in setup
    for script in (setup, run):  # one root, honoured by both
        assert 'ROOT="${AUTOGRADER_ROOT:-/autograder}"' in script
        assert "/autograder/" not in script.replace('${AUTOGRADER_ROOT:-/autograder}', "")


def _gradescope_root(tmp_path: Path, bundle: Path, submission: Path) -> Path:
    root = tmp_path / "autograder"
    with zipfile.ZipFile(bundle) as archive:
        archive.extractall(root / "source")
    for name in ("setup.sh", "run_autograder"):
        os.chmod(root / "source" / name, 0o755)
    (root / "submission").mkdir()
    for notebook in submission.glob("*.ipynb"):
        (root / "submission" / notebook.name).write_bytes(notebook.read_bytes())
    (root / "results").mkdir()
    return root


def _run(root: Path, python: str | None = sys.executable) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "AUTOGRADER_PYTHON")}
    env.update(AUTOGRADER_ROOT=str(root), **({"AUTOGRADER_PYTHON": python} if python else {}))
    done = subprocess.run([str(root / "source" / "run_autograder")], env=env, capture_output=True, text=True,
                          timeout=600, cwd="/")
    assert done.returncode == 0, done.stderr
    data = json.loads((root / "results" / "results.json").read_text())
    jsonschema.validate(data, SCHEMA)
    assert data["extra_data"]["fingerprint"] == fingerprint()  # every result says what it was graded with
    assert f"fingerprint {fingerprint()[:12]}" in data["output"]
    return data


def test_a_good_submission_gets_full_marks_with_hidden_groups_after_publication(bundle, tmp_path):
    root = _gradescope_root(tmp_path, bundle, factory.complete(tmp_path / "good"))
    data = _run(root)
    assert data["score"] == data["max_score"] == 100
    hidden = {t["name"] for t in data["tests"] if t["visibility"] == "after_published"}
    assert hidden == {"exp3: tiny theta", "axis_angle: tiny theta", "axis_angle: theta just below pi",
                      "log3: tiny theta", "log3: theta just below pi"}
    assert all(t["visibility"] == "visible" for t in data["tests"] if t["name"] not in hidden)


def test_a_bad_submission_gets_a_clear_zero(bundle, tmp_path):
    folder = factory.complete(tmp_path / "bad", release=True)
    (folder / "02_matrix_logarithm.ipynb").write_text("{ not json")
    data = _run(_gradescope_root(tmp_path, bundle, folder))
    assert data["score"] == 0
    assert "02_matrix_logarithm.ipynb` is not a JSON notebook" in data["output"]
    assert any("this is still the stub" in t["output"] for t in data["tests"])


def _pins(path: Path) -> dict[str, str]:
    pins = {}
    for line in path.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line and not line.startswith("-"):
            requirement = Requirement(line)
            (specifier,) = requirement.specifier
            assert specifier.operator == "==", line
            pins[canonicalize_name(requirement.name)] = specifier.version
    return pins


def test_every_grading_pin_is_environment_txts_and_the_list_is_closed():
    grading, environment = _pins(factory.ROOT / REQUIREMENTS), _pins(factory.ROOT / "environment.txt")
    assert {name: environment.get(name) for name in grading} == grading
    for unwanted in ("jupyterlab", "nbgrader", "playwright", "pytest", "hypothesis", "ipykernel", "mpmath", "pip"):
        assert unwanted not in grading
    for name in grading:  # what each listed package requires (as installed here, the same versions) is listed
        for text in distribution(name).requires or []:
            requirement = Requirement(text)
            if requirement.marker is None or requirement.marker.evaluate({"extra": ""}):
                assert canonicalize_name(requirement.name) in grading, f"{name} needs {requirement.name}"


def test_setup_installs_the_grading_requirements_alone_and_they_grade(bundle, tmp_path):
    """setup.sh, run as Gradescope runs it (pip, a fresh venv under the root), then run_autograder on it."""
    root = _gradescope_root(tmp_path, bundle, factory.complete(tmp_path / "good"))
    interpreter = tmp_path / "bin"
    interpreter.mkdir()
    (interpreter / "python3.11").symlink_to(os.path.realpath(sys._base_executable))
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env.update(AUTOGRADER_ROOT=str(root), PATH=f"{interpreter}{os.pathsep}/usr/bin:/bin")
    done = subprocess.run([str(root / "source" / "setup.sh")], env=env, capture_output=True, text=True, timeout=1200,
                          cwd="/")
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    frozen = subprocess.run([str(root / "venv" / "bin" / "python"), "-m", "pip", "freeze", "--all",
                             "--disable-pip-version-check"], capture_output=True, text=True, check=True).stdout
    installed = {canonicalize_name(line.split("==")[0]): line.split("==")[1] for line in frozen.split()}
    installed.pop("pip", None)
    installed.pop("setuptools", None)  # what Python's venv brings; not installed by setup.sh
    assert installed == _pins(factory.ROOT / REQUIREMENTS)
    data = _run(root, python=None)  # the venv setup.sh made, nothing else
    assert data["score"] == data["max_score"] == 100


def test_a_bundle_built_before_a_rubric_change_is_stale(tmp_path):
    course = copy_course(tmp_path / "course")
    env = {**os.environ, **python_env(course)}

    def gradescope(*args):
        return subprocess.run([sys.executable, "-m", "autograder", "gradescope", *args], cwd=course, env=env,
                              capture_output=True, text=True)

    assert gradescope("--out", "autograder.zip").returncode == 0
    fresh = gradescope("--check", "autograder.zip")
    assert fresh.returncode == 0 and "is up to date" in fresh.stdout
    rubric = course / "autograder" / "rubric.toml"
    text = rubric.read_text()
    rubric.write_text(re.sub(r"(?m)^tolerance = 1e-6$", "tolerance = 1e-7", text, count=1))  # a stricter rubric
    assert rubric.read_text() != text
    stale = gradescope("--check", "autograder.zip")
    assert stale.returncode == 1
    assert "autograder.zip is stale" in stale.stdout and "upload it to Gradescope again" in stale.stdout


SECOND = "velocities_and_screws"


@pytest.fixture(scope="module")
def second_bundle(tmp_path_factory):
    """A bundle for the second assignment alone, as one uploads it to that Gradescope assignment."""
    out = tmp_path_factory.mktemp("bundle-2") / "autograder.zip"
    done = subprocess.run([sys.executable, "-m", "autograder", "gradescope", "--out", str(out),
                           "--assignment", SECOND], capture_output=True, text=True, cwd=factory.ROOT)
    assert done.returncode == 0, done.stderr
    assert f"it grades {SECOND}" in done.stdout
    return out


def test_the_second_assignments_bundle_grades_its_notebooks(second_bundle, tmp_path):
    good = write_student(tmp_path / "good", {}, SECOND)
    data = _run(_gradescope_root(tmp_path, second_bundle, good))
    assert data["score"] == data["max_score"] == 100
    assert {t["name"].split(":")[0] for t in data["tests"]} >= {"exp6", "log6", "adjoint"}


def test_a_bundle_without_an_assignment_grades_either_by_its_notebooks(bundle, tmp_path):
    good = write_student(tmp_path / "good", {}, SECOND)
    data = _run(_gradescope_root(tmp_path, bundle, good))
    assert data["score"] == data["max_score"] == 100
    assert any(t["name"].startswith("log6: ") for t in data["tests"])


def test_the_other_assignments_notebooks_get_zero_saying_so(second_bundle, tmp_path):
    wrong = factory.complete(tmp_path / "wrong")  # the first assignment's, uploaded to the second's
    data = _run(_gradescope_root(tmp_path, second_bundle, wrong))
    assert data["score"] == 0
    assert "05_velocities_and_twists.ipynb" in data["output"] and "the wrong assignment?" in data["output"]


def test_a_bundle_for_an_assignment_the_course_has_not_is_a_usage_error(tmp_path):
    done = subprocess.run([sys.executable, "-m", "autograder", "gradescope", "--out", str(tmp_path / "a.zip"),
                           "--assignment", "nope"], capture_output=True, text=True, cwd=factory.ROOT)
    assert done.returncode == 2 and "the course's assignments are matrix_logarithm" in done.stderr
    assert not (tmp_path / "a.zip").exists()
