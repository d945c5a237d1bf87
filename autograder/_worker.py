"""The isolated grader's worker process.  Started by :mod:`autograder.sandbox` as::

    python -I autograder/_worker.py PLAIN_PY SETTINGS_JSON

It imports numpy and matplotlib (Agg) once, then serves requests (one JSON
line each on stdin, one JSON line of reply on stdout) for one submission at a
time.  It never imports the ``autograder`` package or the reference library
``rigidbody``: only :mod:`autograder.plain`, loaded by file path.  For every
notebook of a submission it forks a *child* that

* starts a new session (so it and whatever it spawns can be killed as a group),
* gets resource limits (address space, file size, core dumps), a scratch
  working directory, no stdin, stdout/stderr to /dev/null and Python-level
  output into a capped sink,
* sees ``rigidbody`` and ``autograder`` only as poisoned stand-ins: touching
  them from a graded call makes that call's outcome ``"reference"``,
* is confined by Landlock where the kernel has it (read-only access to
  Python's own files, read-write to its scratch folder, nothing else: not the
  submissions, not the grader's files; no TCP; no signals out of its domain),
* runs the notebook's code cells in order, each one caught on its own, and
  then calls the graded functions on the inputs it is sent.

The worker enforces the limits from outside: a call or cell that uses more
CPU time than allowed, or hangs, is killed with its whole process group; a
child that dies (``os._exit``, a crash, memory) is replaced by a fresh one
that runs the notebook again without the cell that killed it.  Only inputs
go in; only plain data (JSON, :mod:`autograder.plain`) comes out.
"""

from __future__ import annotations

import builtins
import collections
import ctypes
import importlib.abc
import importlib.machinery
import importlib.util
import json
import os
import resource
import select
import shutil
import signal
import sys
import tempfile
import time
import traceback
import types

# The grader passes the path of plain.py and the settings.
PLAIN_PATH = sys.argv[1]
SETTINGS = json.loads(sys.argv[2])

_spec = importlib.util.spec_from_file_location("_autograder_plain", PLAIN_PATH)
plain = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = plain
_spec.loader.exec_module(plain)

import numpy  # noqa: E402, F401  (pre-imported once, inherited by every child)
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot  # noqa: E402

try:  # what the notebooks (and students) import besides: paid once here, not once per notebook
    import scipy.linalg  # noqa: F401
    import scipy.spatial.transform  # noqa: F401
except ImportError:
    pass

CLOCK_TICKS = os.sysconf("SC_CLK_TCK")
POISONED = ("rigidbody", "autograder")
REPLY_LIMIT = 8 * 1024 * 1024  # bytes of one line from a child


# =============================================================================
# the child: poisoned modules, limits, Landlock, running cells and calls
# =============================================================================

_reference_touched = [False]


class Poison:
    """Stands for anything of the reference library or the grader; records every use."""

    def __init__(self, name: str) -> None:
        object.__setattr__(self, "_name", name)

    def __getattr__(self, attribute):
        _reference_touched[0] = True
        return Poison(f"{object.__getattribute__(self, '_name')}.{attribute}")

    def __call__(self, *args, **kwargs):
        _reference_touched[0] = True
        raise RuntimeError(
            f"{object.__getattribute__(self, '_name')}: the reference implementation is not available to graded code"
        )

    def __repr__(self) -> str:
        return f"<not available: {object.__getattribute__(self, '_name')}>"


def _no_check(*args, **kwargs):
    """``autograder.check`` in the isolated grader: the grader does the checking."""
    return None


def _no_grade(*args, **kwargs):
    return 0.0


class PoisonModule(types.ModuleType):
    def __init__(self, name: str) -> None:
        super().__init__(name)
        self.__path__ = []  # a package: submodules are poisoned too

    def __getattr__(self, attribute):
        if attribute.startswith("__"):
            raise AttributeError(attribute)
        if self.__name__ == "autograder" and attribute in ("check", "grade"):
            return _no_check if attribute == "check" else _no_grade
        _reference_touched[0] = True
        return Poison(f"{self.__name__}.{attribute}")


class PoisonFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def find_spec(self, fullname, path=None, target=None):
        if fullname.split(".")[0] in POISONED:
            return importlib.machinery.ModuleSpec(fullname, self, is_package=True)
        return None

    def create_module(self, spec):
        return PoisonModule(spec.name)

    def exec_module(self, module):
        pass


def install_poison() -> None:
    for name in list(sys.modules):
        if name.split(".")[0] in POISONED:
            del sys.modules[name]
    sys.meta_path.insert(0, PoisonFinder())
    for name in POISONED:
        sys.modules[name] = PoisonModule(name)


class CappedSink:
    """Where the student's ``print`` goes: counted, the first ``cap`` characters kept."""

    def __init__(self, cap: int) -> None:
        self.cap = cap
        self.kept: list[str] = []
        self.count = 0

    def write(self, text):
        if not isinstance(text, str):
            text = str(text)
        if self.count < self.cap:
            self.kept.append(text[: self.cap - self.count])
        self.count += len(text)
        return len(text)

    def flush(self):
        pass

    def isatty(self):
        return False

    def fileno(self):
        return 1


# ---------------------------------------------------------------- Landlock

_SYS_CREATE_RULESET, _SYS_ADD_RULE, _SYS_RESTRICT_SELF = 444, 445, 446
_PR_SET_NO_NEW_PRIVS = 38
_FS_BITS_BY_ABI = {1: (1 << 13) - 1, 2: (1 << 14) - 1, 3: (1 << 15) - 1, 4: (1 << 15) - 1, 5: (1 << 16) - 1}
_READ = (1 << 0) | (1 << 2) | (1 << 3)  # execute, read file, read dir
_READ_FILE = (1 << 0) | (1 << 2)


class _RulesetAttr(ctypes.Structure):
    _fields_ = [("handled_access_fs", ctypes.c_uint64), ("handled_access_net", ctypes.c_uint64),
                ("scoped", ctypes.c_uint64)]


class _PathBeneath(ctypes.Structure):
    _pack_ = 1
    _fields_ = [("allowed_access", ctypes.c_uint64), ("parent_fd", ctypes.c_int32)]


