"""Gradescope: ``python -m autograder gradescope --out autograder.zip`` builds the autograder bundle.

Gradescope unpacks the bundle into ``/autograder/source``, runs ``setup.sh``
there once, and for every submission runs ``/autograder/run_autograder``,
which grades ``/autograder/submission`` with the isolated grader and writes
``/autograder/results/results.json``: one test per group, named
``function: group``, the hidden groups with ``"visibility": "after_published"``.

``setup.sh`` makes a virtual environment with what grading needs and nothing
else: ``autograder/grading-requirements.txt``, every version pinned as in
``environment.txt`` (a test checks both, and that the list suffices); the kit
itself is not installed, ``run_autograder`` puts the bundle on
``PYTHONPATH``.  Both scripts honour one root, ``AUTOGRADER_ROOT`` (instead
of ``/autograder``), so the tests run the bundle in a temporary folder laid
out the same way; ``AUTOGRADER_PYTHON`` (instead of the venv that
``setup.sh`` makes) lets them skip the set-up.

A bundle grades one assignment of the course, ``--assignment NAME`` (upload
one bundle per Gradescope assignment), or, without it, whichever assignment
the submitted notebooks belong to.

The bundle holds ``bundle.json`` with the assignment and the grading's fingerprint
(:mod:`autograder.fingerprint`: the rubric and the cases' source), and every
result it writes carries it, so a bundle built before a rubric change can be
told: ``python -m autograder gradescope --check autograder.zip``.
"""

from __future__ import annotations

import json
import stat
import zipfile
from datetime import datetime, timezone
from pathlib import Path

from .course import ASSIGNMENTS, ROOT
from .errors import UsageError
from .fingerprint import SHORT, fingerprint
from .results import write_atomically

#: What grading needs, pinned (a subset of environment.txt), relative to the bundle's root.
REQUIREMENTS = "autograder/grading-requirements.txt"
#: The bundle's own description: the fingerprint it grades with.
BUNDLE = "bundle.json"

SETUP = f"""#!/usr/bin/env bash
# Gradescope runs this once, to build the grading image: a virtual environment in $ROOT/venv with
# what grading needs and nothing else ({REQUIREMENTS}, every version pinned).
set -euo pipefail
ROOT="${{AUTOGRADER_ROOT:-/autograder}}"
cd "$ROOT/source"
PYTHON="$(command -v python3.11 || command -v python3.12 || command -v python3.13 || true)"
if [ -z "$PYTHON" ]; then
    apt-get update
    apt-get install -y python3.11 python3.11-venv
    PYTHON=python3.11
fi
# bubblewrap: a sandbox per submission (where the container lets it make namespaces; otherwise the
# grader says so and grades in a plain process with limits and Landlock)
command -v bwrap >/dev/null 2>&1 || (apt-get update && apt-get install -y bubblewrap) || true
"$PYTHON" -m venv "$ROOT/venv"
"$ROOT/venv/bin/python" -m pip install --no-deps --disable-pip-version-check -r {REQUIREMENTS}
"$ROOT/venv/bin/python" -m pip check --disable-pip-version-check   # the list is complete
"""

RUN = """#!/usr/bin/env bash
# Gradescope runs this for every submission.
set -u
ROOT="${AUTOGRADER_ROOT:-/autograder}"
PYTHON="${AUTOGRADER_PYTHON:-$ROOT/venv/bin/python}"
cd "$ROOT/source"
export PYTHONPATH="$ROOT/source:$ROOT/source/lib"   # the kit, as bundled (it is not installed)
exec "$PYTHON" -m autograder gradescope --run "$ROOT"
"""

#: What goes into the bundle besides the two scripts and bundle.json: the kit.
CONTENTS = ["pyproject.toml", "README.md", "lib/rigidbody", "autograder", "notebooks"]


def _files() -> list[Path]:
    files = []
    for entry in CONTENTS:
        path = ROOT / entry
        if path.is_file():
            files.append(path)
        else:
            files += [p for p in sorted(path.rglob("*")) if p.is_file() and "__pycache__" not in p.parts
                      and ".ipynb_checkpoints" not in p.parts]
    return files


