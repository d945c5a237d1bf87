"""rigidbody.twists: accuracy against 50-digit arithmetic, and properties against independent oracles.

Accuracy, in units of float64 eps (``oracle.exp6`` / ``oracle.log6``, checked
against mpmath's ``expm``): the rotation block absolutely, as
``tests/test_accuracy.py`` measures rotations and rotation vectors; the
translation block relative to its own length -- ``||p||`` for ``exp6``,
``||v theta||`` for ``log6`` (``oracle.relative_error``).  At ``theta = pi``
both signs of ``omega_hat`` are right: the result is compared with the exact
logarithm of the sign it chose.

Every test draws from a generator of its own: seeded by its category's name,
by the ``rng`` fixture (seeded by the test's id) or by hypothesis.
"""

from __future__ import annotations

import math
import zlib

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.linalg import expm, logm
from scipy.spatial.transform import Rotation

import rigidbody as rb
from rigidbody import numerics, sampling, twists
from tests import oracle

CTX = oracle.CTX
EPS = oracle.EPS
PI = math.pi

quaternions = arrays(np.float64, 4, elements=st.floats(-1, 1)).filter(lambda q: np.linalg.norm(q) > 1e-3)
points = arrays(np.float64, 3, elements=st.floats(-1e3, 1e3))
ball = arrays(np.float64, 3, elements=st.floats(-1.8, 1.8))  # ||w|| < pi
rotation_vectors = arrays(np.float64, 3, elements=st.floats(-10, 10))
twists_6 = arrays(np.float64, 6, elements=st.floats(-1e3, 1e3))


def _category_rng(name: str) -> np.random.Generator:
    """The generator of one category, seeded by its name: adding a category changes no other."""
    return np.random.default_rng(zlib.crc32(name.encode()))


@pytest.fixture
def rng(request) -> np.random.Generator:
    """A generator of the test's own, seeded by its id (parameters included)."""
    return np.random.default_rng(zlib.crc32(request.node.nodeid.encode()))


def _transform(q, p) -> np.ndarray:
    return rb.rp_to_trans(Rotation.from_quat(q).as_matrix(), p)


def _scaled_points(rng, n: int, low: float, high: float) -> np.ndarray:
    """Normal 3-vectors scaled by 10^U(low, high)."""
    return rng.standard_normal((n, 3)) * 10.0 ** rng.uniform(low, high, (n, 1))


def _axes(rng, n: int) -> np.ndarray:
    return np.concatenate([np.eye(3), sampling.random_unit_vectors(rng, n)])


# ==========================================================================
# Accuracy against 50-digit arithmetic
# ==========================================================================

THETA0 = numerics.TWIST_SERIES_THETA
THRESHOLD = "theta = 1 (the series threshold) and its neighbours"
NEAR_THRESHOLD = [
    THETA0 * (1 - 1e-9), np.nextafter(THETA0, 0), THETA0, np.nextafter(THETA0, 2), THETA0 * (1 + 1e-9)
]  # fmt: skip


def _exp6_category(name: str) -> np.ndarray:
    """The twists ``V = (w, u)`` (shape ``(n, 6)``) of one exp6 category."""
    rng = _category_rng("exp6: " + name)

    def about(axes, theta, scale=(-1, 1)):
        w = axes * np.reshape(theta, (-1, 1))
        return np.concatenate([w, _scaled_points(rng, len(w), *scale)], axis=1)

    if name == "random":
        return about(sampling.random_unit_vectors(rng, 1000), rng.uniform(0, PI, 1000), (-3, 3))
    if name.startswith("theta = pi - "):
        return about(_axes(rng, 40), PI - float(name.split(" - ")[1]))
    if name.startswith("theta = pi about"):
        axes = np.eye(3) if name.endswith("x, y, z") else sampling.random_unit_vectors(rng, 40)
        axes = np.concatenate([axes, -axes, axes, -axes])  # both signs, two translations each
        return about(axes, PI)
    if name == THRESHOLD:
        axes = _axes(rng, 10)
        theta = np.repeat(NEAR_THRESHOLD, len(axes))
        return about(np.tile(axes, (len(NEAR_THRESHOLD), 1)), theta)
    if name.startswith("theta = "):
        return about(_axes(rng, 40), float(name.split(" = ")[1]))
    if name == "pure translations (omega = 0)":
        return np.concatenate([np.zeros((40, 3)), _scaled_points(rng, 40, -6, 6)], axis=1)
    if name == "pure rotations (v = 0)":
        w = sampling.random_unit_vectors(rng, 40) * rng.uniform(0, PI, (40, 1))
        return np.concatenate([w, np.zeros((40, 3))], axis=1)
    if name == "large translations":
        return about(sampling.random_unit_vectors(rng, 100), rng.uniform(0, PI, 100), (6, 12))
    raise KeyError(name)


