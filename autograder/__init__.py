"""autograder: grading cases, checks, rubric and the isolated grader of the course kit.

In a notebook::

    from autograder import check
    check("log3", log3)       # the public groups, a table of what passes

In an nbgrader grade cell (hidden tests)::

    from autograder import grade
    grade("log3", log3)       # every group; the points, for partial credit
"""

from .notebook import check, grade

__all__ = ["check", "grade"]
