"""``python -m autograder VERB ...``: a thin command line that hands each verb to its own module.

Verbs:
  rubric        print the rubric: points and tolerance of every group
  release       write the rubric's points into solutions/, generate notebooks/ with nbgrader
  grade         grade submissions with the isolated grader (results.json, feedback.md, grades.csv)
  samples       write the sample submissions (the reference, classic mistakes, a hostile one)
  gradescope    build the Gradescope autograder bundle (--out autograder.zip)
  workspace     the students' workspace work/: copy in missing notebooks, offer newer releases (--take)
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from .errors import UsageError


def _positive_int(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def _positive_float(text: str) -> float:
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text}")
    return value


def _writable_folder(text: str) -> str:
    """``--out DIR``: made if needed, and writable -- checked before anything is graded."""
    out = Path(text)
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".write-test"
        probe.write_text("")
        probe.unlink()
    except OSError as error:
        raise argparse.ArgumentTypeError(f"cannot write there ({error.strerror or error})") from None
    return text


def _rubric(args: argparse.Namespace) -> int:
    from .cases import specs_of
    from .course import ASSIGNMENTS
    from .fingerprint import SHORT, fingerprint
    from .rubric import load

    rubric = load(args.rubric)
    print(f"Rubric {rubric.path} (fingerprint of the rubric and the cases: {fingerprint(rubric.path)[:SHORT]})")
    for assignment in ASSIGNMENTS:
        print(f"\n== {assignment}: {rubric.assignment_total(assignment):g} points")
        for spec in specs_of(assignment).values():
            print(f"\n{spec.signature}  ({rubric.function_points(spec.name):g} points; {spec.slide})")
            for group in spec.groups:
                weight = rubric.weight(spec.name, group.name)
                flags = " hidden" if group.hidden else ""
                print(f"  {weight.points:5g}  {group.name:38s} {group.kind:10s} tolerance {weight.tolerance:g}{flags}")
    return 0


class _Parser(argparse.ArgumentParser):
    """argparse, with a usage error in one line (exit status 2), like the kit's own usage errors."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: {message} (see --help)\n")


def parser() -> argparse.ArgumentParser:
    top = _Parser(prog="python -m autograder", description="The course kit's grader.")
    verbs = top.add_subparsers(dest="verb", metavar="VERB")
    verbs.required = True
    rubric = verbs.add_parser("rubric", help="print the rubric: points and tolerance of every group")
    rubric.add_argument("--rubric", help="a rubric TOML file (default: the kit's own)")
    rubric.set_defaults(run=_rubric)
    grade = verbs.add_parser("grade", help="grade submissions with the isolated grader")
    grade.add_argument("paths", nargs="+", metavar="PATH",
                       help="a notebook, a student's folder, a class folder, or nbgrader's submitted/")
    grade.add_argument("--out", required=True, metavar="DIR", type=_writable_folder,
                       help="where results.json, feedback.md, grades.csv go")
    grade.add_argument("--jobs", type=_positive_int, default=max(1, os.cpu_count() or 1),
                       help="submissions graded at once")
    grade.add_argument("--seed", type=int, help="the seed of the random cases (default: fresh, or the interrupted run's)")
    grade.add_argument("--timeout", type=_positive_float, default=2.0, metavar="SECONDS",
                       help="CPU time of one call (2 s)")
    grade.add_argument("--submission-timeout", type=_positive_float, default=180.0, metavar="SECONDS",
                       help="wall-clock time of one whole submission (180 s)")
    grade.add_argument("--force", action="store_true", help="grade again students already graded in DIR")
    grade.add_argument("--due", metavar="WHEN", help="the due date (e.g. '2026-12-20 23:59', UTC unless a zone is "
                       "given): results say how late each submission's timestamp.txt is (default: the gradebook's)")
    grade.add_argument("--rubric", help="a rubric TOML file (default: the kit's own)")
    grade.add_argument("--assignment", help="the assignment graded (default: the one whose notebooks are there)")
    grade.add_argument("--quiet", action="store_true", help="no progress bar")
    grade.add_argument("--gradebook", metavar="DB", help="also write the scores into this nbgrader gradebook.db")
    grade.add_argument("--no-landlock", action="store_true", help=argparse.SUPPRESS)
    grade.add_argument("--no-namespaces", action="store_true", help=argparse.SUPPRESS)
    grade.set_defaults(run=lambda args: __import__("autograder.batch", fromlist=["main"]).main(args))
    gradescope = verbs.add_parser("gradescope", help="build the Gradescope autograder bundle")
    where = gradescope.add_mutually_exclusive_group(required=True)
    where.add_argument("--out", metavar="ZIP", help="write the bundle here (autograder.zip)")
    where.add_argument("--check", metavar="ZIP", help="say whether a bundle grades with this course's rubric and "
                       "cases (exit status 1 when it is stale)")
    where.add_argument("--run", dest="run_root", metavar="ROOT", help=argparse.SUPPRESS)  # inside Gradescope
    gradescope.add_argument("--assignment", help="the assignment the bundle grades (default: whichever the "
                            "submitted notebooks belong to)")
    gradescope.set_defaults(run=lambda args: __import__("autograder.gradescope", fromlist=["main"]).main(args))
    samples = verbs.add_parser("samples", help="write the sample submissions into DIR")
    samples.add_argument("out", metavar="DIR")
    samples.add_argument("--assignment", help="whose samples (default: the first assignment, matrix_logarithm)")
    samples.set_defaults(run=lambda args: __import__("autograder.samples", fromlist=["main"]).main(args))
    workspace = verbs.add_parser("workspace", help="copy the release's missing notebooks into the students' "
                                 "workspace (work/); say which have a newer release")
    workspace.add_argument("dir", nargs="?", metavar="DIR", help="the workspace (default: work/ in the course)")
    workspace.add_argument("--take", nargs="+", metavar="NOTEBOOK",
                           help="take the newer release of these notebooks (your copy goes to DIR/kept/, "
                                "your answers come along)")
    workspace.set_defaults(run=lambda args: __import__("autograder.workspace", fromlist=["main"]).main(args))
    release = verbs.add_parser("release", help="sync the rubric's points into solutions/ and generate notebooks/")
    release.set_defaults(run=lambda args: __import__("autograder.release", fromlist=["main"]).main())
    return top


def main(argv: Sequence[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return args.run(args)
    except UsageError as error:
        print(f"python -m autograder {args.verb}: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # `... | head`
        sys.stderr.close()
        return 0