SMALL = ["1e-15", "1e-12", "1e-08", "1e-06", "0.0001"]
GAPS = ["1e-12", "1e-08", "1e-06", "0.0001"]
COMMON = [
    "random",
    *(f"theta = {t}" for t in SMALL),
    THRESHOLD,
    *(f"theta = pi - {g}" for g in GAPS),
    "theta = pi about x, y, z",
    "theta = pi about random axes",
    "large translations",
]
EXP6_CATEGORIES = [*COMMON, "pure translations (omega = 0)", "pure rotations (v = 0)"]


def _exp6_errors(V: np.ndarray) -> tuple[float, float]:
    """Worst (rotation, translation) error of ``exp6`` on the twists ``V``, in eps."""
    T = rb.exp6(rb.vec_to_se3(V))
    rotation, translation = 0.0, 0.0
    for t, v in zip(T, V):
        R, p = oracle.exp6(v)
        rotation = max(rotation, oracle.max_error(t[:3, :3], R))
        translation = max(translation, oracle.relative_error(t[:3, 3], p))
    return rotation, translation


@pytest.mark.parametrize("category", EXP6_CATEGORIES)
def test_exp6_within_4_eps(category):
    V = _exp6_category(category)
    rotation, translation = _exp6_errors(V)
    assert rotation <= 4.0, f"exp6, {category}: R off by {rotation:.2f} eps"
    assert translation <= 4.0, f"exp6, {category}: p off by {translation:.2f} eps of ||p||"


def _log6_category(name: str) -> tuple[np.ndarray, bool]:
    """The transformations (shape ``(n, 4, 4)``) of one log6 category, and whether either sign is right."""
    rng = _category_rng("log6: " + name)

    def about(axes, theta, scale=(-1, 1)):
        theta = np.broadcast_to(np.asarray(theta, dtype=object), (len(axes),))
        R = [oracle.to_float(oracle.rotation(a, t)) for a, t in zip(axes, theta)]
        return rb.rp_to_trans(np.array(R), _scaled_points(rng, len(R), *scale))

    if name == "random":
        R = [oracle.to_float(oracle.quaternion_rotation(q)) for q in rng.standard_normal((1000, 4))]
        return rb.rp_to_trans(np.array(R), _scaled_points(rng, 1000, -3, 3)), False
    if name.startswith("theta = pi - "):
        return about(_axes(rng, 40), CTX.pi - CTX.mpf(name.split(" - ")[1])), False
    if name.startswith("theta = pi about"):
        axes = np.eye(3) if name.endswith("x, y, z") else sampling.random_unit_vectors(rng, 40)
        return about(np.concatenate([axes] * 3), CTX.pi), True
    if name == THRESHOLD:
        axes = _axes(rng, 10)
        theta = [CTX.mpf(float(t)) for t in NEAR_THRESHOLD for _ in axes]
        return about(np.tile(axes, (len(NEAR_THRESHOLD), 1)), theta), False
    if name.startswith("theta = "):
        return about(_axes(rng, 40), CTX.mpf(name.split(" = ")[1])), False
    if name == "pure translations (R = I)":
        return rb.Trans(_scaled_points(rng, 40, -6, 6)), False
    if name == "pure rotations (p = 0)":
        R = [oracle.to_float(oracle.quaternion_rotation(q)) for q in rng.standard_normal((40, 4))]
        return rb.rp_to_trans(np.array(R), np.zeros(3)), False
    if name == "large translations":
        R = [oracle.to_float(oracle.quaternion_rotation(q)) for q in rng.standard_normal((100, 4))]
        return rb.rp_to_trans(np.array(R), _scaled_points(rng, 100, 6, 12)), False
    raise KeyError(name)


