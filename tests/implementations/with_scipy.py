"""Rotations through scipy.spatial.transform.Rotation; no reference library."""

import numpy as np
from scipy.spatial.transform import Rotation


def skew(omega):
    """[omega] as the matrix of the cross product: column k is omega x e_k."""
    return np.cross(np.asarray(omega, dtype=float), np.eye(3)).T


def unskew(W):
    W = np.asarray(W, dtype=float)
    return 0.5 * np.array([W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1]])


def rodrigues(omega_hat, theta):
    return Rotation.from_rotvec(np.asarray(omega_hat, dtype=float) * float(theta)).as_matrix()


def exp3(W):
    return Rotation.from_rotvec(unskew(W)).as_matrix()


def axis_angle(R):
    r = Rotation.from_matrix(np.asarray(R, dtype=float)).as_rotvec()
    theta = float(np.linalg.norm(r))
    if theta == 0.0:
        return np.array([1.0, 0.0, 0.0]), 0.0
    return r / theta, theta


def log3(R):
    return skew(Rotation.from_matrix(np.asarray(R, dtype=float)).as_rotvec())


def rotation_angle(R):
    return Rotation.from_matrix(np.asarray(R, dtype=float)).magnitude()


def rp_to_trans(R, p):
    T = np.identity(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


def trans_to_rp(T):
    T = np.asarray(T, dtype=float)
    return np.array(T[:3, :3]), np.array(T[:3, 3])


def trans_inv(T):
    R, p = trans_to_rp(T)
    out = np.identity(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T.dot(p)
    return out


def to_homogeneous(x):
    return np.hstack([np.asarray(x, dtype=float), 1.0])


def from_homogeneous(xh):
    *x, w = np.asarray(xh, dtype=float)
    if w == 0.0:
        raise ValueError("w is zero")
    return np.array(x) / w


def transform_point(T, x):
    return (np.asarray(T, dtype=float) @ to_homogeneous(x))[:3]


def displace_fixed(T_sb, T):
    return np.asarray(T, dtype=float).dot(np.asarray(T_sb, dtype=float))


def displace_body(T_sb, T):
    return np.asarray(T_sb, dtype=float).dot(np.asarray(T, dtype=float))


_T_sb = rp_to_trans(np.array([[0, 0, 1], [0, -1, 0], [1, 0, 0]]), [0, -2, 0])
_T_sc = rp_to_trans(np.array([[-1, 0, 0], [0, 0, 1], [0, 1, 0]]), [-1, 1, 0])
T_bc = trans_inv(_T_sb) @ _T_sc
T_cb = trans_inv(T_bc)
_T = rp_to_trans(np.round(rodrigues([0, 0, 1], np.pi / 2), 12), [0, 2, 0])
T_sb_fixed = displace_fixed(_T_sb, _T)
T_sb_body = displace_body(_T_sb, _T)


# ------------------------------------------------------------------ notebooks 05 and 06: scipy.linalg.expm / logm

from scipy.linalg import expm, logm  # noqa: E402


def vec_to_se3(V):
    V = np.asarray(V, dtype=float)
    return np.block([[skew(V[:3]), V[3:].reshape(3, 1)], [np.zeros((1, 4))]])


def se3_to_vec(S):
    S = np.asarray(S, dtype=float)
    return np.concatenate([unskew(S[:3, :3]), S[:3, 3]])


def adjoint(T):
    R, p = trans_to_rp(T)
    return np.block([[R, np.zeros((3, 3))], [skew(p) @ R, R]])


def twist_in_space(T_sb, V_b):
    return adjoint(T_sb).dot(np.asarray(V_b, dtype=float))


def screw_to_axis(q, s_hat, h):
    s_hat = np.asarray(s_hat, dtype=float)
    if h == np.inf:
        return np.hstack([np.zeros(3), s_hat])
    return np.hstack([s_hat, -np.cross(s_hat, np.asarray(q, dtype=float)) + h * s_hat])


def exp6(S):
    T = expm(np.asarray(S, dtype=float))
    T[3] = [0.0, 0.0, 0.0, 1.0]  # expm's bottom row is [0, 0, 0, 1] up to rounding
    return T


def log6(T):
    """omega theta from scipy's Rotation (logm is not unique at theta = pi, and slow); v theta from G(theta) v = p."""
    T = np.asarray(T, dtype=float)
    w = Rotation.from_matrix(T[:3, :3]).as_rotvec()
    theta = float(np.linalg.norm(w))
    if theta == 0.0:
        return vec_to_se3(np.concatenate([np.zeros(3), T[:3, 3]]))
    K = skew(w / theta)
    G = np.eye(3) * theta + 2 * np.sin(theta / 2) ** 2 * K + (theta - np.sin(theta)) * K @ K
    return vec_to_se3(np.concatenate([w, np.linalg.solve(G, T[:3, 3]) * theta]))


S_theta_b = se3_to_vec(log6(trans_inv(_T_sb) @ _T_sc))
S_theta_s = se3_to_vec(log6(_T_sc @ trans_inv(_T_sb)))
T_half = np.real(expm(logm(_T_sc @ trans_inv(_T_sb)) / 2)) @ _T_sb
_X_WO = rp_to_trans(Rotation.from_euler("ZX", [60, 30], degrees=True).as_matrix(), [0.5, 0.25, 0.1])
X_OG = rp_to_trans(Rotation.from_matrix([[1, 0, 0], [0, 0, 1], [0, -1, 0]]).as_matrix(), [0, 0, 0.12])
X_WG = _X_WO @ X_OG
