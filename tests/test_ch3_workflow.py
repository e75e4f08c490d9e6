"""Every Chapter 3 figure has its data function, plotting function, caption and rule."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from repro.ch3_proxops import curves, figures
from repro.config import load_config, run_sizes

REPO = Path(__file__).resolve().parents[1]


def test_every_figure_has_data_plot_caption_and_rule():
    rules = (REPO / "workflow/rules/ch3_proxops.smk").read_text()
    assert "CH3_FIGURES" in rules and "ALL_OUTPUTS" in rules
    for name, source in curves.FIGURE_RESULTS.items():
        assert callable(getattr(figures, name)), name
        assert (REPO / "workflow/report/ch3" / f"{name}.rst").is_file(), name
        if source is None:
            assert callable(getattr(curves, name.split("_", 1)[1])), name
        else:
            assert source in curves.RESULTS and callable(getattr(curves, source)), name


def test_plume_compute_results_have_unit_suffixed_arrays():
    config = load_config()
    sizes = {**run_sizes(config, "ch3_proxops"), "plume_samples": 50, "plume_cells": 10}
    data = curves.ch3_plume_docking(config["ch3_proxops"], sizes)
    assert data["time_in_plume_s"].shape == (10, 10)
    assert np.all(data["time_in_plume_s"] >= 0)
    assert all(k.endswith(("_m", "_s")) for k in data)
