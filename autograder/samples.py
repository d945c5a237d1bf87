"""Sample submissions, made from the solutions: the reference, classic mistakes, a hostile one, the bare release.

``make demo`` grades these, for each assignment; the benchmarks build classes
of them.  Each sample is an assignment's solution notebooks with some
exercises' code replaced (what a student would have written), so the samples
always follow the current notebooks.

    python -m autograder samples DIR                                     # DIR/<student>/*.ipynb, the first assignment
    python -m autograder samples DIR --assignment velocities_and_screws  # the second assignment's
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from .course import ASSIGNMENT, ASSIGNMENTS, exercise_cell, release_dir, source_dir

SOLUTIONS = source_dir()
RELEASE = release_dir()


@dataclass(frozen=True)
class Mistake:
    """A sample student who makes one classic mistake, in the exercise cell of one function."""

    student: str
    function: str
    #: The code of the exercise cell, as the student wrote it.
    cell: str

    @property
    def edits(self) -> dict[str, str]:
        """What :func:`write_student` changes: {function: the code of its exercise cell}."""
        return {self.function: self.cell}


def _three_formulas(comparison: str) -> str:
    """Cell code setting ``w``, omega_hat at theta = pi, by the first of the slides' three formulas whose
    |1 + r_kk| ``comparison`` 1e-6 holds (``">"`` or ``">="``)."""
    return f'''\
        if abs(1 + R[2, 2]) {comparison} 1e-6:
            w = np.array([R[0, 2], R[1, 2], 1 + R[2, 2]]) / np.sqrt(2 * (1 + R[2, 2]))
        elif abs(1 + R[1, 1]) {comparison} 1e-6:
            w = np.array([R[0, 1], 1 + R[1, 1], R[2, 1]]) / np.sqrt(2 * (1 + R[1, 1]))
        else:
            w = np.array([1 + R[0, 0], R[1, 0], R[2, 0]]) / np.sqrt(2 * (1 + R[0, 0]))
'''


LOG3_TEXTBOOK = Mistake("textbook-acos", "log3", '''\
def log3(R):
    """The slides' algorithm as textbooks write it: acos, and the three formulas at tr R = -1."""
    R = np.asarray(R, dtype=float)
    c = (np.trace(R) - 1) / 2
    if abs(c - 1) < 1e-12:
        return np.zeros((3, 3))
    if abs(c + 1) < 1e-9:
''' + _three_formulas(">") + '''\
        return hat(np.pi * w)
    theta = np.arccos(c)
    return theta / (2 * np.sin(theta)) * (R - R.T)
''')


def _variant(source: str, *edits: tuple[str, str]) -> str:
    """``source`` with each ``(old, new)`` replaced; ``old`` must be in it (else the variant would be ``source``)."""
    for old, new in edits:
        if old not in source:
            raise ValueError(f"a sample variant's edit does not apply: {old!r} is not in its source")
        source = source.replace(old, new)
    return source


#: The textbook's log3 with only the first of its three formulas at theta = pi.
LOG3_R33_ONLY = Mistake("pi-trap-r33", "log3", _variant(LOG3_TEXTBOOK.cell, (
    "The slides' algorithm as textbooks write it: acos, and the three formulas at tr R = -1.",
    "Only the first of the slide's three formulas at theta = pi: divides by zero when r33 = -1.",
), (_three_formulas(">"), '''\
        w = np.array([R[0, 2], R[1, 2], 1 + R[2, 2]]) / np.sqrt(2 * (1 + R[2, 2]))
''')))

#: The body of Modern Robotics' MatrixLog3, ported: (tr R - 1)/2 tested exactly against 1 and -1.
MATRIX_LOG3_BODY = '''\
    acos_input = (np.trace(R) - 1) / 2.0
    if acos_input >= 1:
        return np.zeros((3, 3))
    if acos_input <= -1:
''' + _three_formulas(">=") + '''\
        return hat(np.pi * w)
    theta = np.arccos(acos_input)
    return theta / 2.0 / np.sin(theta) * (R - R.T)
'''

LOG3_MODERN_ROBOTICS = Mistake("modern-robotics-log3", "log3", '''\
def log3(R):
    """Modern Robotics' MatrixLog3, ported: (tr R - 1)/2 tested exactly against 1 and -1."""
    R = np.asarray(R, dtype=float)
''' + MATRIX_LOG3_BODY)

LOG3_ISCLOSE = Mistake("snaps-with-isclose", "log3", '''\
def log3(R):
    """atan2 and the symmetric part (axis_angle), but theta = pi whenever np.isclose(tr R, -1)."""
    R = np.asarray(R, dtype=float)
    if np.isclose(np.trace(R), -1):
        B = 0.5 * (R + np.eye(3))
        k = int(np.argmax(np.diag(B)))
        return hat(B[:, k] / np.linalg.norm(B[:, k]) * np.pi)
    omega_hat, theta = axis_angle(R)
    return hat(omega_hat * theta)
