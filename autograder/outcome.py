"""What one call of a student's function produced, as plain data the grader can trust.

A judge never touches the student's objects.  Whatever a function returns is
first turned into *plain data* by :func:`to_plain`: exact ``numpy.ndarray``
copies, Python floats and ints, tuples and lists of those -- or an
:class:`Opaque` description for anything else (a list is kept as a list so
that "returned a list, not an ndarray" can be said; an ndarray subclass, an
object with a lying ``__eq__`` or ``__array__``, a string ... become
``Opaque``).  In the isolated grader this happens in the student's process
and the plain data crosses as JSON (:mod:`autograder.wire`); in-process it
happens right after the call.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Largest array the grader accepts back (entries); a 4x4 result is 16.
MAX_ENTRIES = 10_000
#: Nesting depth accepted for tuples and lists.
MAX_DEPTH = 4


@dataclass(frozen=True)
class Opaque:
    """Something that is not plain data: described, never used."""

    description: str

    def __str__(self) -> str:
        return self.description


#: numpy's own scalar types (exact types only: a subclass is not plain data).
_NUMPY_SCALARS = frozenset(
    t for t in set(np.sctypeDict.values()) if issubclass(t, (np.floating, np.integer, np.bool_))
)


def _type_name(value: object) -> str:
    kind = type(value)
    module = getattr(kind, "__module__", "")
    name = getattr(kind, "__qualname__", kind.__name__)
    return name if module in ("builtins", "") else f"{module}.{name}"


def to_plain(value: object, depth: int = 0):
    """Plain data for ``value``: ndarray copies, floats, ints, tuples, lists, None or :class:`Opaque`.

    Never calls a method of ``value`` except through numpy on an exact
    ``ndarray`` (whose type the student cannot change).
    """
    kind = type(value)
    if kind is np.ndarray:
        if value.dtype.kind not in "biuf" or value.dtype.hasobject:
            return Opaque(f"a numpy.ndarray of dtype {value.dtype}")
        if value.size > MAX_ENTRIES:
            return Opaque(f"a numpy.ndarray of shape {value.shape} (too large)")
        return np.array(value, copy=True)
    if kind is float or kind is int or kind is bool or value is None:
        return value
    if kind in _NUMPY_SCALARS:
        return value.item()
    if kind is tuple or kind is list:
        if depth >= MAX_DEPTH or len(value) > MAX_ENTRIES:
            return Opaque(f"a {kind.__name__} nested too deep or too long")
        items = [to_plain(item, depth + 1) for item in value]
        return tuple(items) if kind is tuple else items
    if isinstance(value, np.ndarray):
        return Opaque(f"a {_type_name(value)} (a subclass of numpy.ndarray, not an ndarray)")
    return Opaque(f"a {_type_name(value)}")


def describe(value) -> str:
    """A short description of plain data, for feedback ("a list of 3 items", "an ndarray of shape (3,)")."""
    if isinstance(value, Opaque):
        return value.description
    if type(value) is np.ndarray:
        return f"an ndarray of shape {value.shape} and dtype {value.dtype}"
    if isinstance(value, (tuple, list)):
        return f"a {type(value).__name__} of {len(value)} items"
    if value is None:
        return "None"
    return f"a {type(value).__name__} ({value!r})"


@dataclass(frozen=True)
class Outcome:
    """What a call did: returned ``value`` (plain data) or raised, timed out, crashed ...

    Attributes
    ----------
    status : str
        ``"returned"``, ``"raised"``, ``"timeout"``, ``"crashed"``, ``"missing"``
        (the function is not defined), ``"reference"`` (it used the reference
        implementation) or ``"skipped"`` (not run: an earlier failure made it
        pointless).
    value : plain data
        The result, when ``status == "returned"``.
    error : str
        The exception as ``"TypeError: ..."``, or what went wrong.
    traceback : tuple of str
        The student's own traceback lines (frames of their code only).
    args_after : tuple or None
        The arguments as they were after the call (plain data), to catch a
        function that modifies its input.
    printed : int
        Characters the call printed (captured, not shown).
    exception_types : tuple of str
        The names of the raised exception's classes, its own first
        (``("ValueError", "Exception", ...)``), so that a subclass of the
        expected exception counts.
    """

    status: str
    value: object = None
    error: str = ""
    traceback: tuple[str, ...] = ()
    args_after: tuple | None = None
    printed: int = 0
    exception_types: tuple[str, ...] = ()

    @property
    def returned(self) -> bool:
        return self.status == "returned"