def build(out: Path, assignment: str | None = None) -> Path:
    """Write the bundle to ``out`` (a .zip): ``setup.sh``, ``run_autograder``, ``bundle.json`` and the kit.

    ``assignment``: the one it grades (None: whichever the submission's notebooks belong to).
    """
    out.parent.mkdir(parents=True, exist_ok=True)
    about = {"fingerprint": fingerprint(), "assignment": assignment,
             "built": datetime.now(timezone.utc).isoformat(timespec="seconds")}
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as bundle:
        for name, text in (("setup.sh", SETUP), ("run_autograder", RUN)):
            info = zipfile.ZipInfo(name)
            info.external_attr = (stat.S_IFREG | 0o755) << 16
            bundle.writestr(info, text)
        bundle.writestr(BUNDLE, json.dumps(about, indent=1) + "\n")
        for path in _files():
            bundle.write(path, path.relative_to(ROOT).as_posix())
    return out


def bundled_fingerprint(bundle: Path) -> str:
    """The fingerprint a bundle grades with (from its bundle.json)."""
    try:
        with zipfile.ZipFile(bundle) as archive:
            return json.loads(archive.read(BUNDLE))["fingerprint"]
    except (OSError, KeyError, TypeError, ValueError, zipfile.BadZipFile) as error:
        raise UsageError(f"{bundle}: not an autograder bundle with a fingerprint ({error}); "
                         "rebuild it") from None


def check(bundle: Path) -> int:
    """0 when ``bundle`` grades with this course's rubric and cases; 1, and how to fix it, when stale."""
    theirs, ours = bundled_fingerprint(bundle), fingerprint()
    if theirs == ours:
        print(f"{bundle} is up to date: it grades with this course's rubric and cases "
              f"(fingerprint {ours[:SHORT]}).")
        return 0
    print(f"{bundle} is stale: built for fingerprint {theirs[:SHORT]}, the rubric and cases here are "
          f"{ours[:SHORT]}. Rebuild it (python -m autograder gradescope --out {bundle}) and upload it to "
          "Gradescope again.")
    return 1


def run(root: Path) -> int:
    """Inside Gradescope: grade ``root/submission``, write ``root/results/results.json``.  Always writes it."""
    from .batch import grade_class
    from .rubric import load
    from .submissions import Submission, student_files

    results = root / "results"
    work = results / "grading"
    try:
        grading = fingerprint()
    except OSError:
        grading = "unknown"
    try:
        assignment = json.loads((root / "source" / BUNDLE).read_text()).get("assignment")
    except (OSError, ValueError, AttributeError):
        assignment = None
    try:
        submission = Submission("submission", *student_files(root / "submission"))
        _, rows = grade_class([submission], work, load(), jobs=1, force=True, progress=False,
                              assignment=assignment)
        data = rows[0][1]
    except Exception as error:  # noqa: BLE001 -- Gradescope must get a results.json whatever happens
        data = {"score": 0, "output": f"The grader could not grade this submission ({type(error).__name__}: "
                                      f"{error}). Please tell your instructor.", "tests": []}
    data.setdefault("extra_data", {})["fingerprint"] = grading
    data["output"] = (f"{data.get('output', '')}\n"
                      f"(graded with the rubric and cases of fingerprint {grading[:SHORT]})")
    write_atomically(results / "results.json", json.dumps(data, indent=1) + "\n")
    return 0


def main(args) -> int:
    if args.run_root:
        return run(Path(args.run_root))
    if args.check:
        return check(Path(args.check))
    if args.assignment is not None and args.assignment not in ASSIGNMENTS:
        raise UsageError(f"--assignment {args.assignment}: the course's assignments are {', '.join(ASSIGNMENTS)}")
    out = build(Path(args.out), args.assignment)
    grades = (f"it grades {args.assignment}" if args.assignment else
              f"it grades whichever of {', '.join(ASSIGNMENTS)} the submitted notebooks belong to")
    print(f"Gradescope autograder bundle written to {out} ({out.stat().st_size // 1024} KB, fingerprint "
          f"{bundled_fingerprint(out)[:SHORT]}; {grades}): upload it as the assignment's autograder "
          "(Ubuntu base image). Rebuild and upload it again after any change of the rubric or the cases.")
    return 0
