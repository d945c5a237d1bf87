"""rigidbody.sampling: Haar-uniform rotations and the named edge cases, from an explicit Generator."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

import rigidbody as rb
from rigidbody import sampling


def test_same_seed_same_samples_and_no_global_state():
    a = sampling.random_rotations(np.random.default_rng(1), 10)
    np.random.seed(0)
    state = np.random.get_state()[1].copy()
    b = sampling.random_rotations(np.random.default_rng(1), 10)
    assert np.array_equal(a, b)
    assert np.array_equal(np.random.get_state()[1], state)  # numpy's global state untouched


def test_random_rotations_are_rotations():
    R = sampling.random_rotations(np.random.default_rng(2), (3, 100))
    assert R.shape == (3, 100, 3, 3)
    assert np.all(rb.is_rotation(R))


def test_random_rotations_are_haar_uniform():
    """Under the Haar measure the angle has density (1 - cos t) / pi on [0, pi]."""
    theta = rb.axis_angle(sampling.random_rotations(np.random.default_rng(3), 20000))[1]
    cdf = lambda t: (t - np.sin(t)) / math.pi  # noqa: E731
    assert stats.kstest(theta, cdf).pvalue > 1e-3
    # and the axis is uniform: its mean is near zero
    omega_hat = rb.axis_angle(sampling.random_rotations(np.random.default_rng(4), 20000))[0]
    assert np.abs(omega_hat.mean(axis=0)).max() < 0.03


def test_random_transforms_points_angles():
    rng = np.random.default_rng(5)
    assert np.all(rb.is_transform(sampling.random_transforms(rng, 7)))
    assert sampling.random_points(rng, 4, dim=2).shape == (4, 2)
    theta = sampling.random_angles(rng, 1000, 0.5, 1.0)
    assert theta.min() >= 0.5 and theta.max() < 1.0
    assert isinstance(sampling.random_angles(rng), float)


def test_edge_cases_are_named_unit_axes_and_cover_the_slides():
    cases = sampling.edge_cases(np.random.default_rng(6))
    names = [c.name for c in cases]
    assert len(set(names)) == len(names)
    for needed in ("theta = 0", "theta = pi about x", "theta = pi about y", "theta = pi about z",
                   "theta = pi - 1e-08 about a random axis", "theta = 1e-09 about a random axis"):
        assert needed in names
    assert any("tiny" in n for n in names)
    for case in cases:
        assert np.linalg.norm(case.omega_hat) == pytest.approx(1.0, abs=1e-15)
        assert 0.0 <= case.theta <= math.pi
        assert rb.is_rotation(case.R)


def test_pi_about_x_has_r33_minus_one():
    case = {c.name: c for c in sampling.edge_cases(np.random.default_rng(0))}["theta = pi about x"]
    assert case.R[2, 2] == -1.0
