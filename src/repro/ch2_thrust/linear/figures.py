"""Plotting for §2.7-2.9 (Figs. 2-16 to 2-21, map heat maps): arrays in, figures out."""

from __future__ import annotations

import numpy as np
from matplotlib.ticker import FormatStrFormatter

from repro.figstyle import MEASURED, MODEL, REFERENCE, THESIS_WIDTH, new_figure

NANO_G = 9.80665e-9  # m/s^2, the thesis's "ng"


def _verification(data, what):
    """Numerical |Δr|, |Δs| against the predicted Δa·sensitivity, log-log, with the slope-one line."""
    fig, axes = new_figure(THESIS_WIDTH, 0.8, nrows=2, ncols=1)
    for ax, key, name in ((axes[0], "r", "radial"), (axes[1], "s", "along-track")):
        pred, act = np.abs(data[f"predicted_d{key}"]), np.abs(data[f"actual_d{key}"])
        ax.plot(pred, act, "o", ms=3, color=MODEL, alpha=0.7, label="numerical (solve_ivp)")
        lo, hi = min(pred.min(), act.min()), max(pred.max(), act.max())
        ax.plot([lo, hi], [lo, hi], "--", color=REFERENCE, lw=1, label="slope one")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylabel(f"|Δ{key}| numerical (m)")
        ax.set_title(f"{name}: median numerical/predicted = {np.median(data[f'ratio_{key}']):.4f}", loc="left")
    axes[1].set_xlabel(f"|Δa · sensitivity| predicted (m), {what}")
    axes[0].legend(loc="upper left")
    fig.tight_layout()
    return fig


def ch2_fig16_one_acceleration_sensitivity(data):
    """Fig. 2-16: numerical vs predicted position change for one acceleration (Eqs. 2.40, 2.43)."""
    return _verification(data, "Eqs. 2.40, 2.43")


def ch2_fig17_a1_sensitivity(data):
    """Fig. 2-17: the same for the switched acceleration a_1 (Eqs. 2.87, 2.89)."""
    return _verification(data, "Eqs. 2.87, 2.89")


def ch2_fig18_a2_sensitivity(data):
    """Fig. 2-18: the same for the permanent acceleration a_2 (Eqs. 2.88, 2.90)."""
    return _verification(data, "Eqs. 2.88, 2.90")


def ch2_fig19_enkf_comparison(data):
    """Fig. 2-19: analytical vs EnKF posterior sd of a_1 vs maneuver duration (no modeling error)."""
    fig, ax = new_figure(THESIS_WIDTH, 0.6)
    hours = data["duration_s"] / 3600.0
    ax.loglog(hours, data["analytical_m_s2"] / NANO_G, "-", color=MODEL, label="analytical (Eq. 2.96)")
    ax.loglog(hours, data["enkf_m_s2"] / NANO_G, "o", color=MEASURED, ms=4, label="ensemble Kalman update")
    ax.axvline(1.547, color=REFERENCE, lw=0.8, ls=":", label="one orbital period (412 km)")
    ax.set_xlabel("maneuver duration (h)")
    ax.set_ylabel("posterior sd of a₁ (ng)")
    ax.legend(loc="lower left")
    return fig


def ch2_fig20_semi_analytical_comparison(data):
    """Fig. 2-20: EnKF (the Fig. 2-11 sweep) vs semi-analytical posterior sd of a_1 vs maneuver duration."""
    fig, ax = new_figure(THESIS_WIDTH, 0.6)
    um = 1e-6
    ax.loglog(data["curve_duration_s"] / 3600.0, data["curve_m_s2"] / um, "-", color=MODEL,
              label="analytical, white-noise R_model")
    ax.loglog(data["duration_s"] / 3600.0, data["pce_m_s2"] / um, "s", mfc="none", color=MODEL, ms=6,
              label="semi-analytical (KL + PCE R_model)")
    ax.loglog(data["duration_s"] / 3600.0, data["enkf_m_s2"] / um, "o", color=MEASURED, ms=4,
              label="ensemble Kalman update (Fig. 2-11 sweep)")
    ax.axvline(float(data["period_s"]) / 3600.0, color=REFERENCE, lw=0.8, ls=":", label="one orbital period")
    for axis in (ax.xaxis, ax.yaxis):  # plain numbers: the axes span less than a decade
        axis.set_major_formatter(FormatStrFormatter("%g"))
        axis.set_minor_formatter(FormatStrFormatter("%g"))
    ax.set_xlabel("maneuver duration (h)")
    ax.set_ylabel("posterior sd of a₁ (µm/s²)")
    ax.legend(loc="lower left")
    return fig


def ch2_fig21_kalman_gain(data):
    """Fig. 2-21: a_1 Kalman gain vs time at the optimised measurement times."""
    fig, axes = new_figure(THESIS_WIDTH, 0.8, nrows=2, ncols=1, sharex=True)
    hours = data["times"] / 3600.0
    trend = data["trend_times"] / 3600.0
    unit = NANO_G  # gain in ng per m
    for ax, key, label, colour in ((axes[0], "radial", "radial", MODEL), (axes[1], "along", "along-track", MEASURED)):
        ax.plot(trend, data[f"trend_{key}"] / unit, "--", color=colour, lw=1, label="gain a measurement there would get")
        ax.plot(hours, data[f"gain_{key}"] / unit, "o", ms=4, color=colour, label="optimised measurement times")
        ax.set_ylabel(f"a₁ gain, {label} (ng/m)")
    axes[0].set_title(
        f"posterior sd of a₁: uniform {data['uniform_sd'] / unit:.3f} ng → optimised {data['sd'] / unit:.3f} ng", loc="left"
    )
    axes[0].legend(loc="best")
    axes[1].set_xlabel("time (h)")
    fig.tight_layout()
    return fig


