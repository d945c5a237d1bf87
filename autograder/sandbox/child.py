"""A notebook's child process: limits itself, runs the notebook's code cells, then calls the graded functions.

Forked by the worker (:mod:`.worker`), one per notebook.  Before any student
code runs it

* starts a session of its own (it and whatever it starts are killed together),
* closes every file descriptor but its two pipes, sends stdout and stderr to
  ``/dev/null`` and Python's own output into a capped sink,
* sets its resource limits (address space, file size, no core dumps),
* replaces the blocked libraries with stand-ins (:mod:`.poison`),
* confines itself with Landlock where the kernel has it (:mod:`.landlock`),
* works in its scratch folder, with a scrubbed environment.

It then runs the notebook's cells in order, each caught on its own, reports
each cell's start and end, and serves the worker's requests: which names are
defined, and calls of a graded function on a group's inputs, one reply line
per case.  Only plain data (:mod:`.plain`) goes out.
"""

from __future__ import annotations

import builtins
import ctypes
import os
import resource
import signal
import sys
import tempfile
import time
import traceback

from . import deferred, plain, poison, protocol
from .landlock import restrict

PR_SET_PDEATHSIG = 1

#: The environment graded code sees (HOME and TMPDIR are the scratch folder).
ENVIRONMENT = {"PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", "MPLBACKEND": "Agg",
               "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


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


class _Shell:
    """What ``get_ipython()`` returns to a cell whose magics IPython's transformer rewrote: nothing runs."""

    def run_line_magic(self, *args, **kwargs):
        return None

    run_cell_magic = system = run_line_magic

    def getoutput(self, *args, **kwargs):
        return ""


def _quiet(*args, **kwargs):
    return None


def exception_report(error: BaseException) -> dict:
    """The error line, the student's own traceback lines (their cells only) and the exception's class names."""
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
        types = [cls.__name__ for cls in type(error).__mro__]
    except BaseException:  # noqa: BLE001
        types = [name]
    return {"error": f"{name}: {message[:500]}" if message else name, "traceback": lines[-12:], "types": types}


def _confine(settings: dict, scratch: str, readable: list[str], uses: poison.Uses) -> CappedSink:
    memory = int(settings["memory_bytes"])
    resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    resource.setrlimit(resource.RLIMIT_FSIZE, (int(settings["file_bytes"]), int(settings["file_bytes"])))
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails instead of killing us
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    os.chdir(scratch)
    null = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(null, fd)
    os.close(null)
    sink = CappedSink(int(settings["output_chars"]))
    sys.stdout = sys.stderr = sink
    sys.stdin = open(os.devnull)  # noqa: SIM115
    deferred.defer(tuple(settings.get("deferred", ())))  # before the blocks: a blocked module is never deferred
    poison.install(settings["blocked_modules"], settings["blocked_functions"], uses)
    if settings["landlock_abi"] > 0:
        restrict([*readable, f"/proc/{os.getpid()}"], [scratch, os.devnull], settings["landlock_abi"])
    matplotlib_folder = os.environ.get("MPLCONFIGDIR")
    os.environ.clear()
    os.environ.update(ENVIRONMENT, HOME=scratch, TMPDIR=scratch)
    if matplotlib_folder:
        os.environ["MPLCONFIGDIR"] = matplotlib_folder
    tempfile.tempdir = scratch
    return sink


def main(cells: list, skip: set, requests_fd: int, replies_fd: int, scratch: str, settings: dict,
         readable: list[str]) -> None:
    """Run the notebook, then serve requests until the worker closes the pipe (never returns normally)."""
    os.setsid()
    libc = ctypes.CDLL(None)
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)  # the worker gone, we go too
    low, high = sorted((requests_fd, replies_fd))  # only our two pipes stay open: not the worker's, not a sibling's
    os.closerange(3, low)
    os.closerange(low + 1, high)
    os.closerange(high + 1, resource.getrlimit(resource.RLIMIT_NOFILE)[0])
    uses = poison.Uses()
    sink = _confine(settings, scratch, readable, uses)
    namespace = {"__name__": "__main__", "__builtins__": builtins, "display": _quiet, "get_ipython": _Shell}
    for number, source in cells:
        if number in skip:
            continue
        protocol.write(replies_fd, {"cell": number, "event": "start"})
        status = "ok"
        try:
            exec(compile(source, f"<cell {number}>", "exec"), namespace)  # noqa: S102
        except BaseException as error:  # noqa: BLE001 -- every cell is caught on its own
            status = exception_report(error)["error"]
        _close_figures()
        protocol.write(replies_fd, {"cell": number, "event": "end", "status": status})
    protocol.write(replies_fd, {"ready": True})
    for request in protocol.requests(requests_fd):
        if request.get("op") == "names":
            names = {name: "function" if callable(namespace[name]) else "value"
                     for name in request["wanted"] if name in namespace}
            protocol.write(replies_fd, {"names": names})
        elif request.get("op") == "call":
            _serve_call(request, namespace, sink, uses, replies_fd)


