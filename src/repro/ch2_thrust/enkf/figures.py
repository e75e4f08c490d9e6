"""Chapter 2 part-1 figures (Figs. 2-1 to 2-15): plotting only.

Each ``ch2_figNN_*`` function takes the loaded result files (dicts of SI
arrays; see :mod:`repro.ch2_thrust.enkf.runs`) and returns a figure. Display
units (µN, µg/km, ng, km, h, min) are chosen here only.
"""

from __future__ import annotations

import numpy as np

from repro.figstyle import COLOURS, MEASURED, MODEL, REFERENCE, new_figure

G0 = 9.80665
AXIS_LABELS = ("Radial", "Along-track", "Cross-track")


def ch2_fig01_gravity_truncation_error(d):
    """Fig. 2-1: 70x70 minus 30x30 acceleration along a 410 km orbit (three axes; the thesis shows along-track)."""
    fig, axes = new_figure(aspect=0.9, nrows=3, sharex=True)
    hours = d["time_s"] / 3600
    for i, ax in enumerate(axes):
        ax.plot(hours, d["error_rtn_m_s2"][:, i] * 1e6, color=COLOURS[i], lw=0.5)
        ax.set_ylabel(f"{AXIS_LABELS[i]}\n[µm/s²]")
    axes[-1].set_xlabel("Time [h]")
    return fig


def ch2_fig02_truncation_error_histogram(d):
    """Fig. 2-2: density of the along-track error with its Gaussian fit (dash-dot)."""
    fig, ax = new_figure()
    x = d["error_rtn_m_s2"][:, 1] * 1e6
    ax.hist(x, bins=60, density=True, color=MODEL, alpha=0.6, label="70×70 − 30×30")
    grid = np.linspace(x.min(), x.max(), 300)
    mean, sd = d["gaussian_mean_m_s2"][1] * 1e6, d["gaussian_sd_m_s2"][1] * 1e6
    from scipy import stats  # here, not at import: scipy.stats costs a figure job's start-up

    ax.plot(grid, stats.norm.pdf(grid, mean, sd), "-.", color=MEASURED, label=f"Gaussian, σ = {sd:.2f} µm/s²")
    ax.set_xlabel("Along-track acceleration error [µm/s²]")
    ax.set_ylabel("Probability density [s²/µm]")
    ax.legend()
    return fig


def ch2_fig03_truncation_error_autocorrelation(d):
    """Fig. 2-3: sample autocovariance of the along-track error and the Eq. 2.8 fit."""
    fig, ax = new_figure()
    lag = d["lag_s"]
    acov = d["autocovariance_m2_s4"][1] * 1e12
    scale, length = d["kernel_scale_m_s2"][1], d["kernel_length_s"][1]
    ax.plot(lag, acov, "o", ms=2.5, color=MODEL, label="Sample autocovariance")
    ax.plot(lag, (scale * 1e6) ** 2 * np.exp(-0.5 * (lag / length) ** 2), color=MEASURED, label=f"Eq. 2.8: τ = {scale * 1e6:.2f} µm/s², L = {length:.1f} s")
    ax.set_xlabel("Lag [s]")
    ax.set_ylabel("Autocovariance [(µm/s²)²]")
    ax.legend()
    return fig


def ch2_fig04_gp_realisation(d):
    """Fig. 2-4: one realisation of the along-track GP with the fitted kernel."""
    fig, ax = new_figure()
    g = d["gp_realisation_m_s2"][:, 1]
    ax.plot(d["time_s"][: g.size] / 3600, g * 1e6, color=MODEL, lw=0.5)
    ax.set_xlabel("Time [h]")
    ax.set_ylabel("Along-track acceleration [µm/s²]")
    return fig


