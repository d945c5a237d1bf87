"""Libraries that compute the answers: a graded function that calls one scores zero, unless the rubric allows it.

The exercises ask for the lecture's formulas written in numpy.  A function
that hands the work to a library that already computes the answer --
scipy's ``Rotation``, ``scipy.linalg.expm``/``logm``, Modern Robotics,
pytransform3d, transforms3d, or the kit's own reference ``rigidbody`` --
gets "uses <library>" and zero for that case, in both engines: the isolated
grader replaces the library by stand-ins inside the sandbox
(:mod:`autograder.sandbox.poison`), the notebooks' in-process checks watch
for calls into its code (:mod:`autograder.inprocess`).  Which of them are
allowed is the rubric's decision (``[libraries] allowed = [...]`` in
``rubric.toml``); students may always use any of them to check their work in
cells of their own.
"""

from __future__ import annotations

import importlib.util
import os
from collections.abc import Iterable
from dataclasses import dataclass


@dataclass(frozen=True)
class Library:
    """A library graded code may not call.

    Attributes
    ----------
    name : str
        Its name in the rubric (``"scipy.linalg.expm"``).
    label : str
        Its name in feedback ("it uses ...").
    module : str
        The module that holds it.
    functions : tuple of str
        The functions of ``module`` that are blocked; empty: the whole module.
    defined_in : tuple of str
        Other modules that hold the same functions (where they are defined).
    """

    name: str
    label: str
    module: str
    functions: tuple[str, ...] = ()
    defined_in: tuple[str, ...] = ()


LIBRARIES: tuple[Library, ...] = (
    Library("rigidbody", "the reference implementation rigidbody", "rigidbody"),
    Library("scipy.spatial.transform", "scipy.spatial.transform (scipy's Rotation)", "scipy.spatial.transform"),
    Library("scipy.linalg.expm", "scipy.linalg.expm", "scipy.linalg", ("expm",), ("scipy.linalg._matfuncs",)),
    Library("scipy.linalg.logm", "scipy.linalg.logm", "scipy.linalg", ("logm",), ("scipy.linalg._matfuncs",)),
    Library("modern_robotics", "Modern Robotics (modern_robotics)", "modern_robotics"),
    Library("pytransform3d", "pytransform3d", "pytransform3d"),
    Library("transforms3d", "transforms3d", "transforms3d"),
)

NAMES = tuple(library.name for library in LIBRARIES)

#: The grader itself is never available to graded code (its check and grade are quiet no-ops there).
GRADER = ("autograder", "the grader autograder")

#: Files of the reference library that compute nothing a student is asked for (figures, the explorer).
_REFERENCE_HELPERS = ("plotting.py", "explorer.py", "__main__.py")


def blocked(allowed: Iterable[str] = ()) -> tuple[Library, ...]:
    """The libraries graded code may not use, given the rubric's ``allowed`` names."""
    allowed = set(allowed)
    return tuple(library for library in LIBRARIES if library.name not in allowed)


def sandbox_blocks(allowed: Iterable[str] = ()) -> tuple[dict[str, str], dict[str, dict[str, str]]]:
    """What the sandbox blocks: ``(modules, functions)`` -- module -> label, module -> {function: label}."""
    modules = {GRADER[0]: GRADER[1]}
    functions: dict[str, dict[str, str]] = {}
    for library in blocked(allowed):
        if not library.functions:
            modules[library.module] = library.label
            continue
        for module in (library.module, *library.defined_in):
            functions.setdefault(module, {}).update({name: library.label for name in library.functions})
    return modules, functions


@dataclass(frozen=True)
class Watched:
    """Code of a blocked library, as the in-process watch recognises it: a file or folder, and function names."""

    path: str
    names: frozenset[str]  # empty: every function in ``path``
    label: str
    exclude: tuple[str, ...] = ()

    def matches(self, filename: str, function: str) -> bool:
        if not filename.startswith(self.path):
            return False
        if self.exclude and os.path.basename(filename) in self.exclude:
            return False
        return not self.names or function in self.names


def _module_paths(module: str) -> tuple[str, ...]:
    """The file (a module) or folder (a package) of ``module``, found without importing it.

    Both forms of it: as the import system reaches it (which is what the code
    objects of the module's functions name) and with its links resolved, so
    that a virtual environment reached through a link is recognised as well.
    """
    top, _, rest = module.partition(".")
    try:
        spec = importlib.util.find_spec(top)
    except (ImportError, ValueError):
        return ()
    if spec is None:
        return ()
    if not spec.submodule_search_locations:  # a single-file module
        if rest or not spec.has_location:  # (a built-in or frozen module has no file)
            return ()
        return tuple(dict.fromkeys((spec.origin, os.path.realpath(spec.origin))))
    location = list(spec.submodule_search_locations)[0]
    found = []
    for root in dict.fromkeys((location, os.path.realpath(location))):
        path = os.path.join(root, *rest.split(".")) if rest else root
        if os.path.isdir(path):
            found.append(path + os.sep)
        elif os.path.isfile(path + ".py"):
            found.append(path + ".py")
    return tuple(found)


def watched(allowed: Iterable[str] = ()) -> tuple[Watched, ...]:
    """The code of every blocked library that is installed, for the in-process watch."""
    found = []
    for library in blocked(allowed):
        modules = library.defined_in if library.functions else (library.module,)
        for module in modules:
            exclude = _REFERENCE_HELPERS if library.name == "rigidbody" else ()
            found.extend(Watched(path, frozenset(library.functions), library.label, exclude)
                         for path in _module_paths(module))
    return tuple(found)