def _close_figures() -> None:
    pyplot = sys.modules.get("matplotlib.pyplot")
    if pyplot is not None and not isinstance(pyplot, deferred.Deferred):  # a deferred pyplot drew nothing
        try:
            pyplot.close("all")
        except Exception:  # noqa: BLE001
            pass


def _serve_call(request: dict, namespace: dict, sink: CappedSink, uses: poison.Uses, replies_fd: int) -> None:
    """Run the graded function (or read the named values) on each case; one reply line per case."""
    name, kind, mutation = request["name"], request["kind"], bool(request.get("mutation"))
    burst = _Burst(replies_fd)
    for tagged in request["cases"]:
        before = sink.count
        uses.clear()
        if kind == "values":
            target = plain.untag(tagged)[0]
            if target in namespace:
                reply = {"status": "returned", "value": plain.tag(plain.to_plain(namespace[target]))}
            else:
                reply = {"status": "missing", "error": f"there is no variable {target}"}
        else:
            func = namespace.get(name)
            args = plain.untag(tagged)
            if not callable(func):
                reply = {"status": "missing", "error": f"{name} is not defined"}
            else:
                try:
                    result = func(*args)
                    reply = {"status": "returned", "value": plain.tag(plain.to_plain(result))}
                except BaseException as error:  # noqa: BLE001 -- SystemExit, KeyboardInterrupt too
                    reply = {"status": "raised", **exception_report(error)}
                if mutation:
                    reply["args_after"] = plain.tag(tuple(plain.to_plain(a) for a in args))
        if uses.labels:
            reply = {"status": "library", "error": f"it uses {', '.join(uses.labels)}", "libraries": list(uses.labels)}
        reply["printed"] = sink.count - before
        try:
            line = protocol.encode(reply)
        except (ValueError, TypeError, RecursionError):  # nothing plain data makes, but never a reason to crash
            line = protocol.encode({"status": "returned", "value": {"opaque": "a value that cannot be sent"}})
        burst.add(line)
    burst.flush()


class _Burst:
    """Reply lines written in bursts: a write per 32 KB or per 20 ms, not per case.

    The worker still sees a slow case in time: a burst goes out as soon as
    20 ms have passed, so the worker's clock for a case starts at most that
    much late.
    """

    def __init__(self, fd: int) -> None:
        self.fd, self.lines, self.size, self.since = fd, [], 0, time.monotonic()

    def add(self, line: bytes) -> None:
        self.lines.append(line)
        self.size += len(line)
        if self.size > 32768 or time.monotonic() - self.since > 0.02:
            self.flush()

    def flush(self) -> None:
        if self.lines:
            protocol.write_line(self.fd, b"".join(self.lines))
        self.lines, self.size, self.since = [], 0, time.monotonic()
