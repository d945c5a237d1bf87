"""``make bench``: every benchmark of the kit, one after another."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from bench import bench_grader, bench_so3  # noqa: E402


def main() -> None:
    bench_so3.main()
    print()
    sys.argv = sys.argv[:1]
    bench_grader.main()


if __name__ == "__main__":
    main()