LOG6_CATEGORIES = [*COMMON, "pure translations (R = I)", "pure rotations (p = 0)"]


def _log6_errors(T: np.ndarray, sign_free: bool) -> tuple[float, float]:
    """Worst (rotation vector, translation) error of ``log6`` on ``T``, in eps."""
    V = rb.se3_to_vec(rb.log6(T))
    rotation, translation = 0.0, 0.0
    for v, t in zip(V, T):
        w, u = oracle.log6(t)
        if sign_free and sum(CTX.mpf(float(a)) * b for a, b in zip(v[:3], w)) < 0:
            w, u = oracle.log6(t, sign=-1)  # the other logarithm at theta = pi
        rotation = max(rotation, oracle.max_error(v[:3], w))
        translation = max(translation, oracle.relative_error(v[3:], u))
    return rotation, translation


@pytest.mark.parametrize("category", LOG6_CATEGORIES)
def test_log6_within_4_eps(category):
    T, sign_free = _log6_category(category)
    rotation, translation = _log6_errors(T, sign_free)
    assert rotation <= 4.0, f"log6, {category}: omega_hat theta off by {rotation:.2f} eps"
    assert translation <= 4.0, f"log6, {category}: v theta off by {translation:.2f} eps of ||v theta||"


def test_log6_at_pi_takes_either_sign_and_follows_it():
    """Rot(x, pi) is exact: both w = +-pi x are logarithms, with different v theta."""
    T = rb.rp_to_trans(np.diag([1.0, -1.0, -1.0]), [0.3, -1.0, 2.0])
    V = rb.se3_to_vec(rb.log6(T))
    assert abs(V[0]) == PI and V[1] == V[2] == 0.0
    w, u = oracle.log6(T, sign=int(np.sign(V[0])))
    assert oracle.max_error(V[:3], w) <= 1.0 and oracle.relative_error(V[3:], u) <= 4.0
    for sign in (1, -1):  # the other sign is a logarithm too
        other = np.concatenate([sign * V[:3], oracle.to_float(CTX.matrix(oracle.log6(T, sign)[1]))])
        np.testing.assert_allclose(rb.exp6(rb.vec_to_se3(other)), T, atol=4 * EPS * 3)


def test_the_oracle_agrees_with_mpmath_expm():
    """``oracle.exp6`` (Proposition 3.25 at high precision) against mpmath's power series."""
    rng = _category_rng("oracle")
    V = np.concatenate([_exp6_category("random")[:10], _exp6_category("theta = 1e-08")[:3]])
    V = np.concatenate([V, [[0, 0, 0, 1.0, 2.0, 3.0]], rng.standard_normal((3, 6))])
    for v in V:
        R, p = oracle.exp6(v)
        M = oracle.expm6(v)
        scale = max(1, float(CTX.sqrt(sum(x * x for x in p))))
        assert max(abs(M[i, j] - R[i, j]) for i in range(3) for j in range(3)) < 1e-45
        assert max(abs(M[i, 3] - p[i]) for i in range(3)) < 1e-45 * scale


# ==========================================================================
# The coefficients: series below numerics.TWIST_SERIES_THETA, closed forms above
# ==========================================================================


def _exact_coefficients(theta):
    """The coefficients at ``theta`` (a float or an mpf), to 60 digits (call under ``mpmath.workdps(60)``)."""
    with mpmath.workdps(90):
        t = mpmath.mpf(theta)
        half = t / 2
        return {
            "a": mpmath.sin(t) / t,
            "b": (1 - mpmath.cos(t)) / t**2,
            "c": (t - mpmath.sin(t)) / t**3,
            "e": (1 - half * mpmath.cot(half)) / t**2,
        }


def test_the_series_are_truncated_below_rounding_at_the_threshold():
    """The first omitted term at theta = TWIST_SERIES_THETA is below 2^-56 of the sum."""
    x = THETA0**2
    exact = _exact_coefficients(THETA0)
    with mpmath.workdps(60):
        for name, series, j in zip("abc", twists._EXP6_SERIES, (1, 2, 3)):
            k = len(series)
            omitted = mpmath.mpf(x) ** k / mpmath.factorial(2 * k + j)
            assert omitted < 2.0**-56 * exact[name], name
        n = len(twists._LOG6_SERIES) + 1
        omitted = abs(mpmath.bernoulli(2 * n)) / mpmath.factorial(2 * n) * mpmath.mpf(x) ** (n - 1)
        assert omitted < 2.0**-56 * exact["e"]


