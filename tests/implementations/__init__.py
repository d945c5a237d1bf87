"""Independent implementations of the student-facing functions, written as a student would.

None uses the reference library.  ``slides`` follows the lecture (with atan2
and the symmetric part for the robustness groups), ``quaternion`` goes through
unit quaternions, ``with_scipy`` through ``scipy.spatial.transform.Rotation``.
Each must get full marks; ``tests/test_mutants.py`` breaks them one mistake at
a time.
"""
