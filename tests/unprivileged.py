"""Running the kit as an instructor who is not root, from a test suite that may run as root.

When the tests run as root, a command is run as the user ``instructor``
(``COURSEKIT_USER`` names another; ``.ci/run`` creates it) through
``setpriv``: its own uid and gid, no supplementary groups, no capabilities.
When they do not run as root, they are unprivileged already and commands run
as they are.

The interpreter may live under ``/root`` (pyenv's), which is mode 700, so
the instructor could not start Python at all.  Rather than open ``/root`` to
everyone, the command then runs in a private mount namespace in which
``/root`` is an empty folder holding only the folders the interpreter needs,
bind-mounted: the machine is left as it is, and the instructor sees nothing
of ``/root`` but Python.  Where neither works, :func:`unavailable` says why
and the tests skip with that reason.
"""

from __future__ import annotations

import atexit
import os
import pwd
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

USER = os.environ.get("COURSEKIT_USER", "instructor")
BIN = str(Path(sys.executable).parent)

#: The folders directly under /root that the interpreter and the venv need (pyenv's ``/root/.pyenv``).
_UNDER_ROOT = sorted({Path("/root", Path(p).resolve().relative_to("/root").parts[0]).as_posix()
                      for p in (sys.executable, sys.prefix, sys.base_prefix, __file__)
                      if Path(p).resolve().is_relative_to("/root") and Path(p).resolve() != Path("/root")})


def _drop() -> list[str]:
    user = pwd.getpwnam(USER)
    return ["setpriv", f"--reuid={user.pw_uid}", f"--regid={user.pw_gid}", "--clear-groups", "--inh-caps=-all"]


_VIEW = None


def _view() -> list[str]:
    """``unshare`` and a script that shows /root as the interpreter's folders alone, then runs the rest."""
    global _VIEW
    if _VIEW is None:
        _VIEW = tempfile.mkdtemp(prefix="coursekit-root-view-")
        atexit.register(shutil.rmtree, _VIEW, True)  # empty mount points, in the namespaces only
    script = []
    for number, folder in enumerate(_UNDER_ROOT):
        os.makedirs(f"{_VIEW}/{number}", exist_ok=True)
        script.append(f'mount --bind "{folder}" "{_VIEW}/{number}"')
    script.append("mount -t tmpfs -o mode=755 tmpfs /root")
    for number, folder in enumerate(_UNDER_ROOT):
        script += [f'mkdir -p "{folder}"', f'mount --bind "{_VIEW}/{number}" "{folder}"']
    return ["unshare", "--mount", "--propagation", "private", "sh", "-c", " && ".join(script) + ' && exec "$@"', "sh"]


def _works(prefix: list[str]) -> bool:
    """Whether ``prefix`` runs this very interpreter (not some other Python that happens to take its place)."""
    try:
        done = subprocess.run([*prefix, sys.executable, "-c", "import sys, numpy, nbgrader; print(sys.version)"],
                              capture_output=True, text=True, timeout=120, env=environment("/"))
    except (OSError, subprocess.TimeoutExpired):
        return False
    return done.returncode == 0 and done.stdout.strip() == sys.version


_PREFIX: list[str] | None = None
_REASON: str | None = None


def unavailable() -> str | None:
    """Why commands cannot be run as an unprivileged instructor here (None when they can)."""
    global _PREFIX, _REASON
    if _PREFIX is not None or _REASON is not None:
        return _REASON
    if os.geteuid() != 0:
        _PREFIX = []
        return None
    try:
        pwd.getpwnam(USER)
    except KeyError:
        _REASON = f"no user {USER!r} to run as (`useradd {USER}`; .ci/run creates it)"
        return _REASON
    if not shutil.which("setpriv"):
        _REASON = "setpriv is not installed (util-linux)"
        return _REASON
    for prefix in ([*_drop()], [*_view(), *_drop()] if _UNDER_ROOT else None):
        if prefix is not None and _works(prefix):
            _PREFIX = prefix
            return None
    _REASON = (f"user {USER!r} cannot run {sys.executable} (it is under /root, mode 700, and no private "
               "mount namespace could be made to show it)")
    return _REASON


def environment(home: str | os.PathLike) -> dict[str, str]:
    """A plain environment for the instructor: the venv's bin/ first on PATH (nbgrader runs alembic)."""
    return {"PATH": f"{BIN}:/usr/local/bin:/usr/bin:/bin", "HOME": str(home), "LANG": "C.UTF-8",
            "PYTHONDONTWRITEBYTECODE": "1", "JUPYTER_PLATFORM_DIRS": "1"}


def run(args: list[str], cwd: Path, home: Path, check: bool = True,
        env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    """Run ``args`` as the instructor in ``cwd`` (``env``: more variables of its environment)."""
    reason = unavailable()
    assert reason is None, reason
    done = subprocess.run([*_PREFIX, *args], cwd=cwd, env={**environment(home), **(env or {})},
                          capture_output=True, text=True, timeout=900)
    if check:
        assert done.returncode == 0, f"{args} failed:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done


def give(path: Path) -> None:
    """Make ``path`` (and everything under it) the instructor's."""
    if os.geteuid() != 0:
        return
    user = pwd.getpwnam(USER)
    for folder, dirs, files in os.walk(path):
        os.chown(folder, user.pw_uid, user.pw_gid)
        for name in files:
            os.chown(os.path.join(folder, name), user.pw_uid, user.pw_gid)
