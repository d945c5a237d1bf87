"""The in-process runner: quiet, time-limited, watching for the reference, copying inputs."""

from __future__ import annotations

import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np

import rigidbody as rb
from autograder.cases import SPECS
from autograder.model import Case
from autograder.inprocess import InProcessRunner
from tests.implementations import slides

SPEC = SPECS["log3"]
GROUP = SPEC.group("slide examples")
CASE = Case("R_b", (np.array(rb.examples.SLIDE.R_b),))


def _run(func, **kw):
    return InProcessRunner(func, **kw).run(SPEC, GROUP, [CASE])[0]


def test_printing_warnings_and_fp_errors_are_captured(capfd):
    def noisy(R):
        print("debugging", R)
        print("to stderr", file=sys.stderr)
        os.write(2, b"C-level stderr\n")
        warnings.warn("careful")
        np.float64(1.0) / np.float64(0.0)
        return slides.log3(R)

    outcome = _run(noisy)
    out, err = capfd.readouterr()
    assert outcome.status == "returned" and outcome.printed > 20
    assert out == "" and err == ""


def test_a_loop_is_stopped_after_the_time_limit():
    def loop(R):
        while True:
            pass

    outcome = _run(loop, time_limit_seconds=0.2)  # returning at all is the proof: the loop never ends by itself
    assert outcome.status == "timeout" and outcome.error.startswith("after 0.2 s")
    runner = InProcessRunner(loop, time_limit_seconds=0.1)
    outcomes = runner.run(SPEC, GROUP, [CASE, CASE, CASE])
    assert [o.status for o in outcomes] == ["timeout", "skipped", "skipped"]


def test_calling_the_reference_is_detected():
    assert _run(lambda R: rb.log3(R)).status == "library"
    assert _run(lambda R: slides.skew(rb.unskew(slides.log3(R)))).status == "library"
    assert _run(slides.log3).status == "returned"


def test_exceptions_keep_the_students_own_traceback_lines_only():
    def broken(R):
        return np.linalg.inv(np.zeros((3, 3)))

    outcome = _run(broken)
    assert outcome.status == "raised" and outcome.error.startswith("LinAlgError")
    assert any("broken" in line for line in outcome.traceback)
    assert not any("numpy" in line for line in outcome.traceback)
    assert "LinAlgError" in outcome.exception_types and "Exception" in outcome.exception_types


def test_system_exit_is_an_outcome_not_the_end():
    assert _run(lambda R: sys.exit(3)).status == "raised"


def test_the_student_gets_a_copy_and_mutation_is_seen():
    seen = []

    def mutate(R):
        seen.append(R)
        R[0, 0] = 99.0
        return slides.log3(np.eye(3))

    outcome = _run(mutate)
    assert CASE.args[0][0, 0] == 0.0  # the case itself is untouched
    assert outcome.args_after[0][0, 0] == 99.0


def test_values_are_read_from_a_namespace():
    spec = SPECS["worked_numbers"]
    group = spec.group("T_bc")
    case = group.make(None)[0]
    assert InProcessRunner({"T_bc": np.eye(4)}).run(spec, group, [case])[0].value.shape == (4, 4)
    assert InProcessRunner({}).run(spec, group, [case])[0].status == "missing"


WATCH_A_LIBRARY = """
import sys
sys.path.insert(0, sys.argv[1])
import transforms3d
from autograder import libraries
from autograder.inprocess import library_watch

with library_watch(libraries.watched()) as used:
    transforms3d.quat2mat([1.0, 0.0, 0.0, 0.0])
print(used)
"""


def test_a_library_reached_through_a_link_is_still_watched(tmp_path):
    """A virtual environment behind a symbolic link: its code is named by the link, and still recognised."""
    package = tmp_path / "real" / "site-packages" / "transforms3d"
    package.mkdir(parents=True)
    (package / "__init__.py").write_text("def quat2mat(q):\n    return q\n")
    (tmp_path / "link").symlink_to(tmp_path / "real")
    for site in (tmp_path / "real" / "site-packages", tmp_path / "link" / "site-packages"):
        ran = subprocess.run([sys.executable, "-c", WATCH_A_LIBRARY, str(site)], capture_output=True, text=True,
                             cwd=Path(__file__).parents[1], check=True)
        assert ran.stdout.strip() == "['transforms3d']", (site, ran.stdout, ran.stderr)