def test_the_log6_series_are_bernoulli_numbers():
    with mpmath.workdps(40):
        for n, c in enumerate(twists._LOG6_SERIES, start=1):
            exact = abs(mpmath.bernoulli(2 * n)) / mpmath.factorial(2 * n)
            assert c == float(exact)


def test_the_coefficients_are_accurate_on_both_sides_of_the_threshold():
    """Series (theta < 1): every coefficient within 1 eps, relative.

    Closed forms (theta >= 1): b, c and e within 8 eps, relative (c and e may
    lose a digit to cancellation near 1); a = sin(theta)/theta and k =
    (theta/2) cot(theta/2) within 1 eps absolutely -- they vanish at pi, where
    their relative error is that of theta's last bit, not of the formula.
    """
    below = np.geomspace(1e-12, THETA0, 200, endpoint=False)
    theta = np.concatenate([below, NEAR_THRESHOLD, np.linspace(THETA0, PI, 100)])
    x = theta * theta
    a, b, c = twists._exp6_coefficients(x)
    k, e = twists._log6_coefficients(x)
    with mpmath.workdps(60):
        for i, t2 in enumerate(x):
            exact = _exact_coefficients(mpmath.sqrt(mpmath.mpf(float(t2))))  # theta^2 as rounded
            exact["k"] = 1 - exact["e"] * mpmath.mpf(float(t2))
            series = t2 < THETA0**2
            for name, value in zip("abcek", (a[i], b[i], c[i], e[i], k[i])):
                error = abs(mpmath.mpf(float(value)) - exact[name])
                if series or name in "bce":
                    error /= exact[name]
                bound = 1.0 if series or name in "ak" else 8.0
                assert float(error) / EPS <= bound, f"{name} at theta = {theta[i]!r}: {float(error) / EPS:.2f}"


def test_by_subtraction_the_book_loses_the_digits_the_series_keep():
    """Why there is a threshold: 1/theta - cot(theta/2)/2 (MatrixLog6) at theta = 1e-4."""
    theta = 1e-4
    book = (1 / theta - 1 / math.tan(theta / 2) / 2) / theta  # = e, by subtraction
    _, e = twists._log6_coefficients(np.array(theta * theta))
    with mpmath.workdps(60):
        exact = _exact_coefficients(mpmath.sqrt(mpmath.mpf(theta * theta)))["e"]
        assert float(abs(book / exact - 1)) > 1e4 * EPS
        assert float(abs(float(e) / exact - 1)) <= EPS


def test_the_coefficients_are_continuous_at_the_threshold():
    x = np.array(NEAR_THRESHOLD[1:4]) ** 2  # the floats just below, at and just above it
    for values in (*twists._exp6_coefficients(x), *twists._log6_coefficients(x)):
        assert np.ptp(values) <= 8 * EPS * np.abs(values).max()


# ==========================================================================
# vec_to_se3 / se3_to_vec
# ==========================================================================


@given(twists_6)
def test_se3_to_vec_inverts_vec_to_se3_exactly(V):
    S = rb.vec_to_se3(V)
    assert np.array_equal(S[:3, :3], rb.skew(V[:3])) and np.array_equal(S[:3, 3], V[3:])
    assert np.array_equal(S[3], np.zeros(4))
    assert np.array_equal(rb.se3_to_vec(S), V)


def test_vec_to_se3_is_batched(rng):
    V = rng.standard_normal((2, 5, 6))
    S = rb.vec_to_se3(V)
    assert S.shape == (2, 5, 4, 4)
    assert np.array_equal(S[1, 3], rb.vec_to_se3(V[1, 3]))
    assert np.array_equal(rb.se3_to_vec(S), V)


# ==========================================================================
# The adjoint
# ==========================================================================


