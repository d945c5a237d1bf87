"""The lecture's formulas, written the way a careful student would (no reference library)."""

import math

import numpy as np


def skew(omega):
    w1, w2, w3 = np.asarray(omega, dtype=float)
    return np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])


def unskew(W):
    W = np.asarray(W, dtype=float)
    return np.array([W[2, 1], W[0, 2], W[1, 0]])


def rodrigues(omega_hat, theta):
    K = skew(omega_hat)
    return np.eye(3) + math.sin(theta) * K + (1 - math.cos(theta)) * K @ K


def exp3(W):
    w = unskew(W)
    theta = float(np.linalg.norm(w))
    if theta == 0.0:
        return np.eye(3)
    return rodrigues(w / theta, theta)


def axis_angle(R):
    R = np.asarray(R, dtype=float)
    s = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    c = 0.5 * (np.trace(R) - 1.0)
    sin_theta = float(np.linalg.norm(s))
    theta = math.atan2(sin_theta, c)
    if c > -0.5:
        if sin_theta == 0.0:
            return np.array([1.0, 0.0, 0.0]), 0.0
        return s / sin_theta, theta
    # near pi: the slide's three formulas, generalised: a column of (R + R^T)/2 - cos(theta) I
    B = 0.5 * (R + R.T) - c * np.eye(3)
    k = int(np.argmax(np.diag(B)))
    omega_hat = B[:, k] / np.linalg.norm(B[:, k])
    if omega_hat @ s < 0:
        omega_hat = -omega_hat
    return omega_hat, theta


def log3(R):
    omega_hat, theta = axis_angle(R)
    return skew(omega_hat * theta)


def rotation_angle(R):
    R = np.asarray(R, dtype=float)
    sin_theta = 0.5 * math.hypot(R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1])
    return math.atan2(sin_theta, 0.5 * (R[0, 0] + R[1, 1] + R[2, 2] - 1.0))


def rp_to_trans(R, p):
    T = np.eye(4)
    T[:3, :3] = np.asarray(R, dtype=float)
    T[:3, 3] = np.asarray(p, dtype=float)
    return T


def trans_to_rp(T):
    T = np.asarray(T, dtype=float)
    return T[:3, :3].copy(), T[:3, 3].copy()


def trans_inv(T):
    R, p = trans_to_rp(T)
    return rp_to_trans(R.T, -R.T @ p)


def to_homogeneous(x):
    return np.append(np.asarray(x, dtype=float), 1.0)


def from_homogeneous(xh):
    xh = np.asarray(xh, dtype=float)
    if xh[-1] == 0:
        raise ValueError("w = 0: a point at infinity")
    return xh[:-1] / xh[-1]


def transform_point(T, x):
    return from_homogeneous(np.asarray(T, dtype=float) @ to_homogeneous(x))


def displace_fixed(T_sb, T):
    return np.asarray(T, dtype=float) @ np.asarray(T_sb, dtype=float)


def displace_body(T_sb, T):
    return np.asarray(T_sb, dtype=float) @ np.asarray(T, dtype=float)


# the worked numbers of notebook 04
_T_sb = rp_to_trans([[0, 0, 1], [0, -1, 0], [1, 0, 0]], [0, -2, 0])
_T_sc = rp_to_trans([[-1, 0, 0], [0, 0, 1], [0, 1, 0]], [-1, 1, 0])
T_bc = trans_inv(_T_sb) @ _T_sc
T_cb = trans_inv(T_bc)
_T = rp_to_trans(np.eye(3), [0, 2, 0]) @ rp_to_trans(np.round(rodrigues([0, 0, 1], math.pi / 2), 12), [0, 0, 0])
T_sb_fixed = displace_fixed(_T_sb, _T)
T_sb_body = displace_body(_T_sb, _T)


# ------------------------------------------------------------------ notebooks 05 and 06 (Lynch & Park 3.2-3.3)


def vec_to_se3(V):
    V = np.asarray(V, dtype=float)
    S = np.zeros((4, 4))
    S[:3, :3] = skew(V[:3])
    S[:3, 3] = V[3:]
    return S


def se3_to_vec(S):
    S = np.asarray(S, dtype=float)
    return np.array([S[2, 1], S[0, 2], S[1, 0], S[0, 3], S[1, 3], S[2, 3]])


def adjoint(T):
    R, p = trans_to_rp(T)
    Ad = np.zeros((6, 6))
    Ad[:3, :3] = R
    Ad[3:, 3:] = R
    Ad[3:, :3] = skew(p) @ R
    return Ad


def twist_in_space(T_sb, V_b):
    return adjoint(T_sb) @ np.asarray(V_b, dtype=float)


def screw_to_axis(q, s_hat, h):
    q, s_hat, h = np.asarray(q, dtype=float), np.asarray(s_hat, dtype=float), float(h)
    if h == math.inf:
        return np.concatenate([np.zeros(3), s_hat])
    return np.concatenate([s_hat, -np.cross(s_hat, q) + h * s_hat])


def exp6(S):
    S = np.asarray(S, dtype=float)
    W, u = S[:3, :3], S[:3, 3]
    theta = float(np.linalg.norm(unskew(W)))
    if theta == 0.0:  # omega = 0: a pure translation by v theta
        return rp_to_trans(np.eye(3), u)
    K, v = W / theta, u / theta
    G = np.eye(3) * theta + (1 - math.cos(theta)) * K + (theta - math.sin(theta)) * K @ K
    return rp_to_trans(rodrigues(unskew(K), theta), G @ v)


def log6(T):
    R, p = trans_to_rp(T)
    W = log3(R)
    theta = float(np.linalg.norm(unskew(W)))
    S = np.zeros((4, 4))
    S[:3, 3] = p
    if theta == 0.0:  # R = I: a pure translation
        return S
    K = W / theta
    if theta < 1e-2:  # 1/theta - cot(theta/2)/2 by its series: no cancellation
        c = theta / 12 + theta**3 / 720 + theta**5 / 30240
    else:
        c = 1 / theta - 0.5 / math.tan(theta / 2)
    v = (np.eye(3) / theta - K / 2 + c * K @ K) @ p
    S[:3, :3] = W
    S[:3, 3] = v * theta
    return S


# the worked values of notebook 06
S_theta_b = se3_to_vec(log6(trans_inv(_T_sb) @ _T_sc))
S_theta_s = se3_to_vec(log6(_T_sc @ trans_inv(_T_sb)))
T_half = _T_sb @ exp6(vec_to_se3(S_theta_b / 2))
_X_WO = rp_to_trans(rodrigues([0, 0, 1], math.pi / 3) @ rodrigues([1, 0, 0], math.pi / 6), [0.5, 0.25, 0.1])
X_OG = rp_to_trans(np.column_stack([[1, 0, 0], [0, 0, -1], np.cross([1, 0, 0], [0, 0, -1])]), [0, 0, 0.12])
X_WG = _X_WO @ X_OG
