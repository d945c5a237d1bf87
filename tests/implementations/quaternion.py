"""Rotations through unit quaternions (Shepperd's method for the logarithm); no reference library."""

import math

import numpy as np


def skew(omega):
    x, y, z = (float(v) for v in np.asarray(omega).reshape(3))
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def unskew(W):
    W = np.array(W, dtype=float)
    return np.array([W[2][1], W[0][2], W[1][0]])


def _quat_to_matrix(q):
    w, x, y, z = q
    return np.array([
        [w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z],
    ])


def rodrigues(omega_hat, theta):
    a = np.asarray(omega_hat, dtype=float)
    half = 0.5 * float(theta)
    return _quat_to_matrix((math.cos(half), *(math.sin(half) * a)))


def exp3(W):
    w = unskew(W)
    theta = math.sqrt(float(w @ w))
    k = 0.5 if theta == 0 else math.sin(theta / 2) / theta
    return _quat_to_matrix((math.cos(theta / 2), *(k * w)))


def _matrix_to_quat(R):
    """Shepperd: start from the largest of 1 + tr R, 1 + 2 r_ii - tr R."""
    t = np.trace(R)
    candidates = [t, R[0, 0], R[1, 1], R[2, 2]]
    i = int(np.argmax(candidates))
    if i == 0:
        w = 0.5 * math.sqrt(1 + t)
        q = (w, (R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w), (R[1, 0] - R[0, 1]) / (4 * w))
    else:
        a = i - 1
        b, c = (a + 1) % 3, (a + 2) % 3
        v = 0.5 * math.sqrt(1 + 2 * R[a, a] - t)
        q = [0.0] * 4
        q[1 + a] = v
        q[0] = (R[c, b] - R[b, c]) / (4 * v)
        q[1 + b] = (R[b, a] + R[a, b]) / (4 * v)
        q[1 + c] = (R[c, a] + R[a, c]) / (4 * v)
    q = np.array(q)
    q /= np.linalg.norm(q)
    return q if q[0] >= 0 else -q


def axis_angle(R):
    q = _matrix_to_quat(np.asarray(R, dtype=float))
    v = q[1:]
    s = float(np.linalg.norm(v))
    theta = 2 * math.atan2(s, q[0])
    if s == 0:
        return np.array([0.0, 0.0, 1.0]), 0.0
    return v / s, theta


def log3(R):
    omega_hat, theta = axis_angle(R)
    return skew(omega_hat * theta)


def rotation_angle(R):
    return axis_angle(R)[1]


def rp_to_trans(R, p):
    return np.block([[np.asarray(R, dtype=float), np.asarray(p, dtype=float).reshape(3, 1)],
                     [np.zeros((1, 3)), np.ones((1, 1))]])


def trans_to_rp(T):
    T = np.array(T, dtype=float)
    return T[0:3, 0:3], T[0:3, 3]


def trans_inv(T):
    R, p = trans_to_rp(T)
    return rp_to_trans(R.T, -(R.T @ p))


def to_homogeneous(x):
    x = np.asarray(x, dtype=float)
    return np.concatenate([x, [1.0]])


def from_homogeneous(xh):
    xh = np.array(xh, dtype=float)
    w = xh[-1]
    if w == 0:
        raise ValueError("cannot convert a point at infinity")
    return xh[:-1] / w


def transform_point(T, x):
    R, p = trans_to_rp(T)
    return R @ np.asarray(x, dtype=float) + p


def displace_fixed(T_sb, T):
    return np.matmul(T, T_sb).astype(float)


def displace_body(T_sb, T):
    return np.matmul(T_sb, T).astype(float)


_T_sb = rp_to_trans([[0, 0, 1], [0, -1, 0], [1, 0, 0]], [0, -2, 0])
_T_sc = rp_to_trans([[-1, 0, 0], [0, 0, 1], [0, 1, 0]], [-1, 1, 0])
T_bc = trans_inv(_T_sb) @ _T_sc
T_cb = trans_inv(T_bc)
_T = np.array([[0.0, -1, 0, 0], [1, 0, 0, 2], [0, 0, 1, 0], [0, 0, 0, 1]])
T_sb_fixed = displace_fixed(_T_sb, _T)
T_sb_body = displace_body(_T_sb, _T)


# ------------------------------------------------------------------ notebooks 05 and 06, by other routes


def vec_to_se3(V):
    omega, v = np.asarray(V, dtype=float)[:3], np.asarray(V, dtype=float)[3:]
    return np.vstack([np.column_stack([skew(omega), v]), np.zeros((1, 4))])


def se3_to_vec(S):
    S = np.array(S, dtype=float)
    return np.concatenate([unskew(S[:3, :3]), S[:3, 3]])


def adjoint(T):
    """Column k of Ad_T is the twist of T [e_k] T^-1 (Lynch & Park: [Ad_T V] = T [V] T^-1)."""
    T = np.asarray(T, dtype=float)
    T_inv = trans_inv(T)
    return np.column_stack([se3_to_vec(T @ vec_to_se3(e) @ T_inv) for e in np.eye(6)])


def twist_in_space(T_sb, V_b):
    T_sb = np.asarray(T_sb, dtype=float)
    return se3_to_vec(T_sb @ vec_to_se3(V_b) @ trans_inv(T_sb))


def screw_to_axis(q, s_hat, h):
    s_hat = np.asarray(s_hat, dtype=float)
    if np.isinf(h):
        return np.concatenate([[0.0, 0.0, 0.0], s_hat])
    return np.concatenate([s_hat, np.cross(np.asarray(q, dtype=float), s_hat) + float(h) * s_hat])


def exp6(S):
    """p = (I - R)(omega_hat x v) + omega_hat omega_hat^T v theta: G(theta) v in closed form (Lynch & Park 3.3.3)."""
    S = np.asarray(S, dtype=float)
    w, u = unskew(S[:3, :3]), S[:3, 3]
    theta = math.sqrt(float(w @ w))
    if theta == 0:
        return rp_to_trans(np.eye(3), u)
    omega_hat, v = w / theta, u / theta
    R = exp3(S[:3, :3])
    return rp_to_trans(R, (np.eye(3) - R) @ np.cross(omega_hat, v) + omega_hat * (omega_hat @ v) * theta)


def log6(T):
    """v from G(theta) v = p, solved by numpy (G(theta) is invertible for 0 < theta < 2 pi)."""
    R, p = trans_to_rp(T)
    w = unskew(log3(R))
    theta = math.sqrt(float(w @ w))
    if theta == 0:
        return vec_to_se3(np.concatenate([[0.0, 0.0, 0.0], p]))
    K = skew(w / theta)
    # 1 - cos(theta) as 2 sin^2(theta/2): by subtraction it is 0 below theta = 1e-8, and the solve would lose
    # the first-order term -[omega_hat] theta / 2 of v theta
    G = np.eye(3) * theta + 2 * math.sin(theta / 2) ** 2 * K + (theta - math.sin(theta)) * K @ K
    return vec_to_se3(np.concatenate([w, np.linalg.solve(G, p) * theta]))


S_theta_b = se3_to_vec(log6(trans_inv(_T_sb) @ _T_sc))
S_theta_s = adjoint(_T_sb) @ S_theta_b
T_half = exp6(vec_to_se3(S_theta_s / 2)) @ _T_sb
_X_WO = rp_to_trans(exp3(skew([0, 0, math.pi / 3])) @ exp3(skew([math.pi / 6, 0, 0])), [0.5, 0.25, 0.1])
X_OG = np.array([[1.0, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0.12], [0, 0, 0, 1]])
X_WG = _X_WO @ X_OG
