"""The grading cases, as data: for every graded function, named groups of cases.

The data model (:class:`~autograder.model.Spec`, ``Group``, ``Case``,
``Verdict``) is in :mod:`autograder.model`; this package holds the cases
themselves and the registry :data:`SPECS`.  Each group makes its cases from a
``numpy.random.Generator``, says how a returned value is judged, and carries
the hint a student sees when it fails.  Points and tolerances are not here:
they are in ``autograder/rubric.toml``.

The groups of one function live in the module of its part of the lecture:
:mod:`.rotations` (skew ... exp3, notebook 01), :mod:`.logarithm` (axis_angle,
log3, rotation_angle, notebook 02), :mod:`.transforms` (SE(3) and homogeneous
coordinates), :mod:`.configurations` (displacements and the worked numbers); the second
assignment's :mod:`.velocities` (twists and the adjoint, notebook 05) and :mod:`.screws` (screw axes,
exp6, log6 and the worked values, notebook 06).
"""

from __future__ import annotations

from collections.abc import Mapping

from ..model import Spec


def _registry() -> dict[str, Spec]:
    from . import configurations, logarithm, rotations, screws, transforms, velocities

    specs: dict[str, Spec] = {}
    for module in (rotations, logarithm, transforms, configurations, velocities, screws):
        for spec in module.SPECS:
            if spec.name in specs:
                raise ValueError(f"two specs named {spec.name}")
            names = [g.name for g in spec.groups]
            if len(set(names)) != len(names):
                raise ValueError(f"{spec.name} has two groups of the same name")
            spec.assignment  # noqa: B018 -- raises for a notebook that is in no assignment
            specs[spec.name] = spec
    return specs


#: Every graded item, by name, in the order of the notebooks.
SPECS: Mapping[str, Spec] = _registry()


def specs_of(assignment: str) -> dict[str, Spec]:
    """The graded items of one assignment, in the order of its notebooks."""
    return {name: spec for name, spec in SPECS.items() if spec.assignment == assignment}


def spec(name: str) -> Spec:
    """The spec of a graded function, with a clear error for an unknown name."""
    try:
        return SPECS[name]
    except KeyError:
        known = ", ".join(SPECS)
        raise KeyError(f"no graded function named {name!r}; the graded names are: {known}") from None
