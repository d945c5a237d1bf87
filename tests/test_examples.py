"""The lecture's worked examples, computed by the reference library and checked against the slides."""

from __future__ import annotations

import math

import numpy as np

import rigidbody as rb
from rigidbody.examples import SLIDE


def test_R_b_is_a_rotation_by_90_degrees_about_z():
    assert rb.is_rotation(SLIDE.R_b)
    omega_hat, theta = rb.axis_angle(SLIDE.R_b)
    assert np.array_equal(omega_hat, [0, 0, 1]) and math.isclose(theta, math.pi / 2)
    # the columns are the body axes written in {s}
    assert np.array_equal(SLIDE.R_b[:, 0], [0, 1, 0])


def test_T_bc_from_the_configuration_slide():
    T_sb = rb.rp_to_trans(SLIDE.R_sb, SLIDE.p_sb)
    T_sc = rb.rp_to_trans(SLIDE.R_sc, SLIDE.p_sc)
    T_bc = rb.trans_inv(T_sb) @ T_sc
    assert np.array_equal(T_bc, rb.rp_to_trans(SLIDE.R_bc, SLIDE.p_bc))
    # T_de = T_ed^-1
    assert np.array_equal(rb.trans_inv(T_bc), rb.trans_inv(T_sc) @ T_sb)


def test_changing_the_reference_frame_cancels_subscripts():
    T_sa = rb.rp_to_trans(SLIDE.R_sa, SLIDE.p_sa)
    T_sb = rb.rp_to_trans(SLIDE.R_sb, SLIDE.p_sb)
    T_ab = rb.trans_inv(T_sa) @ T_sb
    T_bc = rb.rp_to_trans(SLIDE.R_bc, SLIDE.p_bc)
    T_sc = rb.rp_to_trans(SLIDE.R_sc, SLIDE.p_sc)
    assert np.array_equal(T_sa @ T_ab @ T_bc, T_sc)
    v_b = np.array([1.0, 2.0, 3.0])
    v_a = rb.transform_point(T_ab, v_b)
    np.testing.assert_allclose(rb.transform_point(T_sa, v_a), SLIDE.p_sb + SLIDE.R_sb @ v_b)


def test_displacing_in_the_fixed_and_the_body_frame():
    T_sb = rb.rp_to_trans(SLIDE.R_sb, SLIDE.p_sb)
    T = rb.Trans(SLIDE.displacement_p) @ rb.Rot(SLIDE.displacement_omega_hat, SLIDE.displacement_theta)
    np.testing.assert_allclose(rb.displace_fixed(T_sb, T), SLIDE.T_sb_fixed, atol=1e-15)
    np.testing.assert_allclose(rb.displace_body(T_sb, T), SLIDE.T_sb_body, atol=1e-15)


def test_the_slide_numbers_are_read_only():
    assert not SLIDE.R_b.flags.writeable


def test_python_m_rigidbody_prints_the_examples(capsys):
    from rigidbody.__main__ import main

    main()
    out = capsys.readouterr().out
    assert "equals the slide's (R_bc, p_bc): True" in out
    assert "theta = 90.0 deg" in out


# ------------------------------------------------------------------ the second assignment's worked numbers

def _twist_of(matrix) -> np.ndarray:
    """(omega, v) of a 4x4 [V] in se(3), read off by hand (no reference function)."""
    return np.array([matrix[2, 1], matrix[0, 2], matrix[1, 0], *matrix[:3, 3]])


def test_the_screw_from_b_to_c_against_scipys_logm_and_expm():
    from scipy.linalg import expm, logm

    from autograder.cases import SPECS

    T_sb, T_sc = rb.rp_to_trans(SLIDE.R_sb, SLIDE.p_sb), rb.rp_to_trans(SLIDE.R_sc, SLIDE.p_sc)
    values = {g.name: g.make(np.random.default_rng(0))[0].expected for g in SPECS["screw_bc"].groups}
    body, space = logm(np.linalg.inv(T_sb) @ T_sc).real, logm(T_sc @ np.linalg.inv(T_sb)).real
    np.testing.assert_allclose(values["S_theta_b"], _twist_of(body), atol=1e-12)
    np.testing.assert_allclose(values["S_theta_s"], _twist_of(space), atol=1e-12)
    np.testing.assert_allclose(T_sb @ expm(body), T_sc, atol=1e-12)  # the body screw acts on the right
    np.testing.assert_allclose(expm(space) @ T_sb, T_sc, atol=1e-12)  # the fixed one on the left
    np.testing.assert_allclose(values["T_half"], T_sb @ expm(body / 2), atol=1e-12)
    np.testing.assert_allclose(values["T_half"] @ expm(body / 2), T_sc, atol=1e-12)  # halfway, twice, is all


def test_the_grasp_pose_meets_its_alignment_constraints():
    from autograder.cases import SPECS
    from autograder.cases.screws import P_WO, R_WO

    values = {g.name: g.make(np.random.default_rng(0))[0].expected for g in SPECS["grasp_pose"].groups}
    X_OG, X_WG = values["X_OG"], values["X_WG"]
    x_G, y_G, z_G = X_OG[:3, :3].T
    np.testing.assert_array_equal(x_G, [1, 0, 0])  # the fingers close along x_O
    np.testing.assert_array_equal(y_G, [0, 0, -1])  # the approach is down, -z_O
    np.testing.assert_array_equal(z_G, np.cross(x_G, y_G))  # right-handed
    np.testing.assert_array_equal(X_OG[:3, 3], [0, 0, 0.12])
    X_WO = np.eye(4)
    X_WO[:3, :3], X_WO[:3, 3] = R_WO, P_WO
    np.testing.assert_allclose(X_WG, X_WO @ X_OG, atol=1e-15)
    gripper_in_world = X_WG @ [0, 0, 0, 1]
    np.testing.assert_allclose(gripper_in_world[:3], P_WO + 0.12 * R_WO[:, 2], atol=1e-15)
