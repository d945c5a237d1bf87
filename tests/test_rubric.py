"""The rubric: points and tolerances as data, checked against the cases with clear errors."""

from __future__ import annotations

import pytest

from autograder import rubric
from autograder.cases import SPECS


def test_the_default_rubric_fits_the_cases_and_totals_100_per_assignment():
    r = rubric.load()
    assert r.assignment_total("matrix_logarithm") == r.assignment_total("velocities_and_screws") == 100
    assert r.total == 200
    for spec in SPECS.values():
        assert set(r.weights[spec.name]) == {g.name for g in spec.groups}


def test_robustness_groups_are_about_ten_points_and_strict():
    r = rubric.load()
    for assignment in ("matrix_logarithm", "velocities_and_screws"):
        robust = [(s.name, g.name) for s in SPECS.values() for g in s.groups if g.kind == "robustness"
                  and s.assignment == assignment]
        assert 5 <= sum(r.weight(*key).points for key in robust) <= 12, assignment
    assert r.weight("log6", "tiny theta").tolerance <= 1e-9 and r.weight("log6", "theta just below pi").tolerance <= 1e-9
    near_pi = [r.weight(f, "theta just below pi").tolerance for f in ("log3", "axis_angle")]
    assert max(near_pi) <= 1e-9
    lecture = {r.weight(s.name, g.name).tolerance for s in SPECS.values() for g in s.groups if g.kind != "robustness"
               and s.name != "rotation_angle"}
    assert lecture == {1e-6}
    # rotation_angle (notebook 2, section 8) is the public exercise on precision
    assert r.weight("rotation_angle", "theta just below pi").tolerance <= 1e-9


def _write(tmp_path, text):
    path = tmp_path / "rubric.toml"
    path.write_text(text)
    return path


def _default_text() -> str:
    return rubric.DEFAULT_PATH.read_text()


def test_changing_a_weight_needs_no_code(tmp_path):
    text = _default_text().replace('[skew]\n"slide examples" = 1', '[skew]\n"slide examples" = 3').replace("matrix_logarithm = 100", "matrix_logarithm = 102")
    r = rubric.load(_write(tmp_path, text))
    assert r.weight("skew", "slide examples").points == 3 and r.assignment_total("matrix_logarithm") == 102


def test_a_total_that_does_not_add_up_is_named(tmp_path):
    text = _default_text().replace('[skew]\n"slide examples" = 1', '[skew]\n"slide examples" = 3')
    with pytest.raises(rubric.RubricError, match=r"the points of matrix_logarithm add up to 102, but \[totals\] says 100"):
        rubric.load(_write(tmp_path, text))


def test_a_missing_or_unknown_group_is_named(tmp_path):
    text = _default_text()
    at = text.index("[log3]")
    text = text[:at] + text[at:].replace('"R = I"', '"R is I"', 1)
    with pytest.raises(rubric.RubricError) as error:
        rubric.load(_write(tmp_path, text))
    assert '[log3] "R is I" is not a group of log3' in str(error.value)
    assert '[log3] has no points for group "R = I"' in str(error.value)


def test_bad_points_unknown_functions_and_broken_toml(tmp_path):
    with pytest.raises(rubric.RubricError, match="points must be a number >= 0"):
        rubric.load(_write(tmp_path, _default_text().replace('[skew]\n"slide examples" = 1', '[skew]\n"slide examples" = -1')))
    with pytest.raises(rubric.RubricError, match=r"\[log4\] is not a graded function"):
        rubric.load(_write(tmp_path, _default_text() + '\n[log4]\n"x" = 1\n'))
    with pytest.raises(rubric.RubricError, match="cannot read the rubric"):
        rubric.load(_write(tmp_path, "total = = 1"))
    with pytest.raises(rubric.RubricError, match="cannot read the rubric"):
        rubric.load(tmp_path / "nowhere.toml")


def test_the_environment_variable_points_at_another_rubric(tmp_path, monkeypatch):
    text = _default_text().replace("matrix_logarithm = 100", "matrix_logarithm = 100.5").replace('[skew]\n"slide examples" = 1', '[skew]\n"slide examples" = 1.5')
    monkeypatch.setenv(rubric.ENVIRONMENT_VARIABLE, str(_write(tmp_path, text)))
    assert rubric.load().assignment_total("matrix_logarithm") == 100.5
