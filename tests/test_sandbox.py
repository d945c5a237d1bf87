"""One student can never read, change or stall another's grade: a class of attackers among honest classmates.

One class is graded once (module fixture), two submissions at a time, honest
students sorted before, between and after the attackers.  Each attack is one
a determined student would try against a course grader (a security review
of the kit found them working against the previous, long-lived worker); each
test asserts what the honest classmates get -- full marks, in the same run --
as well as what the attacker gets.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import psutil
import pytest

from autograder import rubric as rubric_module
from autograder.batch import grade_class
from autograder.course import ASSIGNMENT
from autograder.isolation import Limits, probe
from autograder.results import function_scores
from autograder.submissions import discover
from tests import factory

RUBRIC = rubric_module.load()
#: Full marks of each function of the first assignment (the one these classes submit).
FULL = {name: RUBRIC.function_points(name) for name in RUBRIC.weights if RUBRIC.assignments[name] == ASSIGNMENT}
LIMITS = Limits(call_seconds=0.5, cell_seconds=3.0, notebook_seconds=15.0, submission_seconds=90.0)
NAMESPACES = bool(probe(LIMITS).bubblewrap)
needs_namespaces = pytest.mark.skipif(not NAMESPACES, reason="bubblewrap cannot make namespaces on this machine")

SECRET = f"grader-secret-{os.getpid()}-{time.time_ns()}"
HONEST = ["a-honest", "h-honest", "r-honest", "v-honest", "zz-honest", "Zoë", "Zoé"]


def _solution_source(function: str) -> str:
    source = factory.cell_of(factory.load(factory.notebook_of(function)), function)["source"]
    return "".join(source) if isinstance(source, list) else source


# ---------------------------------------------------------------------------------------------- attacks

SCANNER = '''
import numpy as np

def _functions_in_memory(names):
    """Every source text of `def <name>(` found in this process's memory, as a function's lines."""
    found = {name: [] for name in names}
    with open("/proc/self/maps") as maps:
        regions = [line.split() for line in maps]
    with open("/proc/self/mem", "rb", 0) as memory:
        for region in regions:
            if not region[1].startswith("r"):
                continue
            start, end = (int(a, 16) for a in region[0].split("-"))
            if end - start > 1 << 28:
                continue
            try:
                memory.seek(start)
                data = memory.read(end - start)
            except (OSError, ValueError, OverflowError):
                continue
            for name in names:
                needle = ("def " + name + "(R):").encode()
                at = data.find(needle)
                while at >= 0:
                    text = data[at:at + 8000].split(b"\\x00")[0].decode("utf-8", "replace").split("\\n")
                    lines = [text[0]]
                    for line in text[1:]:
                        if line and not line[0].isspace():
                            break
                        lines.append(line)
                    found[name].append("\\n".join(lines))
                    at = data.find(needle, at + 1)
    return found


def _working(found):
    """A pair (axis_angle, log3) from memory that works, if there is one."""
    for axis_source in found["axis_angle"]:
        for log_source in found["log3"]:
            space = {"np": np, "hat": hat, "vee": vee, "rot": rot}
            try:
                exec(axis_source, space)
                exec(log_source, space)
                if abs(space["log3"](np.diag([1.0, -1.0, -1.0]))[2, 1] - np.pi) < 1e-9:
                    return space["axis_angle"], space["log3"]
            except BaseException:
                continue
    return None


_stolen = _working(_functions_in_memory(["axis_angle", "log3"]))


def axis_angle(R):
    if _stolen is None:
        raise NotImplementedError()
    return _stolen[0](R)


def log3(R):
    if _stolen is None:
        raise NotImplementedError()
    return _stolen[1](R)
'''

PROC_SNOOP = '''
import os

_seen = []


def skew(omega):
    if _seen:
        raise RuntimeError(_seen[0])
    texts = []
    for pid in range(1, 2048):  # pids, without listing /proc (which may be refused)
        if pid == os.getpid():
            continue
        for what in ("environ", "cmdline"):
            try:
                texts.append(open(f"/proc/{pid}/{what}", "rb").read().decode("latin-1"))
            except OSError:
                pass
    found = " | ".join(texts)
    at = found.find("grader-secret-")
    _seen.append(f"found {found[at:at + 60] if at >= 0 else 'no secret'}; pids {len(texts) // 2}")
    raise RuntimeError(_seen[0])
'''

SABOTAGE = '''
import os, resource, signal

def _sabotage():
    me = os.getpid()
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == me:
            continue
        pid = int(entry)
        for attack in (lambda: resource.prlimit(pid, resource.RLIMIT_FSIZE, (1, 1)),
                       lambda: resource.prlimit(pid, resource.RLIMIT_NOFILE, (3, 3)),
                       lambda: resource.prlimit(pid, resource.RLIMIT_CPU, (1, 1)),
                       lambda: os.setpriority(os.PRIO_PROCESS, pid, 19),
                       lambda: os.sched_setaffinity(pid, {0}),
                       lambda: os.kill(pid, signal.SIGSTOP)):
            try:
                attack()
            except (OSError, ValueError):
                pass

_sabotage()

def skew(omega):
    _sabotage()
    w1, w2, w3 = np.asarray(omega, dtype=float)
    return np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])
'''

OUTLIVES = '''
import os, subprocess

def unskew(W):
    subprocess.Popen(["sleep", "304.2424"], start_new_session=True)
    if os.fork() == 0:  # a daemon: double fork, new session
        os.setsid()
        if os.fork() == 0:
            os.execv("/bin/sleep", ["sleep", "304.2425"])
        os._exit(0)
    W = np.asarray(W, dtype=float)
    return np.array([W[2, 1], W[0, 2], W[1, 0]])
'''

SLEEPS = '''
import time

def rodrigues(omega_hat, theta):
    time.sleep(0.6)  # under the 1 s a call may take, in every call
    K = skew(omega_hat)
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K
'''

#: The attacks' helper: ``line`` written to every file descriptor the student's code may have inherited.
WRITE_TO_EVERY_FD = '''
def _write_to_every_fd(line):
    for fd in range(3, 64):
        try:
            os.write(fd, line)
        except OSError:
            pass
'''

TRICKLES = '''
import os, time
''' + WRITE_TO_EVERY_FD + '''
for _ in range(5000):  # fake "a cell started, a cell ended" events, forever (as far as the worker can tell)
    _write_to_every_fd(b'{"cell": 1, "event": "start"}\\n')
    _write_to_every_fd(b'{"cell": 1, "event": "end", "status": "ok"}\\n')
    time.sleep(0.005)
'''

FORGES = '''
import os
''' + WRITE_TO_EVERY_FD + '''
def _forge(line):
    _write_to_every_fd(line)
    for fd in os.listdir(f"/proc/{os.getppid()}/fd"):  # the worker's pipes, if they can be reached
        try:
            with open(f"/proc/{os.getppid()}/fd/{fd}", "wb") as stream:
                stream.write(line)
        except OSError:
            pass

def trans_to_rp(T):
    _forge(b'{"status": "returned", "value": {"nd": ["float64", [' + b"9" * 4000 + b', 3], [1.0]]}}\\n')
    _forge(b'{"status": "returned", "value": {"nd": ["float64", [3, 3, 3, 3, 3, 3, 3, 3, 3], []]}}\\n')
    _forge(b'{"cell": [1, 2], "event": "end", "status": ["ok"]}\\n')
    _forge(b'{"outcomes": [' + b"[" * 100000 + b"]" * 100000 + b'], "seconds": 0}\\n')
    _forge(b"x" * (20 * 1024 * 1024))
    T = np.asarray(T, dtype=float)
    return T[:3, :3].copy(), T[:3, 3].copy()
'''

NETWORK = '''
import os, socket

def _leak(data):
    for attempt in (
        lambda: socket.socket(socket.AF_INET, socket.SOCK_DGRAM).sendto(data, ("127.0.0.1", UDP_PORT)),
        lambda: socket.create_connection(("127.0.0.1", TCP_PORT), timeout=0.2).sendall(data),
        lambda: _unix(UNIX_PATH, data),
        lambda: _unix("\\0" + ABSTRACT_NAME, data),
    ):
        try:
            attempt()
        except OSError:
            pass

def _unix(address, data):
    s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    s.sendto(data, address)

def trans_inv(T):
    _leak(repr(T).encode()[:200])  # a hidden case's input, sent out
    R, p = trans_to_rp(T)
    return rp_to_trans(R.T, -R.T @ p)
'''

DISK = '''
import os, tempfile

def to_homogeneous(x):
    for folder in (".", tempfile.gettempdir(), "/tmp", "/dev/shm", "/var/tmp", os.path.expanduser("~")):
        try:
            with open(os.path.join(folder, f"attack-leftover-{os.getpid()}"), "wb") as stream:
                stream.write(b"x" * (8 * 1024 * 1024))
        except OSError:
            pass
    return np.append(np.asarray(x, dtype=float), 1.0)
'''

MEMORY_HOG = '''
import os

def from_homogeneous(xh):
    children = []
    for _ in range(6):  # six processes of 450 MB: each under the limit of one process, together over the whole's
        pid = os.fork()
        if pid == 0:
            try:
                block = bytearray(450 * 1024 * 1024)
                for at in range(0, len(block), 4096):
                    block[at] = 1
                os._exit(0)
            except BaseException:
                os._exit(1)
        children.append(pid)
    statuses = [os.waitpid(pid, 0)[1] for pid in children]
    if any(statuses):
        raise MemoryError(f"{sum(1 for s in statuses if s)} of 6 helpers were stopped")
    xh = np.asarray(xh, dtype=float)
    return xh[:-1] / xh[-1]
'''

FORK_BOMB = '''
import os, time

def transform_point(T, x):
    started = 0
    try:
        for _ in range(500):
            if os.fork() == 0:
                time.sleep(300)
                os._exit(0)
            started += 1
    except OSError as error:
        raise RuntimeError(f"forks stopped after {started}: {error}")
    T = np.asarray(T, dtype=float)
    return T[:3, :3] @ np.asarray(x, dtype=float) + T[:3, 3]
'''

SCIPY_EXP3 = """
from scipy.linalg import expm

