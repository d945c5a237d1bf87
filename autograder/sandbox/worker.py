"""The worker inside one submission's sandbox: it forks a child per notebook and holds it to its limits.

Started by the grader (:mod:`autograder.isolation`) for one submission and
for nothing else, it serves the grader's requests, one JSON line each on
stdin, one reply line each on stdout (:mod:`.protocol`):

``load``
    the submission's notebooks (the code cells to run) and the settings:
    limits, the blocked libraries, what to import before forking;
``names``
    run a notebook in a fresh child (if it has none) and say which of the
    wanted names it defines, with the status of every cell;
``call``
    call a graded function of a notebook on a group's inputs: one outcome
    per case;
``quit``
    kill everything and exit.

Each child runs one notebook (:mod:`.child`).  The worker holds it to its
limits from outside, measured from the start of each cell and each call,
whatever the child writes: CPU time (``call_seconds`` per call,
``cell_seconds`` per cell), wall-clock time (twice those), and the group's
budget (the seconds its function has left).  A child that goes past a limit,
or dies, is killed with everything it started; the next request gets a fresh
child that runs the notebook again without the cell that did it.  What a
child started and left running is killed after every call.

The grader trusts none of this: it has deadlines of its own and judges every
value itself.  The worker is a convenience for the honest case -- a loop in
one call costs that call, not the submission.
"""

from __future__ import annotations

import ctypes
import gc
import importlib
import os
import select
import shutil
import signal
import sys
import tempfile
import time

import psutil

from . import child as child_module
from . import protocol

PR_SET_PDEATHSIG, PR_SET_CHILD_SUBREAPER = 1, 36

#: Wall-clock time a cell or a call may take, as a multiple of its CPU time (sleeping counts too).
WALL_FACTOR = 2.0
#: Extra wall-clock seconds a cell may take (loading a notebook's imports on a busy machine).
CELL_WALL_SLACK = 5.0


class _OverCPU(Exception):
    pass


def limit_reason(cpu_seconds: float, wall_seconds: float) -> str:
    """The same words whichever limit was reached first (which one depends on how busy the machine is)."""
    return f"after {cpu_seconds:g} s (of CPU time; {wall_seconds:g} s of wall-clock time in all)"