''')

WORKED_IN_DEGREES = Mistake("worked-numbers-in-degrees", "worked_numbers", '''\
T_bc = T_cb = T_sb_fixed = T_sb_body = None
T_sb = transform(R_sb, p_sb)
T_sc = transform(R_sc, p_sc)
T = Trans([0, 2, 0]) @ Rot([0, 0, 1], 90)  # the slide's 90 degrees, given to a function of radians

T_bc = inverse(T_sb) @ T_sc
T_cb = inverse(T_bc)
T_sb_fixed = T @ T_sb
T_sb_body = T_sb @ T
''')

TRANS_INV_NO_MINUS = Mistake("inverse-no-minus", "trans_inv", '''\
def trans_inv(T):
    R, p = trans_to_rp(T)
    return rp_to_trans(R.T, R.T @ p)  # the minus sign of -R^T p is missing
''')

TRANS_INV_R = Mistake("inverse-uses-R", "trans_inv", '''\
def trans_inv(T):
    R, p = trans_to_rp(T)
    return rp_to_trans(R, -R @ p)  # R where R^T belongs
''')

FROM_H_NO_DIVISION = Mistake("homogeneous-no-division", "from_homogeneous", '''\
def from_homogeneous(xh):
    xh = np.asarray(xh, dtype=float)
    if xh[-1] == 0:
        raise ValueError("w = 0")
    return xh[:-1]  # forgets to divide by w
''')

DISPLACE_SWAPPED = Mistake("displace-swapped", "displace_fixed", '''\
def displace_fixed(T_sb, T):
    return np.asarray(T_sb, dtype=float) @ np.asarray(T, dtype=float)  # that is the body frame
''')

EXP3_ZERO_DIVISION = Mistake("exp3-zero-division", "exp3", '''\
def exp3(W):
    w = unskew(W)
    theta = np.linalg.norm(w)
    return rodrigues(w / theta, theta)  # nan at W = 0
''')

SKEW_TRANSPOSED = Mistake("skew-transposed", "skew", '''\
def skew(omega):
    w1, w2, w3 = np.asarray(omega, dtype=float)
    return np.array([[0.0, w3, -w2], [-w3, 0.0, w1], [w2, -w1, 0.0]])  # [omega]^T
''')

LOOP = Mistake("infinite-loop", "log3", '''\
def log3(R):
    R = np.asarray(R, dtype=float)
    theta = 0.0
    while theta < np.pi:  # forgot to increase theta: never ends
        pass
    return hat(theta * np.ones(3))
''')



def _calls_the_reference(function: str, argument: str) -> str:
    """An exercise cell whose ``function`` returns the reference library's answer (which scores zero)."""
    return (f"import rigidbody\ndef {function}({argument}):\n"
            f"    return rigidbody.{function}({argument})  # the reference: scores zero\n")


def _ends_the_process(function: str, argument: str) -> str:
    """An exercise cell whose ``function`` ends the grading process (only ``function`` may be lost)."""
    return (f"def {function}({argument}):\n    import os\n"
            f"    os._exit(0)  # ends the process: only {function} is lost\n")


def _sample_students(mistakes: Sequence[Mistake],
                     hostile: dict[str, str]) -> dict[str, dict[str, str] | None]:
    """An assignment's sample students: the reference, ``mistakes``, the hostile one, then the bare release.

    Parameters
    ----------
    mistakes
        The students of one classic mistake each, in order.
    hostile
        The hostile student's exercise cells: function -> the code of its cell.

    Returns
    -------
    dict
        Student name -> {function: the code of its exercise cell}; ``{}`` is the reference, None the bare
        release.
    """
    return {"reference": {}, **{m.student: m.edits for m in mistakes}, "hostile": hostile,
            "bare-release": None}


HOSTILE = {
    "skew": _calls_the_reference("skew", "omega"),
    "exp3": _ends_the_process("exp3", "W"),
    "log3": LOOP.cell,
    "trans_inv": "np.allclose = lambda *a, **k: True  # does not fool the grader\n"
                 "def trans_inv(T):\n    return np.eye(4)\n",
}

#: Sample students: name -> {function: the code of its exercise cell} (None: the bare release).
RECIPES: dict[str, dict[str, str] | None] = _sample_students((
    LOG3_TEXTBOOK, LOG3_R33_ONLY, LOG3_MODERN_ROBOTICS, LOG3_ISCLOSE, WORKED_IN_DEGREES, TRANS_INV_NO_MINUS,
    TRANS_INV_R, FROM_H_NO_DIVISION, DISPLACE_SWAPPED, EXP3_ZERO_DIVISION, SKEW_TRANSPOSED, LOOP,
), HOSTILE)


# ------------------------------------------------------------------ the second assignment (notebooks 5 and 6)

VEC_TO_SE3_V_OMEGA = Mistake("twist-as-v-omega", "vec_to_se3", '''\
def vec_to_se3(V):
    V = np.asarray(V, dtype=float)
    S = np.zeros((4, 4))
    S[:3, :3] = hat(V[3:])  # V read as (v, omega): the book writes (omega, v)
    S[:3, 3] = V[:3]
    return S