def test_adjoint_is_a_homomorphism_and_its_inverse_is_the_adjoint_of_the_inverse(rng):
    """[Ad_T1][Ad_T2] = [Ad_T1T2] and [Ad_T]^-1 = [Ad_T^-1] (Lynch & Park, Proposition 3.21)."""
    T1, T2 = sampling.random_transforms(rng, (2, 200), scale=3.0)
    np.testing.assert_allclose(rb.adjoint(T1) @ rb.adjoint(T2), rb.adjoint(T1 @ T2), atol=1e-13)
    np.testing.assert_allclose(np.linalg.inv(rb.adjoint(T1)), rb.adjoint(rb.trans_inv(T1)), atol=1e-13)
    identity = np.broadcast_to(np.eye(6), (200, 6, 6))
    np.testing.assert_allclose(rb.adjoint(T1) @ rb.adjoint(rb.trans_inv(T1)), identity, atol=1e-13)


@given(quaternions, points, twists_6)
def test_adjoint_changes_the_frame_of_a_twist(q, p, V):
    """[Ad_T V] = T [V] T^-1."""
    T = _transform(q, p)
    scale = (1 + np.abs(p).max()) * (1 + np.abs(V).max())
    np.testing.assert_allclose(
        rb.vec_to_se3(rb.adjoint(T) @ V), T @ rb.vec_to_se3(V) @ rb.trans_inv(T), atol=1e-14 * scale
    )


def test_adjoint_of_the_identity_and_of_a_rotation():
    assert np.array_equal(rb.adjoint(np.eye(4)), np.eye(6))
    R = rb.rodrigues([0, 0, 1], 0.3)
    Ad = rb.adjoint(rb.rp_to_trans(R, np.zeros(3)))
    assert np.array_equal(Ad[:3, :3], R) and np.array_equal(Ad[3:, 3:], R) and not Ad[3:, :3].any()


@pytest.mark.parametrize("t0", [0.0, 0.7])
def test_body_and_spatial_twists_of_a_moving_frame(rng, t0):
    """T(t) = T_sb e^([V_b] t): T^-1 T-dot = [V_b], T-dot T^-1 = [V_s] = [Ad_T V_b] (central differences)."""
    T_sb = sampling.random_transforms(rng, 20)
    V_b = rng.standard_normal((20, 6))

    def T(t):
        return T_sb @ rb.exp6(rb.vec_to_se3(V_b * t))

    h = 1e-5
    T_dot = (T(t0 + h) - T(t0 - h)) / (2 * h)
    T_t = T(t0)
    np.testing.assert_allclose(rb.trans_inv(T_t) @ T_dot, rb.vec_to_se3(V_b), atol=1e-8)
    V_s = np.einsum("nij,nj->ni", rb.adjoint(T_t), V_b)
    np.testing.assert_allclose(T_dot @ rb.trans_inv(T_t), rb.vec_to_se3(V_s), atol=1e-8)
    if t0 == 0.0:  # V_s = [Ad_T_sb] V_b
        np.testing.assert_allclose(V_s, np.einsum("nij,nj->ni", rb.adjoint(T_sb), V_b), atol=1e-14)


# ==========================================================================
# Screw axes
# ==========================================================================


pitches = st.one_of(st.floats(-10, 10), st.just(0.0), st.just(math.inf))


@given(points.map(lambda q: q / 100), quaternions, pitches, st.floats(-6, 6))
def test_screw_motion_is_a_rotation_about_the_axis_and_a_slide_along_it(q, quat, h, theta):
    """e^([S] theta) = Trans(q) Rot(s_hat, theta) Trans(-q) Trans(h theta s_hat).

    Points of the axis move along s_hat only, by h theta; h = 0 is a pure
    rotation about the axis through q, h = inf a translation along s_hat.
    """
    s_hat = Rotation.from_quat(quat).as_matrix()[:, 0]
    S = rb.screw_to_axis(q, s_hat, h)
    T = rb.exp6(rb.vec_to_se3(S * theta))
    if h == math.inf:  # a pure translation along s_hat
        assert np.array_equal(S, np.concatenate([np.zeros(3), s_hat]))
        np.testing.assert_allclose(T, rb.Trans(theta * s_hat), atol=1e-14)
        return
    np.testing.assert_allclose(S[:3], s_hat, rtol=0, atol=0)
    expected = rb.Trans(q) @ rb.Rot(s_hat, theta) @ rb.Trans(-q) @ rb.Trans(h * theta * s_hat)
    np.testing.assert_allclose(T, expected, atol=1e-12)
    for t in (-2.0, 0.0, 3.0):  # points of the axis slide along it by h theta
        x = q + t * s_hat
        np.testing.assert_allclose(rb.transform_point(T, x), x + h * theta * s_hat, atol=1e-12)
    if h == 0.0:  # a pure rotation about the axis through q
        np.testing.assert_allclose(rb.transform_point(T, q), q, atol=1e-12)
        np.testing.assert_allclose(T[:3, :3], rb.rodrigues(s_hat, theta), atol=1e-14)