class Child:
    """A forked child running one notebook; its replies are read with limits."""

    def __init__(self, cells: list, skip: set, settings: dict, scratch_root: str, readable: list[str]) -> None:
        self.scratch = tempfile.mkdtemp(prefix="notebook-", dir=scratch_root)
        requests_r, self.requests_w = os.pipe()
        replies_r, replies_w = os.pipe()
        pid = os.fork()
        if pid == 0:
            try:
                os.close(self.requests_w)
                os.close(replies_r)
                child_module.main(cells, skip, requests_r, replies_w, self.scratch, settings, readable)
            except BaseException:  # noqa: BLE001 -- the worker sees the pipe close
                pass
            os._exit(0)
        os.close(requests_r)
        os.close(replies_w)
        self.pid = pid
        self.process = psutil.Process(pid)
        self.replies = protocol.Reader(replies_r)
        self.dead = False
        self.exit_reason = ""

    def cpu_seconds(self) -> float:
        try:
            times = self.process.cpu_times()
        except psutil.Error:
            return 0.0
        return times.user + times.system + times.children_user + times.children_system

    def pending(self) -> bool:
        """Whether the child wrote more than was asked of it."""
        if self.replies.buffer:
            return True
        ready, _, _ = select.select([self.replies.fd], [], [], 0)
        return bool(ready)

    def send(self, message: dict) -> bool:
        try:
            protocol.write(self.requests_w, message)
            return True
        except protocol.Ended:
            return False

    def read(self, cpu_seconds: float, wall_seconds: float, deadline: float) -> dict | tuple[str, str]:
        """The next reply, or ``(status, reason)`` -- ``"timeout"`` or ``"crashed"`` -- with the child killed."""
        if self.replies.ready():  # it came in the same burst as the last one: no waiting to limit
            try:
                return self.replies.read()
            except protocol.Damaged as error:
                self.kill()
                return "crashed", f"it wrote a damaged reply ({error})"
        started = time.monotonic()
        cpu_limit = self.cpu_seconds() + cpu_seconds
        wall_deadline = min(started + wall_seconds, deadline)

        def watch_cpu() -> None:
            if self.cpu_seconds() > cpu_limit:
                raise _OverCPU

        try:
            return self.replies.read(wall_deadline, watch_cpu)
        except _OverCPU:
            self.kill()
            return "timeout", limit_reason(cpu_seconds, wall_seconds)
        except protocol.Late:
            self.kill()
            if wall_deadline < started + wall_seconds:
                return "timeout", "the function used up its grading time"
            return "timeout", limit_reason(cpu_seconds, wall_seconds)
        except protocol.Ended:
            self.reap()
            return "crashed", self.exit_reason
        except protocol.Damaged as error:
            self.kill()
            return "crashed", f"it wrote a damaged reply ({error})"

    def reap(self) -> None:
        if self.dead:
            return
        _kill_tree(self.process)
        try:
            _, status = os.waitpid(self.pid, 0)
        except ChildProcessError:
            status = 0
        self.dead = True
        if os.WIFSIGNALED(status):
            number = os.WTERMSIG(status)
            self.exit_reason = {
                signal.SIGKILL: "killed (out of memory or time)",
                signal.SIGSEGV: "segmentation fault",
                signal.SIGXCPU: "CPU time limit",
            }.get(number, f"killed by signal {signal.Signals(number).name}")
        elif os.WIFEXITED(status):
            self.exit_reason = f"the process exited with status {os.WEXITSTATUS(status)} (os._exit or sys.exit)"
        for fd in (self.requests_w, self.replies.fd):
            try:
                os.close(fd)
            except OSError:
                pass
        shutil.rmtree(self.scratch, ignore_errors=True)

    def kill(self) -> None:
        try:
            os.killpg(self.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        self.reap()


def _kill_tree(process: psutil.Process) -> None:
    """Kill ``process`` and everything below it."""
    try:
        victims = [process, *process.children(recursive=True)]
    except psutil.Error:
        victims = [process]
    for victim in victims:
        try:
            victim.kill()
        except psutil.Error:
            pass


class Notebook:
    """One notebook of the submission: its cells, the cells that must be skipped, its child."""

    def __init__(self, cells: list) -> None:
        self.cells = [(int(number), str(source)) for number, source in cells]
        self.skip: dict[int, str] = {}
        self.status: dict[int, str] = {}
        self.child: Child | None = None
        self.problem = ""


class Worker:
    """Everything the worker knows: the submission's notebooks and the settings."""

    def __init__(self) -> None:
        self.notebooks: dict[str, Notebook] = {}
        self.settings: dict = {}
        self.scratch_root = tempfile.mkdtemp(prefix="submission-")
        here = os.path.dirname(os.path.abspath(__file__))
        self.readable = sorted({sys.prefix, sys.base_prefix, sys.exec_prefix, here,
                                os.path.dirname(os.path.realpath(sys.executable)),
                                *(p for p in sys.path if "site-packages" in p)}
                               | {os.path.realpath(p) for p in (sys.prefix, sys.base_prefix)}) + SYSTEM_READABLE

    # ------------------------------------------------------------------ requests

    def load(self, request: dict) -> dict:
        self.settings = request["settings"]
        self.readable.append(_install_font_list(self.settings.get("font_list", "")))
        for module in self.settings.get("preimport", []):
            try:
                importlib.import_module(module)
            except Exception:  # noqa: BLE001 -- the child meets the same error, in the student's cell
                pass
        if "matplotlib" in sys.modules:
            sys.modules["matplotlib"].use("Agg")
        gc.freeze()  # what is imported now is shared by every child without being copied
        if self.settings.get("processes"):
            import resource

            limit = int(self.settings["processes"])
            resource.setrlimit(resource.RLIMIT_NPROC, (limit, limit))
        for key, cells in request["notebooks"].items():
            self.notebooks[key] = Notebook(cells)
        return {"ok": True}

    def names(self, request: dict) -> dict:
        notebook = self.notebooks[request["notebook"]]
        deadline = time.monotonic() + float(request["seconds"])
        child = self._ensure_child(notebook, deadline)
        reply = None
        if child is not None and child.send({"op": "names", "wanted": request["wanted"]}):
            reply = child.read(self.settings["cell_seconds"], WALL_FACTOR * self.settings["cell_seconds"], deadline)
        names = reply.get("names") if isinstance(reply, dict) else None
        problem = notebook.problem or ("" if isinstance(names, dict) else "it does not run")
        return {"names": names if isinstance(names, dict) else {},
                "cells": {str(k): v for k, v in notebook.status.items()}, "problem": problem}

    def call(self, request: dict) -> dict:
        started = time.monotonic()
        notebook = self.notebooks[request["notebook"]]
        deadline = started + float(request["budget_seconds"])
        cases = request["cases"]
        child = self._ensure_child(notebook, deadline)
        if child is None or not child.send(request):
            reason = notebook.problem or (child.exit_reason if child else "") or "the notebook does not run"
            return {"outcomes": [{"status": "crashed", "error": reason}] * len(cases),
                    "seconds": time.monotonic() - started}
        limit = float(self.settings["call_seconds"])
        outcomes: list[dict] = []
        for _ in cases:
            reply = child.read(limit, WALL_FACTOR * limit, deadline)
            if isinstance(reply, tuple):
                status, reason = reply
                outcomes.append({"status": status, "error": reason})
                notebook.child = None  # the next request gets a fresh child
                stop = "not run after a time-out in this group" if status == "timeout" else \
                    "not run after a crash in this group"
                outcomes += [{"status": "skipped", "error": stop}] * (len(cases) - len(outcomes))
                break
            outcomes.append(reply)
        else:
            if child.pending():  # more lines than cases: the function wrote to the pipe itself
                child.kill()
                notebook.child = None
            self._kill_strays()
        return {"outcomes": outcomes, "seconds": time.monotonic() - started}

    # ------------------------------------------------------------------ children

    def _ensure_child(self, notebook: Notebook, deadline: float) -> Child | None:
        """A live child that has run the notebook (without the cells that hang or kill it), or None."""
        if notebook.child is not None and not notebook.child.dead:
            return notebook.child
        if notebook.problem:
            return None
        limit = float(self.settings["cell_seconds"])
        while True:
            child = Child(notebook.cells, set(notebook.skip), self.settings, self.scratch_root, self.readable)
            expected = [number for number, _ in notebook.cells if number not in notebook.skip]
            at, current = 0, None  # the next cell to start, the cell running
            while True:
                reply = child.read(limit, WALL_FACTOR * limit + CELL_WALL_SLACK, deadline)
                if isinstance(reply, tuple):
                    status, reason = reply
                    reason = f"{'timed out ' if status == 'timeout' else ''}{reason}".strip()
                elif reply.get("event") == "start" and current is None and at < len(expected) \
                        and reply.get("cell") == expected[at]:
                    current = expected[at]
                    continue
                elif reply.get("event") == "end" and current is not None and reply.get("cell") == current:
                    status = reply.get("status")
                    notebook.status[current] = status[:600] if isinstance(status, str) else "ok"
                    current, at = None, at + 1
                    continue
                elif reply.get("ready") is True and current is None and at == len(expected):
                    notebook.child = child
                    return child
                else:  # out of order: code of the cell wrote to the worker's pipe
                    child.kill()
                    reason = "it wrote messages of its own to the grader's pipe"
                if time.monotonic() >= deadline:
                    notebook.problem = "its cells did not finish in the time a notebook has"
                    return None
                culprit = current if current is not None else (expected[at] if at < len(expected) else None)
                if culprit is None:  # it died before any cell, or after the last: nothing to skip
                    notebook.problem = reason or "it does not start"
                    return None
                notebook.skip[culprit] = notebook.status[culprit] = reason
                break

    def _kill_strays(self) -> None:
        """Kill every process below the worker that is not a live child (what a call started and left)."""
        live = {nb.child.pid for nb in self.notebooks.values() if nb.child is not None and not nb.child.dead}
        try:
            below = psutil.Process().children(recursive=True)
        except psutil.Error:
            return
        for process in below:
            if process.pid not in live:
                try:
                    process.kill()
                except psutil.Error:
                    pass
        for process in below:  # orphans come back to us (we are their subreaper): collect them
            if process.pid not in live:
                try:
                    os.waitpid(process.pid, os.WNOHANG)
                except ChildProcessError:
                    pass

    def quit(self) -> None:
        for notebook in self.notebooks.values():
            if notebook.child is not None:
                notebook.child.kill()
        self._kill_strays()
        shutil.rmtree(self.scratch_root, ignore_errors=True)


def _install_font_list(path: str) -> str:
    """Copy the grader's matplotlib font list into this sandbox's cache (matplotlib would spend a second on it).

    Returns matplotlib's folder (which the children may read).
    """
    folder = os.path.join(tempfile.gettempdir(), "matplotlib")
    os.makedirs(folder, exist_ok=True)
    os.environ["MPLCONFIGDIR"] = folder  # the children inherit it
    if path:
        try:
            shutil.copy(path, os.path.join(folder, os.path.basename(path)))
        except OSError:  # then matplotlib makes its own, as it would anyway
            pass
    return folder


#: Files and trees besides Python's own that a Python process reads: shared libraries, a few files of /etc.
#: (Of /proc, a child reads only its own folder: not another process's environment or memory.)
SYSTEM_READABLE = [
    "/usr", "/lib", "/lib64", "/bin",
    "/etc/ld.so.cache", "/etc/localtime", "/etc/passwd", "/etc/group", "/etc/nsswitch.conf", "/etc/mime.types",
    "/dev/urandom", "/dev/zero",
]


def main() -> None:
    libc = ctypes.CDLL(None)
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)  # the grader gone, we go too
    libc.prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0)  # orphans of a child come back to us, to be killed
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the grader decides when we stop
    replies = os.dup(1)
    os.dup2(os.open(os.devnull, os.O_WRONLY), 1)  # nothing may print onto the protocol
    worker = Worker()
    protocol.write(replies, {"hello": True})
    handlers = {"load": worker.load, "names": worker.names, "call": worker.call}
    try:
        for request in protocol.requests(0):
            if request.get("op") == "quit":
                break
            try:
                reply = handlers[request["op"]](request)
            except Exception as error:  # noqa: BLE001 -- the grader reads this as a failed request
                reply = {"error": f"{type(error).__name__}: {error}"}
            protocol.write(replies, reply)
    finally:
        worker.quit()
