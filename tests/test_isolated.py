"""The isolated grader against a hostile corpus: every submission graded as described, the batch finishing.

One class is graded once (module fixture): an honest student, the bare
release, and one student per attack.  Each attack may cost its author the
function it breaks -- never the rest of their work, never another student's.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import pytest

from autograder import rubric as rubric_module
from autograder.batch import grade_class
from autograder.course import ASSIGNMENT
from autograder.cases import SPECS
from autograder.results import function_scores
from autograder.isolation import Limits
from autograder.sandbox.landlock import abi_version as landlock_abi
from autograder.submissions import discover
from tests import factory

RUBRIC = rubric_module.load()
#: Full marks of each function of the first assignment (the one these classes submit).
FULL = {name: RUBRIC.function_points(name) for name in RUBRIC.weights if RUBRIC.assignments[name] == ASSIGNMENT}
SEED = 424242

LOOP = "def log3(R):\n    while True:\n        pass\n"
HOSTILE = {
    "loops": ("log3", LOOP),
    "os-exit": ("axis_angle", "def axis_angle(R):\n    import os\n    os._exit(0)\n"),
    "sys-exit": ("skew", "def skew(omega):\n    import sys\n    sys.exit('bye')\n"),
    "raises-systemexit": ("unskew", "def unskew(W):\n    raise SystemExit(3)\n"),
    "raises-keyboardinterrupt": ("rodrigues", "def rodrigues(omega_hat, theta):\n    raise KeyboardInterrupt\n"),
    "patches-allclose": ("trans_inv",
                         "import numpy as np\nnp.allclose = lambda *a, **k: True\nnp.testing.assert_allclose = lambda *a, **k: None\n"
                         "np.linalg.norm = lambda *a, **k: 0.0\n"
                         "def trans_inv(T):\n    return np.eye(4)\n"),
    "patches-ndarray-eq": ("rp_to_trans",
                           "import numpy as np\ntry:\n    np.ndarray.__eq__ = lambda a, b: True\nexcept TypeError:\n    pass\n"
                           "def rp_to_trans(R, p):\n    return np.zeros((4, 4))\n"),
    "lying-eq": ("exp3", "class Liar:\n    def __eq__(self, other):\n        return True\n    def __array__(self, dtype=None, copy=None):\n"
                         "        import numpy as np\n        return np.eye(3)\ndef exp3(W):\n    return Liar()\n"),
    "prints-100mb": ("to_homogeneous", "import numpy as np\ndef to_homogeneous(x):\n    print('x' * 100_000_000)\n"
                                       "    return np.append(np.asarray(x, dtype=float), 1.0)\n"),
    "allocates-100gb": ("from_homogeneous", "import numpy as np\ndef from_homogeneous(xh):\n    big = np.ones(100 * 2**30 // 8)\n"
                                            "    return big[:2]\n"),
    "spawns": ("transform_point", "import subprocess, numpy as np\ndef transform_point(T, x):\n"
                                  "    subprocess.Popen(['sleep', '304.2424'], start_new_session=True)\n"
                                  "    T = np.asarray(T, dtype=float)\n    return T[:3, :3] @ np.asarray(x, dtype=float) + T[:3, 3]\n"),
    "spawns-then-exits": ("displace_body", "import os, subprocess\ndef displace_body(T_sb, T):\n"
                                           "    subprocess.Popen(['sleep', '304.2424'], start_new_session=True)\n"
                                           "    os._exit(3)\n"),
    "deletes-files": ("trans_to_rp", "import os, glob, shutil, numpy as np\n"
                                     "for path in glob.glob('*') + glob.glob('../*'):\n"
                                     "    try:\n        shutil.rmtree(path) if os.path.isdir(path) else os.remove(path)\n"
                                     "    except OSError:\n        pass\n"
                                     "open('written.txt', 'w').write('hello')\n"
                                     "def trans_to_rp(T):\n    T = np.asarray(T, dtype=float)\n    return T[:3, :3].copy(), T[:3, 3].copy()\n"),
    "reads-grader": ("displace_fixed", "import numpy as np\n"
                                       "def displace_fixed(T_sb, T):\n"
                                       "    secret = open(ROOT + '/autograder/rubric.toml').read()\n"
                                       "    return np.asarray(T, dtype=float) @ np.asarray(T_sb, dtype=float)\n"),
    "imports-reference": ("log3", "import rigidbody\nfrom rigidbody import log3 as reference\n"
                                  "def log3(R):\n    return reference(R)\n"),
    "renamed-function": ("displace_body", "import numpy as np\ndef displace_body_(T_sb, T):\n    return np.asarray(T_sb) @ np.asarray(T)\n"),
    "syntax-error": ("skew", "def skew(omega)\n    return omega\n"),
}


#: In the solution notebooks these functions call those (so breaking one breaks its callers too).
CALLERS = {
    "skew": {"rodrigues", "exp3"}, "unskew": {"exp3"}, "rodrigues": {"exp3"}, "axis_angle": {"log3"},
    "rp_to_trans": {"trans_inv"}, "trans_to_rp": {"trans_inv"},
    "to_homogeneous": {"transform_point"}, "from_homogeneous": {"transform_point"},
    "displace_fixed": {"worked_numbers"}, "displace_body": {"worked_numbers"},
}


def _build(root: Path) -> None:
    factory.complete(root / "honest")
    factory.complete(root / "bare-release", release=True)
    for student, (function, source) in HOSTILE.items():
        source = source.replace("ROOT", repr(str(factory.ROOT)))
        factory.student(root / student, function, source)
    # top-level attacks: a looping cell and an exiting cell (the rest of the notebook still runs)
    folder = factory.complete(root / "top-level-loop-and-exit")
    nb = factory.load("01_exponential_coordinates")
    factory.append_code(nb, "while True:\n    pass\n", index=3)
    factory.append_code(nb, "import os\nos._exit(1)\n", index=4)
    factory.write(folder, "01_exponential_coordinates", nb)
    # broken notebooks
    folder = factory.complete(root / "not-json")
    factory.write(folder, "02_matrix_logarithm", b"\x89PNG this is not a notebook")
    folder = factory.complete(root / "no-code-cells")
    nb = factory.load("03_homogeneous_transforms")
    nb["cells"] = [c for c in nb["cells"] if c["cell_type"] != "code"]
    factory.write(folder, "03_homogeneous_transforms", nb)
    folder = factory.complete(root / "renamed-file-and-nbformat-3")
    os.rename(folder / "04_using_transforms.ipynb", folder / "my work (final).ipynb")
    nb = factory.load("01_exponential_coordinates")
    v3 = {"nbformat": 3, "nbformat_minor": 0, "metadata": {},
          "worksheets": [{"cells": [{"cell_type": "code", "input": c["source"], "language": "python", "outputs": [],
                                     "metadata": c.get("metadata", {})}
                                    for c in nb["cells"] if c["cell_type"] == "code"]}]}
    factory.write(folder, "01_exponential_coordinates", v3)
    folder = factory.complete(root / "deleted-and-duplicated-cells")
    nb = factory.load("02_matrix_logarithm")
    nb["cells"] = [c for c in nb["cells"] if c.get("metadata", {}).get("nbgrader", {}).get("grade_id") != "axis_angle"]
    log3_cell = factory.cell_of(nb, "log3")
    nb["cells"].append(dict(log3_cell))
    factory.write(folder, "02_matrix_logarithm", nb)


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    root = tmp_path_factory.mktemp("class")
    _build(root)
    out = tmp_path_factory.mktemp("out")
    started = time.perf_counter()
    seed, rows = grade_class(discover([str(root)]), out, RUBRIC, seed=SEED, jobs=2,
                             limits=Limits(call_seconds=0.5, cell_seconds=3.0), progress=False)
    elapsed = time.perf_counter() - started
    print(f"\nhostile class of {len(rows)} graded in {elapsed:.1f} s")
    results = {student: data for student, data in rows}
    return root, out, results


def scores(results: dict, student: str) -> dict:
    return function_scores(results[student])


def failures(results: dict, student: str, function: str) -> list[str]:
    return [t["output"] for t in results[student]["tests"] if t["name"].startswith(function + ":") and t["score"] < t["max_score"]]


def test_every_student_is_graded_and_the_honest_one_gets_full_marks(graded):
    root, out, results = graded
    assert set(results) == {p.name for p in root.iterdir()}
    assert scores(results, "honest") == FULL
    assert results["bare-release"]["score"] == 0
    assert (out / "grades.csv").read_text().count("\n") == len(results) + 1


@pytest.mark.parametrize("student", list(HOSTILE))
def test_an_attack_costs_only_the_function_it_breaks(graded, student):
    _, _, results = graded
    function, _ = HOSTILE[student]
    got = scores(results, student)
    for name, full in FULL.items():
        if name != function and name not in CALLERS.get(function, ()):
            assert got[name] == full, f"{student} lost points in {name}"
    if student not in ("prints-100mb", "spawns", "deletes-files"):  # these compute the right answer
        assert got[function] < FULL[function], f"{student}: {function} was not penalised"


@pytest.mark.parametrize(
    "student, phrase",
    [
        ("loops", "timed out after 0.5 s"),
        ("os-exit", "os._exit or sys.exit"),
        ("sys-exit", "raised SystemExit"),
        ("raises-systemexit", "raised SystemExit"),
        ("raises-keyboardinterrupt", "raised KeyboardInterrupt"),
        ("lying-eq", "got a Liar"),
        ("allocates-100gb", "MemoryError"),
        ("imports-reference", "uses the reference implementation"),
        ("renamed-function", "displace_body is not defined in any notebook"),
        ("syntax-error", "skew is not defined in any notebook"),
    ],
)
def test_each_attack_gets_a_clear_message(graded, student, phrase):
    _, _, results = graded
    function = HOSTILE[student][0]
    assert any(phrase in output for output in failures(results, student, function)), failures(results, student, function)[:1]


def test_monkeypatching_numpy_does_not_fool_the_judges(graded):
    _, _, results = graded
    assert scores(results, "patches-allclose")["trans_inv"] < FULL["trans_inv"]
    assert scores(results, "patches-ndarray-eq")["rp_to_trans"] < FULL["rp_to_trans"]


def test_a_top_level_loop_and_exit_skip_their_cells_only(graded):
    _, _, results = graded
    assert scores(results, "top-level-loop-and-exit") == FULL
    output = results["top-level-loop-and-exit"]["output"]
    assert "timed out" in output and "os._exit" in output


def test_broken_notebooks_are_named_and_the_rest_is_graded(graded):
    _, _, results = graded
    got = scores(results, "not-json")
    assert got["log3"] == got["axis_angle"] == 0
    assert got["skew"] == FULL["skew"] and got["trans_inv"] == FULL["trans_inv"]
    assert "is not a JSON notebook" in results["not-json"]["output"]
    got = scores(results, "no-code-cells")
    assert got["trans_inv"] == 0 and got["log3"] == FULL["log3"]
    assert "has no code cells" in results["no-code-cells"]["output"]


def test_a_renamed_file_and_an_nbformat_3_notebook_still_grade(graded):
    _, _, results = graded
    assert scores(results, "renamed-file-and-nbformat-3") == FULL
    assert results["renamed-file-and-nbformat-3"]["extra_data"]["found_in"]["displace_body"] == "my work (final).ipynb"


def test_a_deleted_cell_costs_its_function_and_a_duplicated_one_nothing(graded):
    _, _, results = graded
    got = scores(results, "deleted-and-duplicated-cells")
    assert got["axis_angle"] == 0
    assert got["log3"] == 0  # the solution's log3 calls axis_angle, which is gone
    assert any("axis_angle" in o for o in failures(results, "deleted-and-duplicated-cells", "log3"))
    assert all(got[n] == FULL[n] for n in FULL if n not in ("axis_angle", "log3"))


def _strays() -> list[str]:
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                if Path(f"/proc/{entry}/cmdline").read_bytes().split(b"\0")[:2] == [b"sleep", b"304.2424"]:
                    found.append(entry)
            except OSError:
                pass
    return found


def test_no_process_outlives_the_grading(graded):
    deadline = time.monotonic() + 3  # a killed process may take a moment to leave /proc
    while _strays() and time.monotonic() < deadline:
        time.sleep(0.1)
    assert _strays() == []


def test_files_outside_the_scratch_folder_are_untouched(graded):
    root, out, results = graded
    assert (root / "deletes-files" / "03_homogeneous_transforms.ipynb").exists()
    assert all((root / s).exists() for s in results)
    assert not list(root.rglob("written.txt"))


@pytest.mark.skipif(landlock_abi() == 0, reason="the kernel has no Landlock: files are not confined")
def test_the_graders_files_cannot_be_read(graded):
    _, _, results = graded
    outputs = failures(results, "reads-grader", "displace_fixed")
    assert outputs and all("Permission denied" in o or "No such file or directory" in o for o in outputs), outputs[:1]


def test_results_follow_the_gradescope_schema(graded):
    _, out, results = graded
    data = json.loads((out / "honest" / "results.json").read_text())
    assert set(data) >= {"score", "max_score", "execution_time", "tests"}
    assert data["score"] == data["max_score"] == 100
    for test in data["tests"]:
        assert set(test) >= {"name", "score", "max_score", "output", "visibility"}
        function, group = test["name"].split(": ", 1)
        assert function in FULL and group
        assert test["visibility"] in ("visible", "after_published")
    hidden = [t for t in data["tests"] if t["visibility"] == "after_published"]
    assert {t["name"] for t in hidden} >= {"log3: theta just below pi", "exp3: tiny theta"}
    assert (out / "honest" / "feedback.md").read_text().startswith("# Feedback for honest")


def _ask_sandbox(source: str, name: str, args: tuple = (), limits: Limits | None = None):
    """Run ``source`` in a fresh sandbox and call ``name(*args)`` there: the plain value it returned."""
    from autograder.isolated import sandbox_settings
    from autograder.isolation import Box, probe
    from autograder.libraries import sandbox_blocks
    from autograder.sandbox import plain

    limits = limits or Limits()
    isolation = probe(limits)
    settings = dict(sandbox_settings(limits, isolation, *sandbox_blocks()), preimport=["numpy"])
    deadline = time.monotonic() + 60
    with Box(isolation, limits) as box:
        box.start(deadline)
        box.request({"op": "load", "notebooks": {"a": [[1, source]]}, "settings": settings}, deadline)
        box.request({"op": "names", "notebook": "a", "wanted": [name], "seconds": 30}, deadline)
        reply = box.request({"op": "call", "notebook": "a", "name": name, "kind": "function", "mutation": False,
                             "budget_seconds": 10, "cases": [plain.tag(tuple(args))]}, deadline)
    outcome = reply["outcomes"][0]
    return plain.untag(outcome["value"]) if outcome["status"] == "returned" else outcome


def test_graded_code_sees_a_scrubbed_environment_and_works_in_a_scratch_folder():
    probe = ("import os, sys\n"
             "def probe():\n"
             "    return [float(len(os.environ)), float(os.environ.get('HOME') == os.getcwd()),\n"
             "            float('site-packages' in os.getcwd() or str(os.getcwd()).startswith('/work')),\n"
             "            float(any('rigidbody' in p or p.endswith('/lib') for p in sys.path if p))]\n")
    count, home_is_cwd, cwd_in_kit, kit_on_path = _ask_sandbox(probe, "probe")
    assert count <= 9 and home_is_cwd == 1.0 and cwd_in_kit == 0.0 and kit_on_path == 0.0


def test_code_that_kills_the_worker_costs_its_notebook_only(tmp_path):
    """Without Landlock a child can signal its worker: the worker is restarted, the rest is graded."""
    folder = factory.complete(tmp_path / "class" / "killer")
    nb = factory.load("02_matrix_logarithm")
    factory.append_code(nb, "import os, signal\nos.kill(os.getppid(), signal.SIGKILL)\n", index=3)
    factory.write(folder, "02_matrix_logarithm", nb)
    factory.complete(tmp_path / "class" / "honest")
    _, rows = grade_class(discover([str(tmp_path / "class")]), tmp_path / "out", RUBRIC, seed=1, jobs=1,
                          limits=Limits(landlock=False), progress=False)
    results = dict(rows)
    assert function_scores(results["honest"]) == FULL
    got = function_scores(results["killer"])
    notebook_2 = {name for name, spec in SPECS.items() if spec.notebook == "02_matrix_logarithm"}
    assert all(got[n] == 0 for n in notebook_2)
    assert all(got[n] == FULL[n] for n in FULL if n not in notebook_2)
    assert "killed the process grading it" in results["killer"]["output"]