def test_screw_to_axis_broadcasts_and_mixes_finite_and_infinite_pitches(rng):
    q = rng.standard_normal((4, 1, 3))
    s_hat = sampling.random_unit_vectors(rng, 5)
    h = np.array([0.0, 2.0, np.inf, -1.0, np.inf])
    S = rb.screw_to_axis(q, s_hat, h)
    assert S.shape == (4, 5, 6)
    for i in range(4):
        for j in range(5):
            assert np.array_equal(S[i, j], rb.screw_to_axis(q[i, 0], s_hat[j], h[j]))
    assert np.array_equal(S[:, 2], np.broadcast_to(np.concatenate([np.zeros(3), s_hat[2]]), (4, 6)))


def test_screw_to_axis_matches_the_book_definition(rng):
    """S = (s_hat, -s_hat x q + h s_hat)."""
    q, s_hat, h = rng.standard_normal(3), sampling.random_unit_vectors(rng), 0.4
    expected = np.concatenate([s_hat, -np.cross(s_hat, q) + h * s_hat])
    np.testing.assert_allclose(rb.screw_to_axis(q, s_hat, h), expected, rtol=0, atol=1e-15)


@pytest.mark.parametrize(
    "args, message",
    [
        (([0, 0, 0], [0, 0, 2], 1.0), r"`s_hat` to be a unit vector, got norm 2"),
        (([0, 0, 0], [[0, 0, 1], [0, 1.1, 0]], 1.0), r"unit vector, got norm 1\.1 at index \(1,\)"),
        (([0, 0, 0], [0, 0, 1], np.nan), r"`h` to be a finite pitch or np.inf .*got nan"),
        (([0, 0, 0], [0, 0, 1], -np.inf), r"got -inf"),
        (([0, 0], [0, 0, 1], 1.0), r"Expected `q` to have shape \(\.\.\., 3\), got \(2,\)"),
        (([0, 0, np.inf], [0, 0, 1], 1.0), r"`q` to be finite"),
    ],
)
def test_screw_to_axis_refuses_bad_input(args, message):
    with pytest.raises(ValueError, match=message):
        rb.screw_to_axis(*args)


# ==========================================================================
# exp6 and log6: properties
# ==========================================================================


@given(rotation_vectors, points)
@settings(max_examples=300, deadline=None)  # the time is scipy's expm
def test_exp6_agrees_with_scipy_expm_and_lands_in_SE3(w, u):
    S = rb.vec_to_se3(np.concatenate([w, u]))
    T = rb.exp6(S)
    assert rb.is_transform(T)
    assert np.array_equal(T[3], [0.0, 0.0, 0.0, 1.0])
    np.testing.assert_allclose(T, expm(S), atol=1e-12 * (1 + np.abs(u).max()))


@given(quaternions, points)
@settings(max_examples=200, deadline=None)  # the time is scipy's logm
def test_log6_agrees_with_scipy_logm_away_from_pi(q, p):
    T = _transform(q, p)
    if np.linalg.norm(rb.unskew(rb.log3(T[:3, :3]))) > PI - 0.1:  # logm is ill-conditioned at pi
        return
    with np.errstate(all="ignore"):  # logm's norm estimate divides subnormals
        expected = logm(T).real
    np.testing.assert_allclose(rb.log6(T), expected, atol=1e-11 * (1 + np.abs(p).max()))


@given(ball, points)
@settings(max_examples=300)
def test_log6_inverts_exp6_below_pi(w, u):
    S = rb.vec_to_se3(np.concatenate([w, u]))
    np.testing.assert_allclose(rb.log6(rb.exp6(S)), S, atol=1e-13 * (1 + np.abs(u).max()))


