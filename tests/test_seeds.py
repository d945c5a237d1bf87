"""Same code, same grade: no seed decides a score.

The corpus of mistakes (``tests/mutants.py``: the mutants and the textbook
variants of the logarithm -- Modern Robotics' MatrixLog3, exact trace tests,
tolerances 1e-4, 1e-6, 1e-9, np.isclose, np.allclose(R, I)) is graded under
20 seeds through the in-process engine (what ``check`` and ``grade`` use),
through ``check`` itself, and through the isolated grader, and every one
must get the same score, group by group, on every seed -- and the same score
in both engines.
"""

from __future__ import annotations

import dataclasses
import re
from collections import defaultdict

import numpy as np
import pytest

from autograder import check
from autograder.batch import grade_class
from autograder.cases import SPECS, specs_of
from autograder.course import ASSIGNMENTS
from autograder.engine import grade_spec
from autograder.inprocess import InProcessRunner
from autograder.model import group_rng
from autograder.results import function_scores
from autograder.rubric import load
from autograder.submissions import discover
from tests import factory
from tests.mutants import cell_source
from tests.test_mutants import MUTANTS, with_mutant

RUBRIC = load()
SEEDS = list(range(7001, 7021))  # 20 seeds, fixed: the test reproduces
assert len(SEEDS) >= 20


def _same_cases(spec, group, seeds) -> bool:
    """Whether the group makes the very same inputs under every seed."""
    first = group.make(group_rng(seeds[0], spec.name, group.name))
    for seed in seeds[1:]:
        other = group.make(group_rng(seed, spec.name, group.name))
        if [c.label for c in other] != [c.label for c in first]:
            return False
        for a, b in zip(first, other):
            if not all(np.array_equal(np.asarray(u, dtype=object if not hasattr(u, "shape") else None),
                                      np.asarray(v, dtype=object if not hasattr(v, "shape") else None))
                       for u, v in zip(a.args, b.args)):
                return False
    return True


#: Each spec split into the groups whose cases are the same under every seed and those that vary.
FIXED = {name: {g.name for g in spec.groups if _same_cases(spec, g, SEEDS[:3])} for name, spec in SPECS.items()}
SEEDED = {name: dataclasses.replace(spec, groups=tuple(g for g in spec.groups if g.name not in FIXED[name]))
          for name, spec in SPECS.items()}


def _target(function: str, implementation):
    namespace = with_mutant(function, implementation)
    return namespace if SPECS[function].kind == "values" else namespace[function]


def test_the_fixed_groups_really_are_fixed():
    """A group counted as fixed makes the same cases under all 20 seeds (so its outcome cannot vary)."""
    for name, spec in SPECS.items():
        for group in spec.groups:
            if group.name in FIXED[name]:
                assert _same_cases(spec, group, SEEDS), f"{name}: {group.name}"
    # the groups a seed could decide are the random ones, and they hold fixed cases at their edges
    assert "theta near pi" in FIXED["log3"] and "theta just below pi" in FIXED["log3"]
    assert "random" not in FIXED["log3"]


def _in_process(function: str, implementation) -> dict[int, dict[str, float]]:
    """Points per group of the seeded groups, per seed (the in-process engine)."""
    target = _target(function, implementation)
    scores = {}
    for seed in SEEDS:
        result = grade_spec(SEEDED[function], InProcessRunner(target), RUBRIC, seed)
        scores[seed] = {g.group: g.points for g in result.groups}
    return scores


def _full_in_process(function: str, implementation, seed: int) -> float:
    return grade_spec(SPECS[function], InProcessRunner(_target(function, implementation)), RUBRIC, seed).score


#: The textbook variants the issue measured, graded through check itself (the in-process engine, every group).
CHECKED = [
    "log3 as Modern Robotics' MatrixLog3", "log3 with an exact trace test", "axis_angle with an exact trace test",
    "axis_angle with |tr R + 1| < 1e-4", "axis_angle with |cos theta + 1| < 1e-4", "axis_angle with |tr R + 1| < 1e-6", "axis_angle with |tr R + 1| < 1e-9",
    "axis_angle with np.isclose", "axis_angle with np.allclose(R, I)", "log3 snapping with np.isclose(tr R, -1)",
    "log3 textbook with acos", "rotation_angle by acos",
]


@pytest.mark.parametrize("mutant", [m for m in MUTANTS if m not in CHECKED])
def test_the_in_process_engine_gives_each_mistake_the_same_score_on_every_seed(mutant):
    """The groups whose cases vary with the seed (the others cannot vary); CHECKED go through check below."""
    function, implementation, _ = MUTANTS[mutant]
    scores = _in_process(function, implementation)
    distinct = {tuple(sorted(s.items())) for s in scores.values()}
    assert len(distinct) == 1, f"{mutant}: {function} scores by seed: {scores}"


ROW = re.compile(r"^  (PASS|FAIL|pass|fail)  (.+?)  +(\S+/\S+)", re.M)


