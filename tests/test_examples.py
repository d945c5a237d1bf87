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
