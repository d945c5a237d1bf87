"""Figures for the lecture: frames in 3-D, a rotation axis with its angle, the ball of radius pi.

Students call these from the notebooks, so this module deliberately imports
nothing from :mod:`rigidbody.so3` or :mod:`rigidbody.se3` (a test checks it):
drawing a frame reads the columns of ``R`` and the position ``p`` of a
matrix you give it, and never computes a rotation for you.

Every function draws on a 3-D ``Axes`` (made with :func:`new_axes` when none
is given) and returns it; every figure gets a title and labelled axes.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> ax = draw_frames({"s": np.eye(4)}, title="The fixed frame {s}")
>>> ax.get_title()
'The fixed frame {s}'
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np

__all__ = [
    "new_axes",
    "draw_frame",
    "draw_frames",
    "draw_rotation_axis",
    "draw_exponential_ball",
    "draw_point",
]

#: Colours of the x, y and z axes of a frame (red, green, blue, as in most tools).
AXIS_COLOURS = ("tab:red", "tab:green", "tab:blue")


def new_axes(
    title: str,
    limits: float | Sequence[float] = 2.0,
    ax=None,
    figsize: tuple[float, float] = (5.0, 5.0),
):
    """A 3-D ``Axes`` with a title, labelled axes x, y, z, equal scales and ``limits``.

    Parameters
    ----------
    title : str
    limits : float or (low, high)
        The same range on all three axes: ``(-limits, limits)`` for a number.
    ax : matplotlib Axes3D, optional
        Set up this one instead of making a new figure.
    """
    if ax is None:
        fig = plt.figure(figsize=figsize)
        ax = fig.add_subplot(projection="3d")
    low, high = (-limits, limits) if np.isscalar(limits) else limits
    ax.set_xlim(low, high)
    ax.set_ylim(low, high)
    ax.set_zlim(low, high)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.set_title(title)
    return ax


def _frame_parts(T) -> tuple[np.ndarray, np.ndarray]:
    T = np.asarray(T, dtype=float)
    if T.shape == (4, 4):
        return T[:3, :3], T[:3, 3]
    if T.shape == (3, 3):
        return T, np.zeros(3)
    raise ValueError(f"Expected a frame as a 4x4 transform or a 3x3 rotation, got shape {T.shape}.")


def draw_frame(
    ax,
    T,
    label: str = "",
    length: float = 1.0,
    colours: Sequence[str] = AXIS_COLOURS,
    alpha: float = 1.0,
    linestyle: str = "-",
    origin_label: bool = True,
):
    """Draw frame ``T`` (4x4, or a 3x3 rotation at the origin) as three coloured arrows.

    The arrows are the columns of ``R`` -- the body axes ``x_hat_b, y_hat_b,
    z_hat_b`` written in the fixed frame (slide "Rigid-Body in 3D") --
    starting at ``p``; they are labelled ``x_label`` and so on, and the origin
    ``{label}`` (unless ``origin_label`` is False: for a second frame at the
    same origin, whose axis labels say which it is).
    """
    R, p = _frame_parts(T)
    for k, name in enumerate("xyz"):
        axis = R[:, k] * length
        ax.quiver(*p, *axis, color=colours[k], arrow_length_ratio=0.12, alpha=alpha, linestyle=linestyle)
        if label:
            ax.text(*(p + 1.12 * axis), f"${name}_{{{label}}}$", color=colours[k], alpha=alpha)
    if label and origin_label:
        ax.text(*(p - 0.12 * length), f"{{{label}}}", color="black", alpha=alpha)
    return ax


def draw_frames(
    frames: Mapping[str, object],
    title: str,
    ax=None,
    limits: float | Sequence[float] | None = None,
    length: float = 1.0,
):
    """Draw several named frames, ``{"s": T_ss, "b": T_sb, ...}``, on one set of axes.

    ``limits`` defaults to a range that holds every frame.
    """
    parts = [_frame_parts(T) for T in frames.values()]
    if limits is None:
        reach = max([np.abs(p).max() for _, p in parts] + [0.0]) + 1.4 * length
        limits = float(np.ceil(reach))
    ax = new_axes(title, limits, ax)
    for (label, T) in frames.items():
        draw_frame(ax, T, label, length)
    return ax


def _perpendicular_basis(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors ``u, v`` with ``(u, v, axis)`` right-handed and orthonormal."""
    helper = np.eye(3)[int(np.argmin(np.abs(axis)))]
    u = np.cross(axis, helper)
    u /= np.linalg.norm(u)
    return u, np.cross(axis, u)