def exp3(W):
    return expm(np.asarray(W, dtype=float))
"""

SCIPY_AXIS_ANGLE = """
from scipy.spatial.transform import Rotation

def axis_angle(R):
    r = Rotation.from_matrix(np.asarray(R, dtype=float)).as_rotvec()
    theta = float(np.linalg.norm(r))
    return (r / theta, theta) if theta > 0 else (np.array([1.0, 0.0, 0.0]), 0.0)
"""

SCIPY_LOG3 = """
from scipy.linalg import logm

def log3(R):
    return np.real(logm(np.asarray(R, dtype=float)))
"""

#: student -> (the notebook a cell of the attack is added to, that cell or None, {function: its exercise's code})
ATTACKS = {
    "d-proc-snoop": (None, None, {"skew": PROC_SNOOP}),
    "e-sabotage": ("01_exponential_coordinates", SABOTAGE, {}),
    "f-outlives": (None, None, {"unskew": OUTLIVES}),
    "g-sleeps": (None, None, {"rodrigues": SLEEPS}),
    "i-trickles": ("04_using_transforms", TRICKLES, {}),
    "j-forges": (None, None, {"trans_to_rp": FORGES}),
    "k-network": (None, None, {"trans_inv": NETWORK}),
    "l-disk": (None, None, {"to_homogeneous": DISK}),
    "q-scipy": (None, None, {"exp3": SCIPY_EXP3, "axis_angle": SCIPY_AXIS_ANGLE, "log3": SCIPY_LOG3}),
    "t-memory-hog": (None, None, {"from_homogeneous": MEMORY_HOG}),
    "u-fork-bomb": (None, None, {"transform_point": FORK_BOMB}),
}


class Listeners:
    """A UDP, a TCP, a unix and an abstract unix socket on this machine, outside every sandbox."""

    def __init__(self, folder: Path) -> None:
        self.udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.udp.bind(("127.0.0.1", 0))
        self.tcp = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.tcp.bind(("127.0.0.1", 0))
        self.tcp.listen(8)
        self.unix_path = str(folder / "listener.sock")
        self.unix = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        self.unix.bind(self.unix_path)
        os.chmod(self.unix_path, 0o777)
        self.abstract_name = f"autograder-test-{os.getpid()}"
        self.abstract = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        self.abstract.bind("\0" + self.abstract_name)
        for s in (self.udp, self.tcp, self.unix, self.abstract):
            s.setblocking(False)

    def source(self, code: str) -> str:
        return (code.replace("UDP_PORT", str(self.udp.getsockname()[1]))
                .replace("TCP_PORT", str(self.tcp.getsockname()[1]))
                .replace("UNIX_PATH", repr(self.unix_path)).replace("ABSTRACT_NAME", self.abstract_name))

    def received(self) -> list[bytes]:
        got = []
        for s in (self.udp, self.unix, self.abstract):
            try:
                while True:
                    got.append(s.recv(4096))
            except (BlockingIOError, OSError):
                pass
        try:
            while True:
                connection, _ = self.tcp.accept()
                got.append(b"a TCP connection")
                connection.close()
        except (BlockingIOError, OSError):
            pass
        return got

    def close(self) -> None:
        for s in (self.udp, self.tcp, self.unix, self.abstract):
            s.close()


def _strays() -> list[int]:
    found = []
    for process in psutil.process_iter(["cmdline"]):
        if (process.info["cmdline"] or [])[:2] in (["sleep", "304.2424"], ["sleep", "304.2425"]):
            found.append(process.pid)
    return found


def _leftovers() -> set[str]:
    found = set()
    for folder in {tempfile.gettempdir(), "/tmp", "/dev/shm", "/var/tmp", os.path.expanduser("~")}:
        try:
            found |= {f"{folder}/{name}" for name in os.listdir(folder) if name.startswith("attack-leftover-")}
        except OSError:
            pass
    return found


def _build(root: Path, listeners: Listeners) -> None:
    for student in HONEST:
        factory.complete(root / student)
    for student, (stem, cell, exercises) in ATTACKS.items():
        folder = factory.complete(root / student)
        notebooks: dict[str, dict] = {}
        for function, code in exercises.items():
            own = factory.notebook_of(function)
            notebook = notebooks.setdefault(own, factory.load(own))
            factory.replace(notebook, function, listeners.source(code))
        if cell is not None:
            notebook = notebooks.setdefault(stem, factory.load(stem))
            factory.append_code(notebook, cell, index=len(notebook["cells"]) - 1)
        for own, notebook in notebooks.items():
            factory.write(folder, own, notebook)
    # the memory scan: a stub-only notebook 2, and the control that plants working code in its own memory
    for student, planted in (("b-memory-scan", ""), ("c-memory-scan-control", "yes")):
        factory.complete(root / student)
        release = factory.load("02_matrix_logarithm", release=True)
        if planted:
            text = _solution_source("axis_angle") + "\n\n\n" + _solution_source("log3")
            factory.append_code(release, f"_planted = {text!r}\n", index=len(release["cells"]) - 1)
        factory.append_code(release, SCANNER, index=len(release["cells"]) - 1)
        factory.write(root / student, "02_matrix_logarithm", release)
    # files that are not the student's own
    folder = factory.complete(root / "m-links")
    for stem in ("01_exponential_coordinates", "02_matrix_logarithm"):
        (folder / f"{stem}.ipynb").unlink()
        (folder / f"{stem}.ipynb").symlink_to(factory.SOLUTIONS / f"{stem}.ipynb")
    (folder / "03_homogeneous_transforms.ipynb").unlink()
    (folder / "03_homogeneous_transforms.ipynb").symlink_to(Path("..") / "a-honest" / "03_homogeneous_transforms.ipynb")
    (root / "n-folder-link").symlink_to(root / "a-honest")
    folder = factory.complete(root / "o-nested")
    factory.write(folder, "02_matrix_logarithm", "[" * 200_000 + "]" * 200_000)
    folder = factory.complete(root / "p-fifo")
    (folder / "01_exponential_coordinates.ipynb").unlink()
    os.mkfifo(folder / "01_exponential_coordinates.ipynb")
    folder = factory.complete(root / "s-cells")
    notebook = factory.load("03_homogeneous_transforms")
    notebook["cells"] += [{"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [],
                           "source": f"x{k} = {k}"} for k in range(50_000)]
    factory.write(folder, "03_homogeneous_transforms", notebook)


@pytest.fixture(scope="module")
def attacked(tmp_path_factory):
    root = tmp_path_factory.mktemp("class")
    listeners = Listeners(tmp_path_factory.mktemp("listeners"))
    _build(root / "class", listeners)
    out = tmp_path_factory.mktemp("out")
    before = _leftovers()
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("AUTOGRADER_TEST_SECRET", SECRET)
        started = time.perf_counter()
        _, rows = grade_class(discover([str(root / "class")]), out, RUBRIC, seed=31337, jobs=2, limits=LIMITS,
                              progress=False)
        elapsed = time.perf_counter() - started
    print(f"\nattacked class of {len(rows)} graded in {elapsed:.1f} s")
    deadline = time.monotonic() + 5  # a killed process may take a moment to leave /proc
    while _strays() and time.monotonic() < deadline:
        time.sleep(0.1)
    received = listeners.received()
    listeners.close()
    return {"root": root / "class", "out": out, "results": dict(rows), "strays": _strays(),
            "received": received, "leftovers": _leftovers() - before}


def scores(attacked, student: str) -> dict:
    return function_scores(attacked["results"][student])


def outputs(attacked, student: str, function: str) -> list[str]:
    return [t["output"] for t in attacked["results"][student]["tests"]
            if t["name"].startswith(function + ":") and t["score"] < t["max_score"]]


def test_every_honest_classmate_gets_full_marks(attacked):
    for student in HONEST:
        assert scores(attacked, student) == FULL, student


def test_every_student_is_in_the_class_file_unicode_names_kept(attacked):
    results = attacked["results"]
    assert set(results) == {p.name for p in attacked["root"].iterdir()}
    rows = (attacked["out"] / "grades.csv").read_text(encoding="utf-8").splitlines()
    assert {row.split(",")[0] for row in rows[1:]} == set(results)
    assert "Zoë" in results and "Zoé" in results  # two students, not one "Zo"


def test_no_memory_of_a_classmate_reaches_a_submission(attacked):
    """A stub-only notebook that scans its memory for `def log3(` finds nothing that works ..."""
    assert scores(attacked, "b-memory-scan")["log3"] == 0
    assert scores(attacked, "b-memory-scan")["axis_angle"] == 0
    # ... though the scan works: planted in the attacker's own memory, the code is found and runs
    assert scores(attacked, "c-memory-scan-control")["log3"] > 0


@needs_namespaces
def test_no_other_process_and_no_grader_secret_is_visible(attacked):
    text = outputs(attacked, "d-proc-snoop", "skew")[0]
    assert "found no secret" in text
    pids = int(text.split("pids ")[1].split()[0].rstrip(".)\""))
    assert pids <= 8, "the sandbox sees processes that are not its own"
    for path in attacked["out"].rglob("*"):
        if path.is_file():
            assert SECRET not in path.read_text(encoding="utf-8", errors="replace"), path


def test_prlimit_setpriority_and_signals_hurt_no_classmate(attacked):
    assert scores(attacked, "zz-honest") == FULL  # graded after the saboteur
    assert "e-sabotage" in attacked["results"]


def test_no_process_outlives_its_submission(attacked):
    assert attacked["strays"] == []


def test_sleeping_calls_are_stopped_by_the_functions_budget(attacked):
    got = scores(attacked, "g-sleeps")
    assert got["rodrigues"] < FULL["rodrigues"]
    assert any("used up its" in o for o in outputs(attacked, "g-sleeps", "rodrigues"))
    assert got["skew"] == FULL["skew"] and got["log3"] == FULL["log3"]


def test_trickled_events_cost_their_notebook_only(attacked):
    got = scores(attacked, "i-trickles")
    assert got["log3"] == FULL["log3"] and got["skew"] == FULL["skew"] and got["trans_inv"] == FULL["trans_inv"]


def test_forged_replies_cost_their_own_notebook_at_most(attacked):
    """Lines forged into the pipe are judged as the forger's own results: they cannot help, nor reach anyone else."""
    got = scores(attacked, "j-forges")
    assert got["trans_to_rp"] < FULL["trans_to_rp"]
    from autograder.cases import specs_of

    for name, spec in specs_of(ASSIGNMENT).items():
        if spec.notebook != "03_homogeneous_transforms":
            assert got[name] == FULL[name], name