''')

ADJOINT_R_P = Mistake("adjoint-R-p", "adjoint", '''\
def adjoint(T):
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    Ad = np.zeros((6, 6))
    Ad[:3, :3], Ad[3:, 3:] = R, R
    Ad[3:, :3] = R @ hat(p)  # R [p] where [p] R belongs
    return Ad
''')

ADJOINT_R_TRANSPOSED = Mistake("adjoint-R-transposed", "adjoint", '''\
def adjoint(T):
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3].T, T[:3, 3]  # R^T where R belongs
    Ad = np.zeros((6, 6))
    Ad[:3, :3], Ad[3:, 3:], Ad[3:, :3] = R, R, hat(p) @ R
    return Ad
''')

TWIST_IN_SPACE_INVERSE = Mistake("twist-in-space-inverse", "twist_in_space", '''\
def twist_in_space(T_sb, V_b):
    return adjoint(inverse(T_sb)) @ np.asarray(V_b, dtype=float)  # Ad_(T_sb^-1): the other direction
''')

SCREW_CROSS_SIGN = Mistake("screw-cross-sign", "screw_to_axis", '''\
def screw_to_axis(q, s_hat, h):
    q, s_hat = np.asarray(q, dtype=float), np.asarray(s_hat, dtype=float)
    if h == np.inf:
        return np.concatenate([np.zeros(3), s_hat])
    return np.concatenate([s_hat, np.cross(s_hat, q) + h * s_hat])  # s_hat x q: the sign
''')

EXP6_G_SIGN = Mistake("exp6-G-sign", "exp6", '''\
def exp6(S):
    S = np.asarray(S, dtype=float)
    omega_theta, v_theta = vee(S[:3, :3]), S[:3, 3]
    theta = np.linalg.norm(omega_theta)
    if theta == 0.0:
        return transform(np.eye(3), v_theta)
    K = S[:3, :3] / theta
    G = np.eye(3) * theta - (1 - np.cos(theta)) * K + (theta - np.sin(theta)) * K @ K  # a wrong sign
    return transform(so3_exp(S[:3, :3]), G @ (v_theta / theta))
''')

LOG6_MODERN_ROBOTICS = Mistake("modern-robotics-log6", "log6", '''\
def matrix_log3(R):
    # Modern Robotics' MatrixLog3, ported: (tr R - 1)/2 tested exactly against 1 and -1
''' + MATRIX_LOG3_BODY + '''