def landlock(read_only: list[str], read_write: list[str], abi: int) -> None:
    """Confine this process: read ``read_only`` trees, read and write ``read_write`` trees, nothing else.

    With ABI >= 4 TCP bind and connect are refused; with ABI >= 6 signals and
    abstract unix sockets cannot leave the domain.
    """
    libc = ctypes.CDLL(None, use_errno=True)
    libc.syscall.restype = ctypes.c_long
    fs_all = _FS_BITS_BY_ABI.get(abi, (1 << 16) - 1)
    attr = _RulesetAttr(fs_all, 3 if abi >= 4 else 0, 3 if abi >= 6 else 0)
    size = ctypes.sizeof(_RulesetAttr) if abi >= 6 else (16 if abi >= 4 else 8)
    ruleset = libc.syscall(_SYS_CREATE_RULESET, ctypes.byref(attr), ctypes.c_size_t(size), ctypes.c_uint32(0))
    if ruleset < 0:
        raise OSError(ctypes.get_errno(), "landlock_create_ruleset")
    try:
        for paths, access in ((read_only, _READ), (read_write, fs_all)):
            for path in paths:
                try:
                    fd = os.open(path, os.O_PATH | os.O_CLOEXEC)
                except OSError:
                    continue
                try:
                    rights = access if os.path.isdir(path) else access & ((1 << 0) | (1 << 1) | (1 << 2) | (1 << 14))
                    rule = _PathBeneath(rights & fs_all, fd)
                    if libc.syscall(_SYS_ADD_RULE, ctypes.c_int(ruleset), ctypes.c_int(1), ctypes.byref(rule),
                                    ctypes.c_uint32(0)) < 0:
                        raise OSError(ctypes.get_errno(), f"landlock_add_rule {path}")
                finally:
                    os.close(fd)
        if libc.prctl(_PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0:
            raise OSError(ctypes.get_errno(), "prctl(NO_NEW_PRIVS)")
        if libc.syscall(_SYS_RESTRICT_SELF, ctypes.c_int(ruleset), ctypes.c_uint32(0)) < 0:
            raise OSError(ctypes.get_errno(), "landlock_restrict_self")
    finally:
        os.close(ruleset)


#: What else a Python process reads: shared libraries, a few files of /etc and /dev, /proc.
#: (Not /etc or /dev as a whole: they hold what graded code has no business reading.)
SYSTEM_READABLE = [
    "/usr", "/lib", "/lib64", "/bin", "/proc",
    "/etc/ld.so.cache", "/etc/localtime", "/etc/passwd", "/etc/group", "/etc/nsswitch.conf", "/etc/mime.types",
    "/dev/urandom", "/dev/zero",
]


def _python_trees() -> list[str]:
    trees = {sys.prefix, sys.base_prefix, sys.exec_prefix, os.path.dirname(os.path.realpath(sys.executable))}
    for entry in sys.path:
        if entry and os.path.isdir(entry) and "site-packages" in entry:
            trees.add(entry)
    trees |= {os.path.realpath(t) for t in list(trees)}
    return sorted(trees)


# ---------------------------------------------------------------- child main


def _send(fd: int, message: dict) -> None:
    data = (json.dumps(message, separators=(",", ":")) + "\n").encode()
    view = memoryview(data)
    while view:
        written = os.write(fd, view)
        view = view[written:]


def _exception_report(error: BaseException) -> dict:
    try:
        message = str(error)
    except BaseException:  # noqa: BLE001 -- an exception whose __str__ fails
        message = "<unprintable>"
    name = type(error).__name__
    lines = []
    for frame in traceback.extract_tb(error.__traceback__):
        if frame.filename.startswith("<cell"):
            lines.append(f'File "{frame.filename}", line {frame.lineno}, in {frame.name}')
            if frame.line:
                lines.append(f"    {frame.line}")
    try:
        types_ = [cls.__name__ for cls in type(error).__mro__]
    except BaseException:  # noqa: BLE001
        types_ = [name]
    return {"error": f"{name}: {message[:500]}" if message else name, "traceback": lines[-12:], "types": types_}


def _reader(fd: int):
    buffer = b""
    while True:
        while b"\n" not in buffer:
            chunk = os.read(fd, 1 << 16)
            if not chunk:
                return
            buffer += chunk
        line, buffer = buffer.split(b"\n", 1)
        yield json.loads(line)


def _source_with_magics_removed(source: str) -> str:
    lines = []
    for line in source.splitlines():
        stripped = line.lstrip()
        if stripped.startswith(("%", "!")):
            lines.append(line[: len(line) - len(stripped)] + "pass  # IPython magic, not run by the grader")
        else:
            lines.append(line)
    return "\n".join(lines)


def child_main(cells, skip, requests_fd, replies_fd, scratch) -> None:
    os.setsid()
    for fd in range(3, 1024):  # only our two pipes stay open (not the worker's, not other children's)
        if fd not in (requests_fd, replies_fd):
            try:
                os.close(fd)
            except OSError:
                pass
    settings = SETTINGS
    memory = int(settings["memory_mb"]) * 1024 * 1024
    resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    resource.setrlimit(resource.RLIMIT_FSIZE, (settings["file_bytes"], settings["file_bytes"]))
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    os.chdir(scratch)
    null = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(null, fd)
    os.close(null)
    sink = CappedSink(settings["output_chars"])
    sys.stdout = sys.stderr = sink
    sys.stdin = open(os.devnull)  # noqa: SIM115
    install_poison()
    if settings["landlock_abi"] > 0:
        landlock(_python_trees() + SYSTEM_READABLE, [scratch, os.devnull], settings["landlock_abi"])
    os.environ.clear()
    os.environ.update({"HOME": scratch, "PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", "MPLBACKEND": "Agg",
                       "TMPDIR": scratch, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"})
    tempfile.tempdir = scratch

    namespace = {"__name__": "__main__", "__builtins__": builtins, "display": _no_check}
    for number, source in cells:
        if number in skip:
            continue
        _send(replies_fd, {"cell": number, "event": "start"})
        status = "ok"
        try:
            exec(compile(_source_with_magics_removed(source), f"<cell {number}>", "exec"), namespace)  # noqa: S102
        except BaseException as error:  # noqa: BLE001 -- every cell is caught on its own
            status = _exception_report(error)["error"]
        try:
            matplotlib.pyplot.close("all")
        except Exception:  # noqa: BLE001
            pass
        _send(replies_fd, {"cell": number, "event": "end", "status": status})
    _send(replies_fd, {"ready": True})

    for request in _reader(requests_fd):
        if request["op"] == "names":
            names = {}
            for name in request["wanted"]:
                if name in namespace:
                    names[name] = "function" if callable(namespace[name]) else "value"
            _send(replies_fd, {"names": names})
        elif request["op"] == "call":
            _serve_call(request, namespace, sink, replies_fd)


class _Batch:
    """Reply lines collected and written in bursts: a context switch per 32 KB, not per case.

    A burst is also written when 20 ms have passed, so a slow function's
    replies still reach the worker while it runs (its time limit is measured
    while the worker waits).
    """

    def __init__(self, fd: int) -> None:
        self.fd, self.parts, self.size, self.since = fd, [], 0, time.monotonic()

    def add(self, message: dict) -> None:
        line = (json.dumps(message, separators=(",", ":")) + "\n").encode()
        self.parts.append(line)
        self.size += len(line)
        if self.size > 32768 or time.monotonic() - self.since > 0.02:
            self.flush()

    def flush(self) -> None:
        if self.parts:
            view = memoryview(b"".join(self.parts))
            while view:
                view = view[os.write(self.fd, view):]
        self.parts, self.size, self.since = [], 0, time.monotonic()


def _serve_call(request, namespace, sink, replies_fd) -> None:
    """Run the graded function on each case; one reply line per case, written in bursts."""
    name, kind, mutation = request["name"], request["kind"], bool(request.get("mutation"))
    batch = _Batch(replies_fd)
    for args_tagged in request["cases"]:
        before = sink.count
        _reference_touched[0] = False
        reply = {}
        if kind == "values":
            target = plain.untag(args_tagged)[0]
            if target in namespace:
                reply = {"status": "returned", "value": plain.tag(plain.to_plain(namespace[target]))}
            else:
                reply = {"status": "missing", "error": f"there is no variable {target}"}
        else:
            func = namespace.get(name)
            args = plain.untag(args_tagged)
            if not callable(func):
                reply = {"status": "missing", "error": f"{name} is not defined"}
            elif not isinstance(args, tuple):
                reply = {"status": "crashed", "error": "the inputs were damaged"}
            else:
                try:
                    result = func(*args)
                    reply = {"status": "returned", "value": plain.tag(plain.to_plain(result))}
                except BaseException as error:  # noqa: BLE001 -- SystemExit, KeyboardInterrupt too
                    reply = {"status": "raised", **_exception_report(error)}
                if mutation:
                    reply["args_after"] = plain.tag(tuple(plain.to_plain(a) for a in args))
        if _reference_touched[0]:
            reply = {"status": "reference", "error": "it uses the reference library rigidbody"}
        reply["printed"] = sink.count - before
        batch.add(reply)
    batch.flush()


# =============================================================================
# the worker: forking children, enforcing limits from outside
# =============================================================================


def _cpu_seconds(pid: int) -> float:
    try:
        with open(f"/proc/{pid}/stat", "rb") as stat:
            fields = stat.read().rsplit(b")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / CLOCK_TICKS
    except (OSError, IndexError, ValueError):
        return 0.0


#: The children this worker forked and has not reaped yet (not strays).
LIVE_CHILDREN: set[int] = set()


def _descendants_and_orphans(root: int) -> list[int]:
    """Processes below ``root``, and orphans reparented to this worker that are not its own children."""
    parents = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat", "rb") as stat:
                    parents[int(entry)] = int(stat.read().rsplit(b")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
    me = os.getpid()
    found = []
    for pid in parents:
        if pid == me or pid in LIVE_CHILDREN:
            continue
        chain, seen = pid, set()
        while chain in parents and chain not in seen and chain not in (0, 1):
            seen.add(chain)
            if parents[chain] == root or (parents[chain] == me and chain not in LIVE_CHILDREN):
                found.append(pid)
                break
            chain = parents[chain]
    return found


class Child:
    """A forked child running one notebook; replies arrive as JSON lines."""

    def __init__(self, cells, skip) -> None:
        self.scratch = tempfile.mkdtemp(prefix="autograder-")
        requests_r, self.requests_w = os.pipe()
        self.replies_r, replies_w = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child
            try:
                os.close(self.requests_w)
                os.close(self.replies_r)
                child_main(cells, skip, requests_r, replies_w, self.scratch)
            except BaseException:  # noqa: BLE001
                pass
            os._exit(0)
        self.pid = pid
        LIVE_CHILDREN.add(pid)
        os.close(requests_r)
        os.close(replies_w)
        self.lines: collections.deque[bytes] = collections.deque()
        self.partial = b""
        self.dead = False
        self.exit_reason = ""

    def send(self, message: dict) -> bool:
        return self.send_raw(json.dumps(message, separators=(",", ":")).encode())

    def send_raw(self, line: bytes) -> bool:
        try:
            view = memoryview(line + b"\n")
            while view:
                view = view[os.write(self.requests_w, view):]
            return True
        except OSError:
            return False

    def read_raw(self, cpu_limit: float, wall_limit: float):
        """The next reply line (bytes), or ``("timeout"|"crashed", reason)``; kills the child on a time-out.

        The child's CPU time is read from /proc only while waiting: a reply that
        is already there costs nothing but taking it from the list.
        """
        cpu_start, wall_start = None, time.monotonic()
        while not self.lines:
            ready, _, _ = select.select([self.replies_r], [], [], 0.02)
            if ready:
                chunk = os.read(self.replies_r, 1 << 17)
                if not chunk:
                    self._reap()
                    return ("crashed", self.exit_reason)
                *complete, self.partial = (self.partial + chunk).split(b"\n")
                self.lines.extend(complete)
                if len(self.partial) > REPLY_LIMIT or len(self.lines) > 100_000:
                    self.kill()
                    return ("crashed", "its reply was too large")
                continue
            now = _cpu_seconds(self.pid)
            if cpu_start is None:
                cpu_start = now - (time.monotonic() - wall_start)  # at most this much was used before we looked
            if now - cpu_start > cpu_limit:
                self.kill()
                return ("timeout", f"after {cpu_limit:g} s")
            if time.monotonic() - wall_start > wall_limit:
                self.kill()
                return ("timeout", f"after {wall_limit:g} s of wall-clock time")
        return self.lines.popleft()

    def read_line(self, cpu_limit: float, wall_limit: float):
        """The next reply, parsed (or the ``(status, reason)`` of :meth:`read_raw`)."""
        line = self.read_raw(cpu_limit, wall_limit)
        if isinstance(line, tuple):
            return line
        try:
            reply = json.loads(line)
        except ValueError:
            return {"status": "crashed", "error": "a damaged reply"}
        return reply if isinstance(reply, dict) else {"status": "crashed", "error": "a damaged reply"}

    def _reap(self) -> None:
        if self.dead:
            return
        try:
            _, status = os.waitpid(self.pid, 0)
        except ChildProcessError:
            status = 0
        self.dead = True
        LIVE_CHILDREN.discard(self.pid)
        if os.WIFSIGNALED(status):
            sig = os.WTERMSIG(status)
            self.exit_reason = {
                signal.SIGKILL: "killed (out of memory or time)",
                signal.SIGSEGV: "segmentation fault",
                signal.SIGXCPU: "CPU time limit",
            }.get(sig, f"killed by signal {signal.Signals(sig).name}")
        elif os.WIFEXITED(status):
            self.exit_reason = f"the process exited with status {os.WEXITSTATUS(status)} (os._exit or sys.exit)"
        self.cleanup()
        _sweep()  # what the dead child started is now an orphan of ours: it goes too

    def kill(self) -> None:
        strays = _descendants_and_orphans(self.pid)
        for pid in [self.pid, *strays]:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        try:
            os.killpg(self.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        self._reap()

    def kill_strays(self) -> None:
        """Kill whatever the child started that outlives a call (the child itself stays)."""
        if not _has_children(self.pid) and _children(os.getpid()) <= LIVE_CHILDREN:
            return  # the common case, found with two small reads instead of a scan of /proc
        for pid in _descendants_and_orphans(self.pid):
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        _reap_orphans()

    def cleanup(self) -> None:
        for fd in (self.requests_w, self.replies_r):
            try:
                os.close(fd)
            except OSError:
                pass
        self.requests_w = self.replies_r = -1
        shutil.rmtree(self.scratch, ignore_errors=True)


def _children(pid: int) -> set[int]:
    """The children of every thread of ``pid`` (Linux's /proc/PID/task/TID/children)."""
    found: set[int] = set()
    try:
        for tid in os.listdir(f"/proc/{pid}/task"):
            with open(f"/proc/{pid}/task/{tid}/children") as listing:
                found.update(int(n) for n in listing.read().split())
    except (OSError, ValueError):
        return {-1}  # unknown: let the caller scan
    return found


def _has_children(pid: int) -> bool:
    return bool(_children(pid))


def _reap_orphans() -> None:
    """Collect the exit status of reparented orphans (never of a live child of ours)."""
    for entry in os.listdir("/proc"):
        if entry.isdigit() and int(entry) not in LIVE_CHILDREN:
            try:
                os.waitpid(int(entry), os.WNOHANG)
            except ChildProcessError:
                pass


class Notebook:
    """One notebook of the current submission: its cells, the cells that must be skipped, its child."""

    def __init__(self, cells) -> None:
        self.cells = [(int(n), str(s)) for n, s in cells]
        self.skip: dict[int, str] = {}
        self.child: Child | None = None
        self.cell_status: dict[int, str] = {}

    def ensure_child(self) -> Child:
        """A live child that has run every cell (skipping those that hang or kill it)."""
        if self.child is not None and not self.child.dead:
            return self.child
        limit = SETTINGS["cell_seconds"]
        while True:
            child = Child(self.cells, set(self.skip))
            current = None
            while True:
                reply = child.read_line(limit, 2 * limit + 5)
                if isinstance(reply, tuple):  # the cell being run hung or killed the process
                    status, reason = reply
                    if current is None:  # died before any cell: nothing to skip, give up on this notebook
                        self.skip[-1] = reason
                        self.child = child
                        return child
                    self.skip[current] = f"{'timed out ' if status == 'timeout' else ''}{reason}".strip()
                    self.cell_status[current] = self.skip[current]
                    break
                if reply.get("event") == "start":
                    current = reply["cell"]
                elif reply.get("event") == "end":
                    self.cell_status[reply["cell"]] = reply.get("status", "ok")
                    current = None
                elif reply.get("ready"):
                    self.child = child
                    return child

    def close(self) -> None:
        if self.child is not None and not self.child.dead:
            self.child.kill()
        self.child = None


NOTEBOOKS: dict[str, Notebook] = {}


def _sweep() -> None:
    """Kill every process below this worker that is not one of its live children (strays, orphans)."""
    for pid in _descendants_and_orphans(os.getpid()):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    _reap_orphans()


def _reset() -> None:
    for notebook in NOTEBOOKS.values():
        notebook.close()
    NOTEBOOKS.clear()
    _sweep()


def handle(request: dict, raw: bytes) -> dict | bytes:
    op = request.get("op")
    if op == "load":
        _reset()
        for key, cells in request["notebooks"].items():
            NOTEBOOKS[key] = Notebook(cells)
        return {"ok": True}
    if op == "names":
        notebook = NOTEBOOKS[request["notebook"]]
        child = notebook.ensure_child()
        if child.dead or not child.send(request):
            return {"names": {}, "cells": notebook.cell_status, "problem": child.exit_reason or "it does not run"}
        reply = child.read_line(SETTINGS["cell_seconds"], SETTINGS["cell_seconds"] + 5)
        names = reply.get("names", {}) if isinstance(reply, dict) else {}
        return {"names": names, "cells": {str(k): v for k, v in notebook.cell_status.items()}}
    if op == "call":
        return _call(NOTEBOOKS[request["notebook"]], request, raw)
    if op == "reset":
        _reset()
        return {"ok": True}
    return {"error": f"unknown op {op!r}"}


def _call(notebook: Notebook, request: dict, raw_request: bytes) -> bytes:
    """Run a group's cases in the notebook's child; the reply line, the child's lines passed on unparsed."""
    child = notebook.ensure_child()
    count = len(request["cases"])
    limit = float(request.get("time_limit", SETTINGS["call_seconds"]))
    cpu_before = _cpu_seconds(child.pid) if not child.dead else 0.0
    if child.dead or not child.send_raw(raw_request):
        crashed = json.dumps({"status": "crashed", "error": child.exit_reason or "the notebook does not run"})
        return ('{"outcomes":[' + ",".join([crashed] * count) + '],"cpu":0}').encode()
    lines: list[bytes] = []
    ended = None
    for _ in range(count):
        line = child.read_raw(limit, 2 * limit + 3)
        if isinstance(line, tuple):
            ended = line
            break
        lines.append(line)
    cpu = limit * (ended is not None and ended[0] == "timeout")
    if ended is not None:
        status, reason = ended
        lines.append(json.dumps({"status": status, "error": reason}).encode())
        notebook.child = None  # the next request gets a fresh child
        stop = "not run after a time-out in this group" if status == "timeout" else "not run after a crash in this group"
        skipped = json.dumps({"status": "skipped", "error": stop}).encode()
        lines += [skipped] * (count - len(lines))
    else:
        cpu = _cpu_seconds(child.pid) - cpu_before
        child.lines.clear()  # anything more the child wrote is not an answer to anything
        child.kill_strays()
    return b'{"outcomes":[' + b",".join(lines) + b'],"cpu":' + str(round(cpu, 3)).encode() + b"}"


def main() -> None:
    import gc

    ctypes.CDLL(None).prctl(36, 1, 0, 0, 0)  # PR_SET_CHILD_SUBREAPER: orphans come back to us
    gc.freeze()  # the imported modules' objects are never scanned again: a forked child shares their pages
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the grader decides when we stop
    requests = sys.stdin.buffer
    replies = sys.stdout.buffer
    sys.stdout = sys.stderr  # nothing may print onto the protocol
    while True:
        line = requests.readline()
        if not line:
            break
        try:
            request = json.loads(line)
            if request.get("op") == "quit":
                break
            reply = handle(request, line.rstrip(b"\n"))
        except Exception as error:  # noqa: BLE001 -- the worker must keep serving
            reply = {"error": f"{type(error).__name__}: {error}"}
        if not isinstance(reply, bytes):
            reply = json.dumps(reply, separators=(",", ":")).encode()
        replies.write(reply + b"\n")
        replies.flush()
    _reset()


if __name__ == "__main__":
    main()