def ch2_fig05_radial_position(d):
    """Fig. 2-5: radial position during the maneuver; markers at the measurements."""
    fig, ax = new_figure()
    t = d["time_s"] / 3600
    r = np.linalg.norm(d["truth_position_m"], axis=1) / 1e3
    rm = np.linalg.norm(d["measured_position_m"], axis=1) / 1e3
    ax.plot(t, r, color=MODEL, lw=0.8, label="Truth (satkit, 70×70)")
    ax.plot(t, rm, "o", ms=2.5, mfc="none", color=MEASURED, label="Measurements")
    ax.axvspan(0, float(d["powered_until_s"]) / 3600, color=REFERENCE, alpha=0.1, label="Powered")
    ax.set_xlabel("Time [h]")
    ax.set_ylabel("Radial position [km]")
    ax.legend()
    return fig


def _posterior_hist(ax, samples, scale, unit, true=None, label="Posterior"):
    x = samples * scale
    ax.hist(x, bins=40, density=True, color=MODEL, alpha=0.6, label=label)
    grid = np.linspace(x.min(), x.max(), 300)
    mean, sd = x.mean(), x.std(ddof=1)
    from scipy import stats  # here, not at import: scipy.stats costs a figure job's start-up

    ax.plot(grid, stats.norm.pdf(grid, mean, sd), "-.", color=MEASURED, label=f"Gaussian: {mean:.2f} ± {sd:.3g} {unit}")
    if true is not None:
        ax.axvline(true * scale, color=REFERENCE, ls=":", label=f"True {true * scale:g} {unit}")
    ax.set_ylabel("Probability density")
    ax.legend()


def ch2_fig06_thrust_posterior(d):
    """Fig. 2-6: marginal posterior of the thrust."""
    fig, ax = new_figure()
    _posterior_hist(ax, d["posterior"][:, 6], 1e6, "µN", float(d["thrust_true_N"]), f"Posterior, {d['posterior'].shape[0]} members")
    ax.set_xlabel("Thrust [µN]")
    return fig


def ch2_fig07_drag_coefficient_posterior(d):
    """Fig. 2-7: marginal posterior of the combined drag coefficient (µg/km = 1e-12 kg/m)."""
    fig, ax = new_figure()
    _posterior_hist(ax, d["posterior"][:, 7], 1e12, "µg/km")
    ax.set_xlabel("Combined drag coefficient κ [µg/km]")
    return fig


def ch2_fig08_thrust_drag_scatter(d):
    """Fig. 2-8: posterior thrust against kappa."""
    fig, ax = new_figure()
    f, k = d["posterior"][:, 6] * 1e6, d["posterior"][:, 7] * 1e12
    ax.plot(k, f, ".", ms=3, color=MODEL, alpha=0.6)
    ax.set_xlabel("Combined drag coefficient κ [µg/km]")
    ax.set_ylabel("Thrust [µN]")
    ax.set_title(f"correlation {np.corrcoef(f, k)[0, 1]:+.2f}")
    return fig


def ch2_fig09_heavy_thrust_posterior(d):
    """Fig. 2-9: thrust posterior for 1000 kg and 25 mN."""
    fig, ax = new_figure()
    _posterior_hist(ax, d["posterior"][:, 6], 1e3, "mN", float(d["thrust_true_N"]))
    sd_ng = d["posterior"][:, 6].std(ddof=1) / float(d["mass_kg"]) / G0 * 1e9
    ax.set_xlabel(f"Thrust [mN]   (σ/m = {sd_ng:.1f} ng)")
    return fig


def _sweep(ax, points, xscale, xlabel, minimum=None, label="", threshold=None):
    x = np.array([float(p["value_si"]) for p in points])
    y = np.array([float(p["acceleration_sd_m_s2"]) for p in points]) / G0 * 1e9
    ax.loglog(x * xscale, y, "o-", color=MODEL if not label else None, label=label or None)
    if threshold is not None:
        ax.axhline(threshold / G0 * 1e9, color=REFERENCE, lw=0.8, ls=":", label=f"§2.6 threshold, {threshold / G0 * 1e9:.0f} ng")
    keep = x >= (minimum if minimum is not None else -np.inf)
    if keep.sum() >= 2:
        slope, icpt = np.polyfit(np.log(x[keep]), np.log(y[keep]), 1)
        xx = np.geomspace(x[keep].min(), x[keep].max(), 50)
        ax.loglog(xx * xscale, np.exp(icpt) * xx**slope, "--", color=REFERENCE, label=f"fit: exponent {slope:+.2f}")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("Posterior σ of a_p [ng]")
    ax.legend()


