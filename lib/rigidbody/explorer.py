"""An interactive explorer of a rotation and its logarithm, for notebooks 1 and 2.

Sliders choose the axis ``omega_hat`` (two angles) and the angle ``theta``
from 0 to 2 pi; the explorer draws the rotated frame with its axis and shows
``R``, ``tr R = 1 + 2 cos(theta)`` and what the logarithm returns -- and, as
``theta`` crosses ``pi``, the jump from ``omega_hat`` to ``-omega_hat`` (with
``2 pi - theta``) that restricting ``theta`` to ``[0, pi]`` makes.

It also reads well without widgets: :func:`show_rotation_explorer` always
draws a static figure of that jump first, and adds the sliders only when
ipywidgets can show them.  The explorer is an example, not an exercise: it
uses the reference library.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np

from . import plotting
from .so3 import axis_angle, rodrigues


def unit_axis(azimuth: float, elevation: float) -> np.ndarray:
    """The unit vector at ``azimuth`` (about z, from x) and ``elevation`` (from the xy-plane), in radians."""
    return np.array([math.cos(elevation) * math.cos(azimuth), math.cos(elevation) * math.sin(azimuth),
                     math.sin(elevation)])


def describe(omega_hat: np.ndarray, theta: float) -> str:
    """R, tr R and the logarithm of ``Rot(omega_hat, theta)``, as text."""
    R = rodrigues(omega_hat, theta)
    w, t = axis_angle(R)
    lines = [
        f"omega_hat = {np.array2string(omega_hat, precision=3, suppress_small=True)},  "
        f"theta = {math.degrees(theta):.1f} deg",
        "R =",
        np.array2string(R + 0.0, precision=3, suppress_small=True),
        f"tr R = {np.trace(R):.4f} = 1 + 2 cos(theta)",
        f"the logarithm gives omega_hat = {np.array2string(w + 0.0, precision=3, suppress_small=True)},  "
        f"theta = {math.degrees(t):.1f} deg",
    ]
    if theta > math.pi + 1e-9:
        lines.append("theta > pi: the log returns -omega_hat and 2 pi - theta, the same rotation inside [0, pi]")
    elif abs(theta - math.pi) < 1e-9:
        lines.append("theta = pi: tr R = -1, and omega_hat and -omega_hat are both right")
    return "\n".join(lines)


def draw(omega_hat: np.ndarray, theta: float, ax=None):
    """The fixed frame {s}, the rotated frame {b} = Rot(omega_hat, theta) and the axis with its angle."""
    ax = plotting.new_axes(rf"$\mathrm{{Rot}}(\hat\omega, {math.degrees(theta):.0f}^\circ)$: {{b}} turned from {{s}}", 1.4, ax)
    plotting.draw_frame(ax, np.eye(3), "s", alpha=0.35, linestyle="--")
    plotting.draw_frame(ax, rodrigues(omega_hat, theta), "b", origin_label=False)
    plotting.draw_rotation_axis(ax, omega_hat, theta, length=1.3, radius=0.5)
    return ax


def jump_figure(omega_hat=(0.0, 0.0, 1.0)):
    """A static figure: what the logarithm returns as theta goes from 0 to 2 pi about ``omega_hat``."""
    omega_hat = np.asarray(omega_hat, dtype=float) / np.linalg.norm(omega_hat)
    thetas = np.linspace(0.0, 2 * math.pi, 721)
    axes_, angles = axis_angle(rodrigues(np.broadcast_to(omega_hat, (len(thetas), 3)), thetas))
    along = axes_ @ omega_hat  # +1 while theta < pi, -1 after
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.6))
    left.plot(np.degrees(thetas), np.degrees(angles), color="tab:blue")
    left.plot(np.degrees(thetas), np.degrees(thetas), color="grey", linestyle=":", label="the angle turned")
    left.set_title(r"the angle $\theta$ log3 returns")
    left.set_xlabel(r"$\theta$ turned (deg)")
    left.set_ylabel(r"$\theta$ returned (deg)")
    left.legend(loc="upper left")
    right.plot(np.degrees(thetas[1:]), along[1:], color="tab:red")
    right.set_title(r"the axis log3 returns, along $\hat\omega$")
    right.set_xlabel(r"$\theta$ turned (deg)")
    right.set_ylabel(r"$\hat\omega_{\rm returned} \cdot \hat\omega$")
    right.set_ylim(-1.2, 1.2)
    for ax in (left, right):
        ax.axvline(180, color="black", linewidth=0.8, linestyle="--")
        ax.set_xticks([0, 90, 180, 270, 360])
    fig.suptitle(r"Crossing $\theta = \pi$: the log jumps from $(\hat\omega, \theta)$ to $(-\hat\omega, 2\pi - \theta)$")
    fig.tight_layout()
    return fig


def show_rotation_explorer(
    azimuth_deg: float = 30.0, elevation_deg: float = 35.0, theta_deg: float = 90.0, static: str = "jump"
) -> None:
    """Show a static figure, then (where ipywidgets works) the sliders.

    ``static="jump"`` (notebook 2) draws :func:`jump_figure`, what the log
    returns as theta crosses pi; ``static="frame"`` (notebook 1) draws the
    rotated frame of the starting slider values.
    """
    from IPython.display import display

    omega_hat = unit_axis(math.radians(azimuth_deg), math.radians(elevation_deg))
    if static == "frame":
        figure = draw(omega_hat, math.radians(theta_deg)).figure
    else:
        figure = jump_figure(omega_hat)
    display(figure)
    plt.close("all")
    try:
        import ipywidgets as widgets
    except ImportError:
        print("(ipywidgets is not installed: the sliders are not available; the figure above is static)")
        return
    azimuth = widgets.FloatSlider(value=azimuth_deg, min=-180, max=180, step=5, description="azimuth")
    elevation = widgets.FloatSlider(value=elevation_deg, min=-90, max=90, step=5, description="elevation")
    angle = widgets.FloatSlider(value=theta_deg, min=0, max=360, step=2, description="theta (deg)")
    picture, text = widgets.Output(), widgets.Output()

    def update(change=None):
        omega_hat = unit_axis(math.radians(azimuth.value), math.radians(elevation.value))
        theta = math.radians(angle.value)
        with picture:
            picture.clear_output(wait=True)
            draw(omega_hat, theta)
            plt.show()
        with text:
            text.clear_output(wait=True)
            print(describe(omega_hat, theta))

    for slider in (azimuth, elevation, angle):
        slider.observe(update, names="value")
    update()
    display(widgets.VBox([widgets.HBox([azimuth, elevation, angle]), widgets.HBox([picture, text])]))