def uncertainty_heatmap(table, title):
    """Heat map of a Table 2.5/2.6 map (columns interval_min, firing_time_h and sd_m_s2 or computed_um_s2)."""
    firing = np.sort(table["firing_time_h"].unique())
    intervals = np.sort(table["interval_min"].unique())
    table = table.assign(sd_um_s2=table["sd_m_s2"] * 1e6) if "sd_m_s2" in table else table.assign(sd_um_s2=table["computed_um_s2"])
    grid = table.pivot(index="interval_min", columns="firing_time_h", values="sd_um_s2").loc[intervals, firing].to_numpy()
    fig, ax = new_figure(THESIS_WIDTH, 0.7)
    image = ax.imshow(np.log10(grid), aspect="auto", origin="upper", cmap="viridis")
    ax.set_xticks(range(len(firing)), [f"{f:g}" for f in firing])
    ax.set_yticks(range(len(intervals)), [f"{i:g}" for i in intervals])
    for i in range(len(intervals)):
        for j in range(len(firing)):
            ax.text(j, i, f"{grid[i, j]:.3g}", ha="center", va="center", fontsize=5.5, color="white")
    ax.set_xlabel("firing time (h)")
    ax.set_ylabel("measurement interval (min)")
    ax.grid(False)
    bar = fig.colorbar(image, ax=ax)
    bar.set_label("log₁₀ posterior sd of a₁ (µm/s²)")
    ax.set_title(title, loc="left")
    return fig


def ch2_tab05_uncertainty_map_410km(table):
    """Heat map of Table 2.5 (410 km)."""
    return uncertainty_heatmap(table, "Table 2.5 map, 410 km (this model)")


def ch2_tab06_uncertainty_map_700km(table):
    """Heat map of Table 2.6 (700 km)."""
    return uncertainty_heatmap(table, "Table 2.6 map, 700 km (this model)")


def ratio_heatmap(ratio, row_labels, col_labels, xlabel, ylabel, fit, title):
    """Heat map of computed/printed per cell, with the table's fitted scale factor.

    Parameters
    ----------
    ratio : array_like, shape (rows, columns)
        Computed over printed value (1) per cell.
    row_labels, col_labels : sequences of str
        Tick labels.
    xlabel, ylabel, title : str
        Axis labels and title.
    fit : dict
        :func:`repro.scorecard.scale_fit` of the same cells (``scale_factor``,
        ``within``, ``cells``), shown in the title; a uniform colour means the
        printed shape at another level.
    """
    ratio = np.asarray(ratio, float)
    fig, ax = new_figure(THESIS_WIDTH, 0.7)
    image = ax.imshow(ratio, aspect="auto", origin="upper", cmap="viridis")
    ax.set_xticks(range(len(col_labels)), list(col_labels))
    ax.set_yticks(range(len(row_labels)), list(row_labels))
    for i in range(ratio.shape[0]):
        for j in range(ratio.shape[1]):
            ax.text(j, i, f"{ratio[i, j]:.2f}", ha="center", va="center", fontsize=5.5, color="white")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(False)
    bar = fig.colorbar(image, ax=ax)
    bar.set_label("computed / printed (1)")
    ax.set_title(f"{title}: one factor {fit['scale_factor']:.3f}; "
                 f"{fit['within']} of {fit['cells']} cells within 5 % after scaling", loc="left", fontsize=7)
    return fig


def _map_ratio(table, fit, title):
    firing = np.sort(table["firing_time_h"].unique())
    intervals = np.sort(table["interval_min"].unique())
    grid = table.pivot(index="interval_min", columns="firing_time_h", values="ratio").loc[intervals, firing].to_numpy()
    return ratio_heatmap(grid, [f"{i:g}" for i in intervals], [f"{f:g}" for f in firing],
                         "firing time (h)", "measurement interval (min)", fit, title)


def ch2_tab05_ratio_410km(table, fit):
    """Computed/printed per cell of Table 2.5 (columns firing_time_h, interval_min, ratio)."""
    return _map_ratio(table, fit, "Table 2.5 (410 km)")


def ch2_tab06_ratio_700km(table, fit):
    """Computed/printed per cell of Table 2.6 (columns firing_time_h, interval_min, ratio)."""
    return _map_ratio(table, fit, "Table 2.6 (700 km)")


def ch2_tab04_ratio(table, fit):
    """Computed/printed per case of Table 2.4's analytical and numerical columns.

    ``table`` has the columns of ``tables/ch2/ch2_tab04_uncertainty_comparison.csv``
    (``firing_time_h``, ``interval_min``, ``sensor_noise_3sigma_m``, and
    ``<column>_um_s2`` beside ``published_<column>_um_s2``).
    """
    columns = ("analytical", "numerical")
    grid = np.column_stack([table[f"{c}_um_s2"] / table[f"published_{c}_um_s2"] for c in columns])
    rows = [f"{k + 1}: {r.firing_time_h:g} h, {r.interval_min:g} min, {r.sensor_noise_3sigma_m:g} m"
            for k, r in enumerate(table.itertuples())]
    return ratio_heatmap(grid, rows, columns, "column", "case (firing, interval, 3σ noise)", fit, "Table 2.4 (400 km)")