def ch2_fig10_sd_vs_acceleration(d, minimum=None):
    """Fig. 2-10: posterior sd of the propulsive acceleration vs the true acceleration."""
    fig, ax = new_figure()
    _sweep(ax, d, 1e6, "True propulsive acceleration [µm/s²]")
    return fig


def ch2_fig11_sd_vs_duration(d, minimum=None, threshold=None):
    """Fig. 2-11: posterior sd vs maneuver duration (half powered, 50 measurements).

    ``threshold`` (m/s^2) draws §2.6's 30 ng line (the thesis: a 16 h maneuver reaches it).
    """
    fig, ax = new_figure()
    _sweep(ax, d, 1 / 3600, "Maneuver duration [h]", threshold=threshold)
    return fig


def ch2_fig12_sd_vs_interval(d, minimum=None):
    """Fig. 2-12: posterior sd vs measurement interval (fit above ``minimum`` s)."""
    fig, ax = new_figure()
    _sweep(ax, d, 1 / 60, "Measurement interval [min]", minimum)
    return fig


def ch2_fig13_sd_without_model_error(durations, intervals, minimum=None, threshold=None):
    """Fig. 2-13: the same with low-fidelity data and no process noise (duration and interval).

    ``threshold`` (m/s^2) draws §2.6's 30 ng line on the duration panel (the thesis: 2 h reach it).
    """
    fig, axes = new_figure(aspect=1.0, nrows=2)
    _sweep(axes[0], durations, 1 / 3600, "Maneuver duration [h]", minimum, threshold=threshold)
    _sweep(axes[1], intervals, 1 / 60, "Measurement interval [min]")
    fig.subplots_adjust(hspace=0.4)
    return fig


def ch2_fig14_analytic_fit(d):
    """Fig. 2-14: radial position of the 5 h maneuver and the Eq. 2.32 fit with its 95 % band."""
    from repro.ch2_thrust.enkf.runs import radial_model

    fig, ax = new_figure()
    t = d["time_s"]
    r0 = float(d["fit_r0_m"])
    a_fit = float(d["fit_thrust_N"]) / float(d["mass_kg"])
    low, high = np.asarray(d["fit_thrust_ci_N"]) / float(d["mass_kg"])
    kind = {"geodetic": "equatorial radius + geodetic altitude", "geocentric": "|r|"}[str(d["fit_radius_kind"])]
    ax.plot(t / 3600, d["fit_radius_m"] / 1e3, "o", ms=2.5, color=MEASURED, label=f"Measured radius ({kind})")
    ax.plot(t / 3600, radial_model(t, r0, a_fit) / 1e3, color="k", label=f"Eq. 2.32 fit: F = {float(d['fit_thrust_N']) * 1e6:.1f} µN")
    for a in (low, high):
        ax.plot(t / 3600, radial_model(t, r0, a) / 1e3, "--", color="k", lw=0.8)
    ax.set_xlabel("Time [h]")
    ax.set_ylabel("Radial position [km]")
    ax.legend(title=f"95 % CI [{low * float(d['mass_kg']) * 1e6:.1f}, {high * float(d['mass_kg']) * 1e6:.1f}] µN")
    return fig


def ch2_fig15_one_acceleration_posterior(d):
    """Fig. 2-15: EnKF thrust posterior of the 5 h, no-drag maneuver."""
    fig, ax = new_figure()
    _posterior_hist(ax, d["posterior"][:, 6], 1e6, "µN", float(d["thrust_true_N"]))
    lo, hi = np.quantile(d["posterior"][:, 6] * 1e6, [0.025, 0.975])
    ax.set_xlabel(f"Thrust [µN]   (95 % interval [{lo:.2f}, {hi:.2f}] µN)")
    return fig