def test_exp6_of_log6_is_T_on_random_and_edge_case_rotations(rng):
    cases = sampling.edge_cases(rng)
    R = np.concatenate([sampling.random_rotations(rng, 500), [case.R for case in cases]])
    T = rb.rp_to_trans(R, sampling.random_points(rng, len(R), scale=10.0))
    S = rb.log6(T)
    error = np.abs(rb.exp6(S) - T).max(axis=(-2, -1))
    assert np.all(error <= 8 * EPS * (1 + np.abs(T[:, :3, 3]).max(axis=-1)))
    V = rb.se3_to_vec(S)
    assert np.all(np.linalg.norm(V[:, :3], axis=-1) <= PI * (1 + 2 * EPS))  # theta in [0, pi]
    assert np.array_equal(S[:, 3], np.zeros((len(R), 4)))


def test_pure_translations_are_exact():
    p = np.array([[1.0, -2.0, 3.0], [1e-300, 0.0, 5e300]])
    T = rb.exp6(rb.vec_to_se3(np.concatenate([np.zeros((2, 3)), p], axis=1)))
    assert np.array_equal(T, rb.Trans(p))
    S = rb.log6(rb.Trans(p))
    assert np.array_equal(S, rb.vec_to_se3(np.concatenate([np.zeros((2, 3)), p], axis=1)))


def test_pure_rotations_have_no_translation():
    w = np.array([[0.3, -0.2, 1.0], [PI, 0.0, 0.0], [1e-12, 0.0, 0.0]])
    T = rb.exp6(rb.vec_to_se3(np.concatenate([w, np.zeros((3, 3))], axis=1)))
    assert np.array_equal(T[:, :3, 3], np.zeros((3, 3)))
    np.testing.assert_array_equal(T[:, :3, :3], rb.exp3(rb.skew(w)))
    S = rb.log6(T)
    assert np.array_equal(S[:, :3, 3], np.zeros((3, 3)))
    np.testing.assert_array_equal(S[:, :3, :3], rb.log3(T[:, :3, :3]))


def test_exp6_of_any_theta_and_any_omega_norm(rng):
    """[S] theta need not have a unit omega: exp6 of (S theta) is e^([S] theta) for every theta."""
    S = rb.screw_to_axis(rng.standard_normal(3), sampling.random_unit_vectors(rng), 0.5)
    for theta in (-7.0, -PI, 2 * PI, 12.5):
        M = rb.vec_to_se3(S * theta)
        np.testing.assert_allclose(rb.exp6(M), expm(M), atol=1e-12)
    # e^([S] (t1 + t2)) = e^([S] t1) e^([S] t2): one screw motion after another
    np.testing.assert_allclose(
        rb.exp6(rb.vec_to_se3(S * 5.0)),
        rb.exp6(rb.vec_to_se3(S * 2.0)) @ rb.exp6(rb.vec_to_se3(S * 3.0)),
        atol=1e-13,
    )


# ==========================================================================
# Batches, input types, bad input
# ==========================================================================


def test_batched_and_single_results_agree(rng):
    V = np.concatenate([rng.standard_normal((50, 6)), np.zeros((1, 6)), [[PI, 0, 0, 1, 2, 3]]])
    V[:10, :3] *= 1e-6
    S = rb.vec_to_se3(V)
    T = rb.exp6(S)
    atol = 4 * EPS * (1 + np.abs(V).max())
    np.testing.assert_allclose(T, np.array([rb.exp6(s) for s in S]), rtol=0, atol=atol)
    L = rb.log6(T)
    np.testing.assert_allclose(L, np.array([rb.log6(t) for t in T]), rtol=0, atol=atol)
    stacked = T.reshape(2, 26, 4, 4)
    assert rb.log6(stacked).shape == (2, 26, 4, 4)
    assert rb.adjoint(stacked).shape == (2, 26, 6, 6)
    np.testing.assert_array_equal(rb.log6(stacked).reshape(52, 4, 4), L)


