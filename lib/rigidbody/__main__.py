"""``python -m rigidbody``: the lecture's worked examples, computed by the reference library."""

from __future__ import annotations

import numpy as np

from . import Rot, Trans, axis_angle, displace_body, displace_fixed, exp3, log3, rp_to_trans, skew, trans_inv
from .examples import SLIDE


def _show(name: str, value) -> None:
    value = np.asarray(value, dtype=float)
    value = np.where(np.abs(value) < 1e-12, 0.0, value)  # print 0, not -0 or 6e-17
    text = np.array2string(value, precision=4, suppress_small=True, separator=", ")
    lines = text.splitlines()
    print(f"  {name} = {lines[0]}")
    for line in lines[1:]:
        print(" " * (len(name) + 5) + line)


def main() -> None:
    """Print each worked example of the slides with what the library computes for it."""
    print('Slide "Rigid-Body in 3D": p and the body axes of R_b')
    _show("p", SLIDE.p)
    _show("R_b", SLIDE.R_b)
    omega_hat, theta = axis_angle(SLIDE.R_b)
    print(f"  R_b turns by theta = {np.degrees(theta):.1f} deg about omega_hat = {omega_hat + 0.0}")
    _show("log3(R_b)", log3(SLIDE.R_b))

    print("\nRodrigues' formula: Rot(z, 90 deg) = exp3([z] pi/2)")
    _show("exp3", exp3(skew([0, 0, np.pi / 2])))

    print("\ntr R = -1: Rot(x, pi) has r33 = -1, the first formula would divide by zero")
    R = exp3(skew([np.pi, 0, 0]))
    _show("Rot(x, pi)", R)
    omega_hat, theta = axis_angle(R)
    print(f"  axis_angle -> omega_hat = {omega_hat + 0.0}, theta = {theta:.6f} (pi = {np.pi:.6f})")

    print('\nSlide "Representing a Configuration": T_bc = T_sb^-1 T_sc')
    T_sb = rp_to_trans(SLIDE.R_sb, SLIDE.p_sb)
    T_sc = rp_to_trans(SLIDE.R_sc, SLIDE.p_sc)
    T_bc = trans_inv(T_sb) @ T_sc
    _show("T_bc", T_bc)
    same = np.allclose(T_bc, rp_to_trans(SLIDE.R_bc, SLIDE.p_bc))
    print(f"  equals the slide's (R_bc, p_bc): {same}")

    print('\nSlide "Displacing a Vector or a Frame": omega_hat = z, theta = 90 deg, p = (0, 2, 0)')
    T = Trans(SLIDE.displacement_p) @ Rot(SLIDE.displacement_omega_hat, SLIDE.displacement_theta)
    _show("T = Trans(p) Rot(z, 90 deg)", T)
    _show("fixed frame: T_sb' = T T_sb", displace_fixed(T_sb, T))
    _show("body frame:  T_sb'' = T_sb T", displace_body(T_sb, T))


if __name__ == "__main__":
    main()