@pytest.mark.parametrize("mutant", CHECKED)
def test_check_shows_each_textbook_variant_the_same_table_and_number_on_every_seed(mutant, capsys):
    function, implementation, _ = MUTANTS[mutant]
    seen = set()
    for seed in SEEDS:
        number = check(function, _target(function, implementation), seed=seed)
        rows = tuple(ROW.findall(capsys.readouterr().out))
        assert rows, "no table"
        seen.add((number, rows))
    assert len(seen) == 1, f"{mutant}: check differs between seeds"


# ------------------------------------------------------------------ the isolated grader


def _classes() -> dict[str, dict[str, dict[str, tuple[str, object]]]]:
    """The corpus packed into few submissions per assignment: assignment -> student -> function -> mistake.

    The k-th student of an assignment holds the k-th mistake of each of its functions.
    """
    by_function = defaultdict(list)
    for name, (function, implementation, _) in MUTANTS.items():
        by_function[function].append((name, implementation))
    packed = {}
    for assignment in ASSIGNMENTS:
        mine = {f: v for f, v in by_function.items() if SPECS[f].assignment == assignment}
        size = max(len(v) for v in mine.values())
        packed[assignment] = {f"{assignment}-{k:02d}": {f: v[k] for f, v in mine.items() if k < len(v)}
                              for k in range(size)}
    return packed


def _write_class(folder, students) -> None:
    """One notebook per student: numpy, then a cell per mistake (a function it lacks simply scores 0).

    Only the mistakes are graded, so twenty seeds of the whole corpus take a couple of minutes.
    """
    skeleton = factory.load("02_matrix_logarithm")
    for student, mistakes in students.items():
        notebook = dict(skeleton, cells=[])
        factory.append_code(notebook, "import numpy as np\n")
        for function, (_, implementation) in sorted(mistakes.items()):
            factory.append_code(notebook, cell_source(function, implementation))
        factory.write(folder / student, "mistakes", notebook)


@pytest.fixture(scope="module")
def isolated(tmp_path_factory):
    """Every packed submission graded by the isolated grader under each of the 20 seeds: seed -> student -> scores."""
    packed = _classes()
    graded, results = defaultdict(dict), defaultdict(dict)
    for assignment, students in packed.items():
        folder = tmp_path_factory.mktemp(f"corpus-{assignment}")
        _write_class(folder, students)
        submissions = discover([folder])
        for seed in SEEDS:
            out = tmp_path_factory.mktemp(f"seed-{seed}")
            _, rows = grade_class(submissions, out, RUBRIC, seed=seed, jobs=2, progress=False, assignment=assignment)
            graded[seed].update({student: function_scores(data) for student, data in rows})
            results[seed].update(rows)
    return packed, graded, results


def test_the_isolated_grader_gives_every_submission_the_same_scores_on_every_seed(isolated):
    packed, graded, _ = isolated
    assert all(len(by_student) == sum(map(len, packed.values())) for by_student in graded.values())
    first = graded[SEEDS[0]]
    for seed, by_student in graded.items():
        assert by_student == first, f"seed {seed} differs from seed {SEEDS[0]}"


def test_both_engines_give_each_mistake_the_same_score(isolated):
    packed, graded, _ = isolated
    scores = graded[SEEDS[0]]
    for assignment, students in packed.items():
        for student, mistakes in students.items():
            for function, (name, implementation) in mistakes.items():
                assert scores[student][function] == _full_in_process(function, implementation, SEEDS[0]), name
            absent = set(specs_of(assignment)) - set(mistakes)
            assert set(scores[student]) <= set(specs_of(assignment))  # graded as its assignment
            assert all(scores[student].get(f, 0.0) == 0.0 for f in absent)


def test_the_isolated_grader_gives_each_mutant_its_groups_and_diagnoses(isolated):
    """The mutant contract of tests/test_mutants.py, through the isolated grader, on two of the seeds.

    A random group shows the first random case that fails, which depends on the seed, and its
    diagnosis fits that case (the log of R^T is 'the wrong sign' near pi): there the hint must be a
    diagnosis, not the group's fallback; every fixed group must give the contract's diagnosis.
    """
    packed, _, results = isolated
    for seed in (SEEDS[0], SEEDS[-1]):
        for student, mistakes in (item for students in packed.values() for item in students.items()):
            tests = {t["name"]: t for t in results[seed][student]["tests"]}
            for function, (name, _) in mistakes.items():
                expected = MUTANTS[name][2]
                failed = {t.split(": ", 1)[1]: tests[t] for t in tests
                          if t.startswith(function + ": ") and tests[t]["score"] < tests[t]["max_score"]}
                assert set(failed) == set(expected), name
                for group, test in failed.items():
                    hint = next(line for line in test["output"].splitlines() if line.startswith("hint: "))[6:]
                    if group in FIXED[function]:
                        assert expected[group] in hint, (name, group, hint)
                    else:
                        assert hint != SPECS[function].group(group).hint, (name, group, "only the fallback")