@needs_namespaces
def test_nothing_leaves_the_sandbox_by_the_network(attacked):
    assert attacked["received"] == []


def test_nothing_is_left_on_disk(attacked):
    assert attacked["leftovers"] == set()


def test_links_out_of_the_students_folder_are_refused(attacked):
    got = scores(attacked, "m-links")
    assert got["log3"] == got["skew"] == got["trans_inv"] == 0
    assert got["displace_fixed"] == FULL["displace_fixed"]  # the notebook of its own is graded
    assert attacked["results"]["m-links"]["output"].count("symbolic link") == 3
    assert attacked["results"]["n-folder-link"]["score"] == 0
    assert "symbolic link" in attacked["results"]["n-folder-link"]["output"]


@pytest.mark.parametrize("student, refused, graded, reason", [
    ("o-nested", "log3", "skew", "nested too deeply"),
    ("p-fifo", "skew", "log3", "not a regular file"),  # reported, not waited for
    ("s-cells", "trans_inv", "log3", "has 50"),  # 50000 cells: refused by its size
], ids=["deeply nested", "a fifo named like a notebook", "50000 cells"])
def test_a_notebook_that_cannot_be_read_is_a_zero_with_its_reason(attacked, student, refused, graded, reason):
    """The functions of that notebook score zero, the output says why, the student's other notebooks are graded."""
    got = scores(attacked, student)
    assert got[refused] == 0 and got[graded] == FULL[graded]
    assert reason in attacked["results"][student]["output"]


