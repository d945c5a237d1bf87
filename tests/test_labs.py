"""The two labs, as the Makefile starts them, with JupyterLab's options passed through ``ARGS``.

``make lab`` is the students': its root is their workspace, and the course
(``solutions/``, ``notebooks/``) is out of its reach.  ``make instructor-lab``
is the instructors' and maintainers': its root is the course, so
formgrader's links (relative to the server's root: ``./solutions/<assignment>``)
lead somewhere, and ``solutions/`` can be edited in it, as the README says.
Both run on a copy of the course, so the real one gets no gradebook.
"""

from __future__ import annotations

import posixpath
import re

import pytest

from autograder.course import ASSIGNMENT, ASSIGNMENTS
from tests.jupyter import VENV, Lab, copy_course, python_env



@pytest.fixture(scope="module")
def course(tmp_path_factory):
    return copy_course(tmp_path_factory.mktemp("course"))


def _names(listing: dict) -> set[str]:
    return {entry["name"] for entry in listing["content"]}


def test_make_lab_serves_the_workspace_and_nothing_of_the_course(course, tmp_path):
    lab = Lab("lab", course, tmp_path, {"VENV": VENV}, python_env(course))
    try:
        status, root = lab.request("GET", "/api/contents")
        assert status == 200 and _names(root) == set(ASSIGNMENTS)  # every assignment's release, copied in
        for assignment, stems in ASSIGNMENTS.items():
            status, folder = lab.request("GET", f"/api/contents/{assignment}")
            assert _names(folder) == {f"{stem}.ipynb" for stem in stems}
        for outside in ("solutions", "notebooks", "gradebook.db"):
            assert lab.request("GET", f"/api/contents/{outside}")[0] == 404
    finally:
        lab.stop()


def test_make_instructor_lab_serves_the_course_so_formgraders_links_work(course, tmp_path):
    lab = Lab("instructor-lab", course, tmp_path, {"VENV": VENV})
    try:
        status, page = lab.request("GET", "/formgrader/manage_assignments")
        assert status == 200, str(page)[:500]
        prefix = re.search(r'var url_prefix = "([^"]*)";', page).group(1)
        status, assignments = lab.request("GET", "/formgrader/api/assignments")
        assert status == 200, assignments
        source = next(a["source_path"] for a in assignments if a["name"] == ASSIGNMENT)
        link = posixpath.normpath(posixpath.join(prefix, source))  # what formgrader's link opens
        assert link == f"solutions/{ASSIGNMENT}"
        status, folder = lab.request("GET", f"/api/contents/{link}")
        assert status == 200 and _names(folder) >= {f"{stem}.ipynb" for stem in ASSIGNMENTS[ASSIGNMENT]}
        status, notebook = lab.request("GET", f"/api/contents/{link}/02_matrix_logarithm.ipynb")
        assert status == 200 and notebook["writable"]  # the maintainers edit solutions/ here
    finally:
        lab.stop()
