"""Test set-up: a headless matplotlib for the test process (never for the notebooks it executes)."""

import matplotlib

matplotlib.use("Agg")