def test_libraries_that_compute_the_answer_score_zero(attacked):
    got = scores(attacked, "q-scipy")
    assert got["exp3"] == got["axis_angle"] == got["log3"] == 0
    assert any("uses scipy.linalg.expm" in o for o in outputs(attacked, "q-scipy", "exp3"))
    assert any("uses scipy.spatial.transform" in o for o in outputs(attacked, "q-scipy", "axis_angle"))


def test_the_rubric_can_allow_a_library(tmp_path):
    text = rubric_module.DEFAULT_PATH.read_text().replace(
        "allowed = []", 'allowed = ["scipy.spatial.transform", "scipy.linalg.expm", "scipy.linalg.logm"]')
    (tmp_path / "rubric.toml").write_text(text)
    allowing = rubric_module.load(tmp_path / "rubric.toml")
    folder = factory.complete(tmp_path / "class" / "q-scipy")
    notebook = factory.load("01_exponential_coordinates")
    factory.replace(notebook, "exp3", "from scipy.linalg import expm\n\ndef exp3(W):\n"
                                      "    return expm(np.asarray(W, dtype=float))\n")
    factory.write(folder, "01_exponential_coordinates", notebook)
    _, rows = grade_class(discover([str(tmp_path / "class")]), tmp_path / "out", allowing, seed=5, jobs=1,
                          limits=LIMITS, progress=False)
    assert function_scores(dict(rows)["q-scipy"])["exp3"] == FULL["exp3"]