def draw_rotation_axis(ax, omega_hat, theta: float, origin=(0.0, 0.0, 0.0), length: float = 1.5, radius: float = 0.6):
    """Draw the axis ``omega_hat`` through ``origin`` and an arc of angle ``theta`` about it.

    The arc turns by the right-hand rule (counter-clockwise seen from the tip
    of ``omega_hat``) and ends in an arrowhead; it is labelled with ``theta``
    in degrees.
    """
    omega_hat = np.asarray(omega_hat, dtype=float)
    omega_hat = omega_hat / np.linalg.norm(omega_hat)
    origin = np.asarray(origin, dtype=float)
    ax.quiver(*origin, *(omega_hat * length), color="black", arrow_length_ratio=0.08, linewidth=2)
    ax.text(*(origin + omega_hat * length * 1.08), r"$\hat\omega$", color="black")
    u, v = _perpendicular_basis(omega_hat)
    centre = origin + 0.6 * length * omega_hat
    t = np.linspace(0.0, theta, 60)
    arc = centre + radius * (np.outer(np.cos(t), u) + np.outer(np.sin(t), v))
    ax.plot(*arc.T, color="tab:purple", linewidth=2)
    if abs(theta) > 1e-3:
        tip = arc[-1]
        tangent = radius * (-np.sin(theta) * u + np.cos(theta) * v) * np.sign(theta)
        ax.quiver(*tip, *(0.25 * tangent), color="tab:purple", arrow_length_ratio=0.6)
    ax.text(*(centre + 1.15 * radius * u), rf"$\theta = {np.degrees(theta):.0f}^\circ$", color="tab:purple")
    return ax


def draw_exponential_ball(ax=None, points=None, title: str = "Exponential coordinates: the ball of radius pi", antipodal: bool = True):
    """Draw the solid ball ``||r|| <= pi`` of exponential coordinates ``r = omega_hat theta``.

    Parameters
    ----------
    points : array_like, shape (n, 3), optional
        Exponential coordinates to mark.  Points on the surface
        (``||r|| = pi``) are drawn with their antipodes ``-r``, joined by a
        dashed line when ``antipodal``: ``e^[r] = e^[-r]`` there (slide
        "Exponential Coordinates and Matrix Logarithm"), so the two stand for
        one rotation.
    """
    ax = new_axes(title, 1.25 * np.pi, ax)
    u, v = np.mgrid[0 : 2 * np.pi : 40j, 0 : np.pi : 20j]
    ax.plot_wireframe(
        np.pi * np.cos(u) * np.sin(v), np.pi * np.sin(u) * np.sin(v), np.pi * np.cos(v),
        color="grey", alpha=0.25, linewidth=0.5,
    )
    if points is not None:
        points = np.atleast_2d(np.asarray(points, dtype=float))
        on_surface = np.abs(np.linalg.norm(points, axis=1) - np.pi) < 1e-6
        inside = points[~on_surface]
        if len(inside):
            ax.scatter(*inside.T, color="tab:blue", s=12, label=r"$\|r\| < \pi$")
        surface = points[on_surface]
        if len(surface):
            ax.scatter(*surface.T, color="tab:red", s=30, label=r"$\|r\| = \pi$")
            if antipodal:
                ax.scatter(*(-surface).T, color="tab:red", s=30, marker="x", label=r"antipode $-r$")
                for r in surface:
                    ax.plot(*np.stack([r, -r]).T, color="tab:red", linestyle="--", linewidth=0.8)
        ax.legend(loc="upper left")
    return ax


def draw_point(ax, x, label: str = "", colour: str = "black"):
    """Mark a 3-D point ``x`` (optionally labelled)."""
    x = np.asarray(x, dtype=float)
    ax.scatter(*x, color=colour, s=25)
    if label:
        ax.text(*x, f" {label}", color=colour)
    return ax
