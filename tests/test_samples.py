"""The sample submissions of ``make demo``, for both assignments: each classic mistake is graded with a
diagnosis, not a fallback; the reference gets full marks; ``make demo`` grades every assignment."""

from __future__ import annotations

import re

import pytest

from autograder import samples
from autograder.batch import grade_class
from autograder.cases import SPECS
from autograder.course import ASSIGNMENTS, ROOT
from autograder.rubric import load
from autograder.submissions import discover

NOT_CLASSIC = ("reference", "hostile", "bare-release", "infinite-loop")
CLASSIC = [(assignment, name) for assignment, recipes in samples.RECIPES_OF.items() for name in recipes
           if name not in NOT_CLASSIC]


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """Every assignment's classic mistakes and reference, graded by the isolated grader: assignment -> rows."""
    rows_of = {}
    for assignment in ASSIGNMENTS:
        names = [name for a, name in CLASSIC if a == assignment] + ["reference"]
        folder = tmp_path_factory.mktemp(f"samples-{assignment}")
        samples.build(folder, names, assignment)
        _, rows = grade_class(discover([folder]), tmp_path_factory.mktemp("results"), load(), seed=11, jobs=2,
                              progress=False, assignment=assignment)
        rows_of[assignment] = dict(rows)
    return rows_of


@pytest.mark.parametrize("assignment,student", CLASSIC)
def test_every_failed_group_of_a_classic_mistake_names_its_diagnosis(graded, assignment, student):
    failed = [t for t in graded[assignment][student]["tests"] if t["score"] < t["max_score"]]
    assert failed, f"{student} lost nothing"
    for test in failed:
        function, group = test["name"].split(": ", 1)
        hints = [line[len("hint: "):] for line in test["output"].splitlines() if line.startswith("hint: ")]
        assert hints and hints[0], test["name"]
        assert hints[0] != SPECS[function].group(group).hint, f"{test['name']} got only the group's hint"


@pytest.mark.parametrize("assignment", list(ASSIGNMENTS))
def test_the_reference_sample_gets_full_marks(graded, assignment):
    assert graded[assignment]["reference"]["score"] == graded[assignment]["reference"]["max_score"] == 100


def test_every_assignment_has_samples_and_make_demo_grades_each():
    assert set(samples.RECIPES_OF) == set(ASSIGNMENTS)
    makefile = (ROOT / "Makefile").read_text()
    listed = re.search(r"^ASSIGNMENTS := (.+)$", makefile, re.M).group(1).split()
    assert listed == list(ASSIGNMENTS), "the Makefile's ASSIGNMENTS must be autograder/course.py's"
    assert "grading/samples/$$assignment" in makefile and "grading/results/$$assignment" in makefile