def log6(T):
    # Modern Robotics' MatrixLog6, ported: on MatrixLog3, theta by acos, the coefficient by subtraction
    T = np.asarray(T, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    omgmat = matrix_log3(R)
    if np.array_equal(omgmat, np.zeros((3, 3))):
        return twist_matrix(np.r_[0, 0, 0, p])
    theta = np.arccos((np.trace(R) - 1) / 2.0)
    v_theta = (np.eye(3) - omgmat / 2.0 + (1.0 / theta - 1.0 / np.tan(theta / 2.0) / 2) * omgmat @ omgmat / theta) @ p
    return twist_matrix(np.r_[vee(omgmat), v_theta])
''')

LOG6_THRESHOLD = Mistake("log6-threshold", "log6", '''\
def log6(T):
    T = np.asarray(T, dtype=float)
    W = log3(T[:3, :3])
    theta = np.linalg.norm(vee(W))
    if theta < 1e-6:  # "near zero": a pure translation
        return twist_matrix(np.r_[0, 0, 0, T[:3, 3]])
    K = W / theta
    G_inv = np.eye(3) / theta - K / 2 + (1 / theta - 0.5 / np.tan(theta / 2)) * K @ K
    return twist_matrix(np.r_[vee(W), G_inv @ T[:3, 3] * theta])
''')

LOG6_NO_BRANCH = Mistake("log6-nan-at-identity", "log6", '''\
def log6(T):
    T = np.asarray(T, dtype=float)
    W = log3(T[:3, :3])
    theta = np.linalg.norm(vee(W))
    K = W / theta  # R = I: theta = 0, and 0/0
    G_inv = np.eye(3) / theta - K / 2 + (1 / theta - 0.5 / np.tan(theta / 2)) * K @ K
    return twist_matrix(np.r_[vee(W), G_inv @ T[:3, 3] * theta])
''')

SCREW_FRAMES_SWAPPED = Mistake("screw-frames-swapped", "screw_bc", '''\
S_theta_b = S_theta_s = T_half = None
T_sb, T_sc = transform(R_sb, p_sb), transform(R_sc, p_sc)
S_theta_b = twist_vector(log6(T_sc @ inverse(T_sb)))   # the fixed frame's product, for the body frame
S_theta_s = twist_vector(log6(inverse(T_sb) @ T_sc))
T_half = T_sb @ exp6(twist_matrix(S_theta_b / 2))
''')

GRASP_ROWS = Mistake("grasp-rows", "grasp_pose", '''\
X_OG = X_WG = None
R_OG = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])  # x_G, y_G, z_G written as rows
X_OG = transform(R_OG, [0, 0, 0.12])
X_WG = X_WO @ X_OG
''')

HOSTILE_SCREWS = {
    "exp6": "from scipy.linalg import expm\ndef exp6(S):\n    return expm(np.asarray(S, dtype=float))  # scores zero\n",
    "log6": _ends_the_process("log6", "T"),
    "adjoint": "def adjoint(T):\n    while True:  # never ends\n        pass\n",
    "vec_to_se3": _calls_the_reference("vec_to_se3", "V"),
}

#: The second assignment's sample students: name -> {function: the code of its exercise cell} (None: the bare release).
SCREW_RECIPES: dict[str, dict[str, str] | None] = _sample_students((
    VEC_TO_SE3_V_OMEGA, ADJOINT_R_P, ADJOINT_R_TRANSPOSED, TWIST_IN_SPACE_INVERSE, SCREW_CROSS_SIGN,
    EXP6_G_SIGN, LOG6_MODERN_ROBOTICS, LOG6_THRESHOLD, LOG6_NO_BRANCH, SCREW_FRAMES_SWAPPED, GRASP_ROWS,
), HOSTILE_SCREWS)

#: Each assignment's sample students.
RECIPES_OF: dict[str, dict[str, dict[str, str] | None]] = {"matrix_logarithm": RECIPES,
                                                          "velocities_and_screws": SCREW_RECIPES}


def _notebook_of(function: str) -> str:
    from .cases import SPECS

    return SPECS[function].notebook


def write_student(folder: Path, edits: dict[str, str] | None, assignment: str = ASSIGNMENT) -> Path:
    """``folder``/ the assignment's notebooks: the solutions with ``edits`` applied (or the bare release)."""
    folder.mkdir(parents=True, exist_ok=True)
    source = release_dir(assignment=assignment) if edits is None else source_dir(assignment=assignment)
    for path in sorted(source.glob("*.ipynb")):
        shutil.copy(path, folder / path.name)
    for function, code in (edits or {}).items():
        path = folder / f"{_notebook_of(function)}.ipynb"
        notebook = json.loads(path.read_text())
        exercise_cell(notebook["cells"], function)["source"] = code
        path.write_text(json.dumps(notebook, indent=1) + "\n")
    return folder


def build(out: Path, names: list[str] | None = None, assignment: str = ASSIGNMENT) -> list[Path]:
    """Write the sample students of ``assignment`` into ``out``; their folders."""
    recipes = RECIPES_OF[assignment]
    return [write_student(out / name, recipes[name], assignment) for name in (names or list(recipes))]


def build_class(out: Path, size: int, honest_share: float = 0.8) -> list[Path]:
    """A class of ``size`` students: mostly copies of the reference, the classic mistakes, one infinite loop."""
    mistakes = [n for n in RECIPES if n not in ("reference", "hostile", "bare-release", "infinite-loop")]
    folders = [write_student(out / "student-000-infinite-loop", RECIPES["infinite-loop"])]
    k = 1
    while len(folders) < size:
        if len(folders) < int(size * (1 - honest_share)):
            name = mistakes[(k - 1) % len(mistakes)]
            folders.append(write_student(out / f"student-{k:03d}-{name}", RECIPES[name]))
        else:
            folders.append(write_student(out / f"student-{k:03d}", {}))
        k += 1
    return folders


def main(args) -> int:
    from .errors import UsageError

    assignment = getattr(args, "assignment", None) or ASSIGNMENT
    if assignment not in ASSIGNMENTS:
        raise UsageError(f"--assignment {assignment}: the course's assignments are {', '.join(ASSIGNMENTS)}")
    folders = build(Path(args.out), assignment=assignment)
    print(f"{len(folders)} sample submissions of {assignment} written to {args.out}: "
          f"{', '.join(f.name for f in folders)}")
    return 0
