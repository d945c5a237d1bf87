"""The messages that cross a sandbox's walls: one JSON object per line, read with a size cap and a deadline.

The grader writes requests to a sandbox's worker; the worker writes one reply
per request; inside the sandbox the worker and each notebook's child talk the
same way.  A reader never trusts a line it did not write: a line longer than
its cap, one that is not a JSON object, or one that does not come before the
deadline ends the exchange with :class:`Damaged`, :class:`Late` or
:class:`Ended` -- never with anything else, whatever the bytes are.

This module imports nothing but the standard library: it runs inside the
sandbox as well as in the grader.
"""

from __future__ import annotations

import json
import os
import select
import time
from collections.abc import Callable, Iterator

#: Longest line a reader accepts (bytes).  A group of 200 cases of 4x4 results is well under 1 MB.
MAX_LINE = 16 * 1024 * 1024
#: How often a waiting reader wakes up to look at the clock and its ``poll`` callback (seconds).
POLL_SECONDS = 0.02


class ExchangeError(Exception):
    """The other side did not answer as the protocol says."""


class Ended(ExchangeError):
    """The other side closed its end (it exited or was killed)."""


class Late(ExchangeError):
    """No complete line came before the deadline."""


class Damaged(ExchangeError):
    """A line that is too long, or not a JSON object."""


def encode(message: dict) -> bytes:
    """One line of JSON for ``message`` (compact; NaN and infinity are not JSON and are refused)."""
    return (json.dumps(message, separators=(",", ":"), allow_nan=False) + "\n").encode()


def decode(line: bytes) -> dict:
    """The JSON object of one line; :class:`Damaged` for anything else."""
    try:
        message = json.loads(line)
    except (ValueError, RecursionError) as error:  # ValueError: bad JSON, bad UTF-8, an int of 5000 digits
        raise Damaged(f"a line that is not JSON ({type(error).__name__})") from None
    if not isinstance(message, dict):
        raise Damaged("a line that is not a JSON object")
    return message


def write(fd: int, message: dict) -> None:
    """Write one message to ``fd`` (all of it; a closed reader raises :class:`Ended`)."""
    write_line(fd, encode(message))


def write_line(fd: int, line: bytes) -> None:
    """Write one encoded line to ``fd``."""
    view = memoryview(line)
    try:
        while view:
            view = view[os.write(fd, view):]
    except (BrokenPipeError, OSError) as error:
        raise Ended(f"the reader went away ({error.strerror or error})") from None


class Reader:
    """Messages from one file descriptor, each a line, each within :data:`MAX_LINE` bytes."""

    def __init__(self, fd: int, limit: int = MAX_LINE) -> None:
        self.fd = fd
        self.limit = limit
        self.buffer = bytearray()
        self.scanned = 0  # bytes of the buffer known to hold no newline

    def ready(self) -> bool:
        """Whether a whole line is already here (reading it then costs no waiting)."""
        return self.buffer.find(b"\n", self.scanned) >= 0

    def read(self, deadline: float | None = None, poll: Callable[[], None] | None = None) -> dict:
        """The next message.

        Parameters
        ----------
        deadline : float, optional
            ``time.monotonic()`` by which the whole line must have arrived.
        poll : callable, optional
            Called every :data:`POLL_SECONDS` while waiting; it may raise (for
            example to stop a child that uses too much CPU time).
        """
        polled = time.monotonic()
        while True:
            end = self.buffer.find(b"\n", self.scanned)
            if end >= 0:
                line = bytes(self.buffer[:end])
                del self.buffer[: end + 1]
                self.scanned = 0
                return decode(line)
            self.scanned = len(self.buffer)
            if len(self.buffer) > self.limit:
                raise Damaged(f"a line longer than {self.limit} bytes")
            now = time.monotonic()
            wait = POLL_SECONDS
            if deadline is not None:
                if now >= deadline:
                    raise Late("no answer before the deadline")
                wait = min(wait, deadline - now)
            if poll is not None and now - polled >= POLL_SECONDS:  # also while bytes keep trickling in
                poll()
                polled = now
            ready, _, _ = select.select([self.fd], [], [], wait)
            if ready:
                try:
                    chunk = os.read(self.fd, 1 << 16)
                except OSError as error:
                    raise Ended(f"the pipe failed ({error.strerror or error})") from None
                if not chunk:
                    raise Ended("the other side closed the pipe")
                self.buffer += chunk


def requests(fd: int) -> Iterator[dict]:
    """The messages from ``fd`` until the other side stops: it closed its end, or broke the protocol."""
    reader = Reader(fd)
    while True:
        try:
            yield reader.read()
        except ExchangeError:
            return
