"""The interactive explorer: the static figures always, the sliders where ipywidgets is."""

from __future__ import annotations

import builtins
import math

import matplotlib.pyplot as plt
import numpy as np
import pytest

from rigidbody import explorer


def test_the_jump_figure_shows_the_log_flipping_at_pi():
    fig = explorer.jump_figure((0, 0, 1))
    left, right = fig.axes
    assert all(ax.get_title() and ax.get_xlabel() and ax.get_ylabel() for ax in (left, right))
    x, returned = left.lines[0].get_data()
    assert returned.max() == pytest.approx(180, abs=0.6) and returned[-1] == pytest.approx(0, abs=1e-6)
    _, along = right.lines[0].get_data()
    assert along[:300].min() > 0.99 and along[-300:].max() < -0.99
    plt.close("all")


def test_describe_says_what_the_log_returns_past_pi():
    text = explorer.describe(explorer.unit_axis(0.5, 0.6), 4.0)
    assert "tr R =" in text and "-omega_hat and 2 pi - theta" in text
    assert "both right" in explorer.describe(np.array([0.0, 0.0, 1.0]), math.pi)


@pytest.mark.parametrize("static", ["frame", "jump"])
def test_the_explorer_shows_a_static_figure_and_the_sliders(static, monkeypatch):
    shown = []
    monkeypatch.setattr("IPython.display.display", lambda thing: shown.append(thing))
    explorer.show_rotation_explorer(static=static)
    assert shown[0].__class__.__name__ == "Figure"
    assert shown[-1].__class__.__name__ == "VBox"  # the sliders
    plt.close("all")


def test_without_ipywidgets_the_figure_stays_and_a_sentence_says_so(monkeypatch, capsys):
    real_import = builtins.__import__

    def no_widgets(name, *args, **kwargs):
        if name == "ipywidgets":
            raise ImportError("no ipywidgets")
        return real_import(name, *args, **kwargs)

    shown = []
    monkeypatch.setattr("IPython.display.display", lambda thing: shown.append(thing))
    monkeypatch.setattr(builtins, "__import__", no_widgets)
    explorer.show_rotation_explorer()
    assert len(shown) == 1 and shown[0].__class__.__name__ == "Figure"
    assert "sliders are not available" in capsys.readouterr().out
    plt.close("all")