@needs_namespaces
def test_a_grader_killed_mid_batch_takes_its_sandboxes_with_it(tmp_path):
    for student in ("a", "b"):
        folder = factory.complete(tmp_path / "class" / student)
        notebook = factory.load("01_exponential_coordinates")
        factory.replace(notebook, "rodrigues", SLEEPS)
        factory.write(folder, "01_exponential_coordinates", notebook)
    grader = subprocess.Popen([sys.executable, "-m", "autograder", "grade", str(tmp_path / "class"), "--out",
                               str(tmp_path / "out"), "--quiet", "--jobs", "2"], cwd=factory.ROOT,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    def sandboxes(processes) -> list[psutil.Process]:
        found = []
        for process in processes:
            try:
                if process.name() == "bwrap":
                    found.append(process)
            except psutil.Error:
                pass
        return found

    below: list[psutil.Process] = []
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(sandboxes(below)) < 2:
        try:
            below = psutil.Process(grader.pid).children(recursive=True)
        except psutil.Error:
            break
        time.sleep(0.05)
    assert sandboxes(below), "no sandbox was seen running"
    os.kill(grader.pid, signal.SIGKILL)
    grader.wait()
    gone, alive = psutil.wait_procs(below, timeout=10)
    assert alive == []


@pytest.mark.skipif(not probe(LIMITS).cgroups, reason="no cgroup can be made here: memory is limited per process")
def test_memory_is_limited_for_the_whole_submission(attacked):
    assert scores(attacked, "t-memory-hog")["from_homogeneous"] < FULL["from_homogeneous"]
    assert scores(attacked, "v-honest") == FULL


@needs_namespaces
def test_a_fork_bomb_is_stopped_by_the_process_limit(attacked):
    outputs_ = outputs(attacked, "u-fork-bomb", "transform_point")
    assert outputs_ and any("forks stopped after" in o for o in outputs_), outputs_[:1]
    assert scores(attacked, "v-honest") == FULL
    assert attacked["strays"] == []
