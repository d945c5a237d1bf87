"""Speed of the reference ``log3`` and ``exp3`` against scipy's ``Rotation``, in the same run.

Goals (issue "Foundation", Speed):
  batched log3,  N = 100000: at most 0.2x  Rotation.from_matrix(R).as_rotvec()
  batched exp3,  N = 100000: at most 1.0x  Rotation.from_rotvec(w).as_matrix()
  one matrix:    log3 and exp3 at most 0.1x scipy's single call

    python bench/bench_so3.py
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

import rigidbody as rb
from rigidbody import sampling

try:
    from bench.timing import compare, format_time
except ImportError:  # run as a script from bench/
    from timing import compare, format_time

N = 100_000


def rows() -> list[tuple[str, float, float, float, float]]:
    rng = np.random.default_rng(0)
    R = sampling.random_rotations(rng, N)
    w = rb.exponential_coordinates(R)
    W = rb.skew(w)
    R1, w1, W1 = R[0], w[0], W[0]
    return [
        ("log3, N = 100000", *compare(lambda: rb.log3(R), lambda: Rotation.from_matrix(R).as_rotvec(), 3), 0.2),
        ("exp3, N = 100000", *compare(lambda: rb.exp3(W), lambda: Rotation.from_rotvec(w).as_matrix(), 10), 1.0),
        ("log3, one matrix", *compare(lambda: rb.log3(R1), lambda: Rotation.from_matrix(R1).as_rotvec(), 2000), 0.1),
        ("exp3, one matrix", *compare(lambda: rb.exp3(W1), lambda: Rotation.from_rotvec(w1).as_matrix(), 2000), 0.1),
    ]


def main() -> None:
    print("Reference library against scipy.spatial.transform.Rotation (same run, best of 9)")
    print(f"  {'case':20s} {'rigidbody':>12s} {'scipy':>12s} {'ratio':>7s} {'goal':>6s}")
    for name, ours, theirs, ratio, goal in rows():
        verdict = "met" if ratio <= goal else "missed"
        print(f"  {name:20s} {format_time(ours):>12s} {format_time(theirs):>12s} {ratio:7.3f} {goal:5.1f}x {verdict}")


if __name__ == "__main__":
    main()