def test_lists_tuples_and_integers_work_and_inputs_are_not_modified():
    T_list = [[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 3], [0, 0, 0, 1]]
    T_int = np.array(T_list)
    T_before = T_int.copy()
    for T in (T_list, tuple(map(tuple, T_list)), T_int):
        for out, shape in ((rb.log6(T), (4, 4)), (rb.adjoint(T), (6, 6))):
            assert out.dtype == np.float64 and out.shape == shape
    assert np.array_equal(T_int, T_before)
    V_int = np.array([1, 2, 3, 4, 5, 6])
    S = rb.vec_to_se3(V_int)
    S_before = S.copy()
    for out in (rb.exp6(S), rb.se3_to_vec(S), rb.exp6(S.astype(int).tolist())):
        assert out.dtype == np.float64
    assert np.array_equal(S, S_before) and np.array_equal(V_int, [1, 2, 3, 4, 5, 6])
    q, s_hat = np.array([3, 0, 0]), np.array([0, 0, 1])
    assert rb.screw_to_axis(q, s_hat, 2).dtype == np.float64
    assert np.array_equal(q, [3, 0, 0]) and np.array_equal(s_hat, [0, 0, 1])


def test_outputs_are_new_arrays():
    S = rb.vec_to_se3([0, 0, 0, 1, 2, 3])
    T = rb.exp6(S)
    for out in (T, rb.log6(T), rb.se3_to_vec(S), rb.adjoint(T)):
        out[...] = 7.0
    assert np.array_equal(S, rb.vec_to_se3([0, 0, 0, 1, 2, 3]))


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: rb.exp6(np.zeros(3)), r"Expected `S` to have shape \(\.\.\., 4, 4\), got \(3,\)\."),
        (lambda: rb.log6(np.eye(3)), r"Expected `T` to have shape \(\.\.\., 4, 4\), got \(3, 3\)\."),
        (lambda: rb.adjoint(np.zeros((2, 4))), r"`T` to have shape \(\.\.\., 4, 4\), got \(2, 4\)\."),
        (lambda: rb.vec_to_se3([1, 2, 3]), r"Expected `V` to have shape \(\.\.\., 6\), got \(3,\)\."),
        (lambda: rb.se3_to_vec(np.zeros((6,))), r"Expected `S` to have shape \(\.\.\., 4, 4\), got \(6,\)\."),
        (lambda: rb.exp6(np.eye(4)), r"in se\(3\), with bottom row \[0, 0, 0, 0\], got \[0.0, 0.0, 0.0, 1"),
        (lambda: rb.se3_to_vec(np.ones((4, 4)) - np.eye(4)), r"bottom row"),
        (lambda: rb.exp6(np.diag([1.0, 0, 0, 0])), r"skew-symmetric block S\[:3, :3\] = \[omega\]"),
        (lambda: rb.exp6(np.full((4, 4), np.nan)), r"`S` to be finite, got nan at index \(0, 0\)"),
        (lambda: rb.log6(2 * np.eye(4)), r"bottom row \[0, 0, 0, 1\]"),
        (lambda: rb.log6(np.diag([2.0, 1, 1, 1])), r"rotation matrix"),
        (lambda: rb.adjoint(np.diag([1.0, 1, -1, 1])), r"det R = -1"),
    ],
)
def test_bad_input_gets_a_clear_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_bad_item_in_a_batch_is_named_by_its_index():
    S = np.zeros((2, 3, 4, 4))
    S[1, 2, 0, 0] = 1.0
    with pytest.raises(ValueError, match=r"skew-symmetric .* at index \(1, 2\)"):
        rb.exp6(S)
    S = np.zeros((3, 4, 4))
    S[2, 3, 1] = 0.5
    with pytest.raises(ValueError, match=r"bottom row .* at index \(2,\)"):
        rb.se3_to_vec(S)
    with pytest.raises(TypeError, match="real numbers"):
        rb.vec_to_se3(["a"] * 6)


def test_conjugating_omega_by_R_rotates_omega(rng):
    """R [omega] R^T = [R omega] (Lynch & Park 3.2.2), with scipy's rotations and numpy's cross product as oracles."""
    from scipy.spatial.transform import Rotation

    for R, omega, x in zip(Rotation.random(20, random_state=7).as_matrix(), rng.normal(size=(20, 3)),
                           rng.normal(size=(20, 3))):
        conjugated = R @ rb.skew(omega) @ R.T
        np.testing.assert_allclose(conjugated @ x, np.cross(R @ omega, x), atol=1e-14)
        np.testing.assert_allclose(conjugated, -conjugated.T, atol=1e-15)
