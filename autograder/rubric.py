"""The rubric (``rubric.toml``): points and tolerance of every group, checked against the cases.

An instructor edits the TOML file; :func:`load` refuses a rubric that is not
of the rubric's shape (:data:`SCHEMA`, a JSON Schema checked by
fastjsonschema) or does not fit the cases (a group without points, points
for a group that does not exist, a total that does not add up) with a
message that names the problem.
"""

from __future__ import annotations

import functools
import math
import os
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from .cases import SPECS
from .errors import RubricError
from .libraries import NAMES as LIBRARY_NAMES
from .model import Spec

#: The rubric shipped with the kit.
DEFAULT_PATH = Path(__file__).with_name("rubric.toml")
#: An environment variable that points the notebooks' grade cells at another rubric.
ENVIRONMENT_VARIABLE = "AUTOGRADER_RUBRIC"


_NUMBER = {"type": "number", "minimum": 0}
_TOLERANCE = {"type": "number", "exclusiveMinimum": 0}

#: The shape of a rubric: what it may hold and of which types (which functions and groups is the cases' say).
SCHEMA = {
    "type": "object",
    "properties": {
        "total": _NUMBER,
        "totals": {"type": "object", "additionalProperties": _NUMBER},
        "defaults": {"type": "object", "properties": {"tolerance": _TOLERANCE}, "additionalProperties": False},
        "libraries": {"type": "object", "properties": {"allowed": {"type": "array", "items": {"type": "string"}}},
                      "additionalProperties": False},
    },
    "additionalProperties": {  # a function: its groups, each points or {points, tolerance}
        "type": "object",
        "additionalProperties": {"anyOf": [
            _NUMBER,
            {"type": "object", "properties": {"points": _NUMBER, "tolerance": _TOLERANCE}, "required": ["points"],
             "additionalProperties": False},
        ]},
    },
}


@functools.cache
def _validator():
    import fastjsonschema

    return fastjsonschema.compile(SCHEMA)


def _shape_problem(error) -> str:
    """What the schema refused, in the rubric's own words."""
    keys = [str(k) for k in (error.path or [])[1:]]  # after "data"
    if len(keys) == 2 and keys[0] not in SCHEMA["properties"]:
        return (f"[{keys[0]}] \"{keys[1]}\": points must be a number >= 0, or {{ points = ..., tolerance = ... }} "
                f"with a tolerance > 0, got {error.value!r}")
    if len(keys) == 3 and keys[2] == "tolerance":
        return f"[{keys[0]}] \"{keys[1]}\": tolerance must be a number > 0, got {error.value!r}"
    where = "[" + "] [".join(keys[:1]) + "]" + (" " + ".".join(keys[1:]) if keys[1:] else "") if keys else "the file"
    return f"{where}: {error.message.split(' ', 1)[-1] if error.message.startswith('data') else error.message}"


@dataclass(frozen=True)
class Weight:
    points: float
    tolerance: float


@dataclass(frozen=True)
class Rubric:
    """Points and tolerances, by function and group name."""

    weights: Mapping[str, Mapping[str, Weight]]
    path: str
    #: Libraries graded functions may call (:mod:`autograder.libraries`); by default none.
    allowed_libraries: frozenset[str] = frozenset()
    #: The assignment of each function.
    assignments: Mapping[str, str] = field(default_factory=dict)

    def weight(self, function: str, group: str) -> Weight:
        return self.weights[function][group]

    def function_points(self, function: str) -> float:
        return sum(w.points for w in self.weights[function].values())

    @property
    def total(self) -> float:
        """The points of every function of every assignment."""
        return sum(self.function_points(f) for f in self.weights)

    def assignment_total(self, assignment: str) -> float:
        """The points of one assignment."""
        return sum(self.function_points(f) for f in self.weights if self.assignments.get(f) == assignment)


def load(path: str | os.PathLike | None = None, specs: Mapping[str, Spec] = SPECS) -> Rubric:
    """Read and check a rubric (the kit's own by default, or ``$AUTOGRADER_RUBRIC``).

    Raises
    ------
    RubricError
        If the file cannot be read or does not fit the cases.
    """
    path = Path(path or os.environ.get(ENVIRONMENT_VARIABLE) or DEFAULT_PATH)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as error:
        raise RubricError(f"cannot read the rubric {path}: {error}") from None
    import fastjsonschema

    try:
        _validator()(data)
    except fastjsonschema.JsonSchemaException as error:
        raise RubricError(f"the rubric {path} is not of a rubric's shape: {_shape_problem(error)}") from None
    default = data.get("defaults", {}).get("tolerance", 1e-6)
    weights: dict[str, dict[str, Weight]] = {}
    problems: list[str] = []
    unknown = [key for key in data if key not in specs and key not in SCHEMA["properties"]]
    problems += [f"[{key}] is not a graded function (known: {', '.join(specs)})" for key in unknown]
    for name, spec in specs.items():
        table = data.get(name)
        if table is None:
            problems.append(f"[{name}] is missing")
            continue
        groups = {g.name for g in spec.groups}
        for extra in sorted(set(table) - groups):
            problems.append(f"[{name}] \"{extra}\" is not a group of {name} (groups: {', '.join(sorted(groups))})")
        weights[name] = {}
        for group in spec.groups:
            if group.name not in table:
                problems.append(f"[{name}] has no points for group \"{group.name}\"")
                continue
            entry = table[group.name]
            points, tolerance = (entry["points"], entry.get("tolerance", default)) if isinstance(entry, Mapping) \
                else (entry, default)
            weights[name][group.name] = Weight(float(points), float(tolerance))
    allowed = data.get("libraries", {}).get("allowed", [])
    for name in allowed:
        if name not in LIBRARY_NAMES:
            problems.append(f"[libraries] \"{name}\" is not a library the grader knows (known: {', '.join(LIBRARY_NAMES)})")
    rubric = Rubric(weights, str(path), frozenset(allowed), {name: spec.assignment for name, spec in specs.items()})
    if not problems and "total" in data and not math.isclose(rubric.total, data["total"]):
        problems.append(f"the points add up to {rubric.total:g}, but total = {data['total']:g}")
    for assignment, points in data.get("totals", {}).items():
        if assignment not in set(rubric.assignments.values()):
            problems.append(f"[totals] \"{assignment}\" is not an assignment of the course")
        elif not problems and not math.isclose(rubric.assignment_total(assignment), points):
            problems.append(f"the points of {assignment} add up to {rubric.assignment_total(assignment):g}, "
                            f"but [totals] says {points!r}")
    if problems:
        raise RubricError(f"the rubric {path} does not fit the grading cases:\n  " + "\n  ".join(problems))
    return rubric
