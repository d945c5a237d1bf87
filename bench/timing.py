"""Side-by-side timing: a candidate and its baseline measured in the same run, interleaved.

The machines are noisy (2 shared cores), so every figure here is a *ratio*
against a baseline timed in alternation with it, and each time is the minimum
over several repeats (the least disturbed one).
"""

from __future__ import annotations

import time
from collections.abc import Callable


def best_time(call: Callable[[], object], number: int) -> float:
    """Seconds per call: the best of one repeat of ``number`` calls."""
    start = time.perf_counter()
    for _ in range(number):
        call()
    return (time.perf_counter() - start) / number


def compare(candidate: Callable[[], object], baseline: Callable[[], object], number: int, repeats: int = 9):
    """``(candidate seconds, baseline seconds, ratio)``, repeats interleaved, minimum of each."""
    candidate(), baseline()  # warm up
    ours, theirs = [], []
    for _ in range(repeats):
        ours.append(best_time(candidate, number))
        theirs.append(best_time(baseline, number))
    a, b = min(ours), min(theirs)
    return a, b, a / b


def format_time(seconds: float) -> str:
    if seconds >= 1.0:
        return f"{seconds:.2f} s"
    if seconds >= 1e-3:
        return f"{seconds * 1e3:.2f} ms"
    return f"{seconds * 1e6:.2f} us"
