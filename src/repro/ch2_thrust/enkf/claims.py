"""§2.4-2.7.1 and Ch. 5 sentences about the EnKF results, as measured quantities (SI), keyed by registry id.

The percentages of §2.6, the density behind Fig. 2-7's κ, the interval
endpoints of §2.7.1, the shape claims of Figs. 2-1, 2-2, 2-6 and 2-8, Ch. 5's
"multiple orders of magnitude", Fig. 2-12's knee and Fig. 2-13's
short-duration plateau. Each is read from the workflow's result files (or, for
the knee and the plateau, Eq. 2.96 from the configuration and the fitted
model-error GP); no published number enters.
"""

from __future__ import annotations

import numpy as np
from scipy import stats

from repro import _checks
from repro.ch2_thrust._inputs import whole_steps
from repro.ch2_thrust.linear import maps
from repro.ch2_thrust.linear.enkf_comparison import enkf_equivalent_prior

PREFIX = "thesis.ch2.enkf."
#: Fig. 2-1: the RMS window (s) that turns the along-track error into the envelope whose
#: "cyclical behavior" is measured; it averages out the minute-scale noise the text calls random.
ENVELOPE_WINDOW = 600.0
#: Fig. 2-1: lags searched for the envelope's period (s), half to twice the printed 90 minutes.
PERIOD_SEARCH = (2700.0, 10800.0)
#: Fig. 2-13: the plateau is measured from a decade below the printed 0.3 h edge up to it (s).
PLATEAU = (108.0, 1080.0)
#: Fig. 2-12: the dense measurement-interval grid (s) of the linear model's sweep, from half a
#: minute (a decade below the printed five-minute knee) to the paper profile's longest 30 min.
KNEE_GRID = (30.0, 1800.0, 25)


def envelope_period(time_s, error, window: float = ENVELOPE_WINDOW, search=PERIOD_SEARCH) -> float:
    """Period (s) of the cyclical behaviour of an error record's magnitude (Fig. 2-1).

    The envelope is the RMS of ``error`` over a sliding ``window``; its
    period is the lag of the highest autocorrelation inside ``search``.

    Parameters
    ----------
    time_s : array_like
        Evenly spaced sample times (s), at least two.
    error : array_like
        The error at those times (any unit).
    window : float
        RMS window (s), a whole number (at least one) of sample spacings.
    search : tuple of float
        (shortest, longest) lag searched (s).

    Returns
    -------
    float
        The period (s).

    Raises
    ------
    ValueError
        If the times are not evenly spaced and increasing, ``window`` is not
        > 0, shorter than one sample spacing or not a whole multiple of it (to
        within a relative 1e-9: a rounded sample count would average over
        another window), or the record is too short for the search range.
    TypeError
        If ``window`` is not one real number.
    """
    t, e = np.asarray(time_s, float), np.asarray(error, float)
    if t.ndim != 1 or t.shape != e.shape or t.size < 2:
        raise ValueError(f"time_s and error must be 1-d of one length >= 2, got {t.shape} and {e.shape}")
    dt = np.diff(t)
    if not (dt > 0).all() or not np.allclose(dt, dt[0], rtol=1e-9):
        raise ValueError("time_s must be evenly spaced and increasing")
    window = _checks.positive_scalar("window", window)
    k = whole_steps("window", window, "time_s spacing", dt[0])  # a rounded count would average another window
    if k < 1:
        raise ValueError(f"window must be at least one sample spacing ({dt[0]:g} s), got {window!r}")
    envelope = np.sqrt(np.convolve(e**2, np.ones(k) / k, mode="valid"))
    x = envelope - envelope.mean()
    lags = np.arange(x.size) * dt[0]
    if lags[-1] < search[1]:
        raise ValueError(f"the record ({lags[-1]:g} s of envelope) is shorter than the longest lag searched {search[1]:g} s")
    acf = np.correlate(x, x, "full")[x.size - 1:]
    inside = (lags >= search[0]) & (lags <= search[1])
    return float(lags[inside][np.argmax(acf[inside])])


def short_duration_plateau(cfg: dict, durations=PLATEAU) -> float:
    """Fig. 2-13's "constant for short maneuver durations (<0.3 hr)": sd(long end) / sd(short end).

    Eq. 2.96 without modeling error (:func:`repro.ch2_thrust.linear.maps.predict_thrust_uncertainty`)
    for the Fig. 2-13 duration sweep's design (``sweep_measurements`` positions
    over the duration, powered first half, 1σ = ``measurement_sigma``, the
    circular radius of Table 2.2's semi-major axis) with the EnKF's prior
    (:func:`repro.ch2_thrust.linear.enkf_comparison.enkf_equivalent_prior`). A
    constant sd gives 1.

    Parameters
    ----------
    cfg : dict
        ``ch2_thrust`` configuration section (SI).
    durations : tuple of float
        (short, long) maneuver durations (s), 0 < short < long.

    Returns
    -------
    float
        The ratio (dimensionless).

    Raises
    ------
    ValueError
        If the durations are not 0 < short < long.
    """
    short, long_ = (float(d) for d in durations)
    if not 0 < short < long_:
        raise ValueError(f"durations must be 0 < short < long (s), got {durations!r}")
    radius = cfg["orbit"]["semi_major_axis"]
    prior = enkf_equivalent_prior(cfg, radius)

    def sd(duration):
        times = np.linspace(0.0, duration, cfg["sweep_measurements"])
        return maps.predict_thrust_uncertainty(times, radius, cfg["powered_fraction"] * duration,
                                               cfg["measurement_sigma"], model_error=False, **prior)

    return float(sd(long_) / sd(short))


def interval_knee(cfg: dict, model_error: dict, grid=KNEE_GRID) -> float:
    """Fig. 2-12's knee "below approximately five minutes": the change of the interval exponent there.

    Eq. 2.96 with modeling error (:func:`repro.ch2_thrust.linear.maps.predict_thrust_uncertainty`,
    the white-noise limit of the GP) for the Fig. 2-12 design: ``duration`` with
    the powered first half, positions every Δt from t = 0, 1σ =
    ``measurement_sigma``, the circular radius of Table 2.2's semi-major axis,
    the EnKF's prior (:func:`repro.ch2_thrust.linear.enkf_comparison.enkf_equivalent_prior`)
    and the model-error GP the EnKF's process noise uses (``model_error``). On
    the geometric grid of intervals, the log-log slope of the posterior sd
    fitted below ``interval_fit_min`` minus the one fitted from it up: a knee
    below five minutes, where the sd falls faster with shorter intervals, makes
    it positive; one power law gives 0.

    Parameters
    ----------
    cfg : dict
        ``ch2_thrust`` configuration section (SI).
    model_error : dict
        Part-1 model-error results (``kernel_scale_m_s2``, ``kernel_length_s``: radial, along-track, ...).
    grid : tuple
        (shortest interval (s), longest interval (s), count), 0 < shortest <
        ``interval_fit_min`` < longest, count >= 4.

    Returns
    -------
    float
        Exponent below minus exponent above (dimensionless).

    Raises
    ------
    ValueError
        If the grid does not straddle ``interval_fit_min`` with two intervals on each side.
    """
    short, long_, count = float(grid[0]), float(grid[1]), int(grid[2])
    edge = float(cfg["interval_fit_min"])
    intervals = np.geomspace(short, long_, count) if 0 < short < long_ and count >= 4 else np.array([])
    below, above = intervals < edge, intervals >= edge
    if below.sum() < 2 or above.sum() < 2:
        raise ValueError(f"grid must hold at least two intervals (s) on each side of interval_fit_min = {edge:g} s, "
                         f"got {grid!r}")
    radius = cfg["orbit"]["semi_major_axis"]
    duration = cfg["duration"]
    scale, length = model_error["kernel_scale_m_s2"], model_error["kernel_length_s"]
    gp = dict(gp_radial=(float(scale[0]), float(length[0])), gp_along=(float(scale[1]), float(length[1])))
    prior = enkf_equivalent_prior(cfg, radius)
    sd = np.array([
        maps.predict_thrust_uncertainty(np.arange(int(duration // dt) + 1) * dt, radius,
                                        cfg["powered_fraction"] * duration, cfg["measurement_sigma"], **gp, **prior)
        for dt in intervals])

    def slope(mask):
        return float(np.polyfit(np.log(intervals[mask]), np.log(sd[mask]), 1)[0])

    return slope(below) - slope(above)


def claim_values(cfg: dict, results: dict) -> dict[str, float]:
    """Registry id -> value (SI or dimensionless) of the sentences this module measures.

    Parameters
    ----------
    cfg : dict
        ``ch2_thrust`` configuration section (SI).
    results : dict
        The loaded result files (``model_error``, ``main``, ``one_acceleration``; see
        :func:`repro.ch2_thrust.enkf.computed.compute_results`).

    Returns
    -------
    dict[str, float]
        Percentages as fractions, density in kg/m³, thrusts in N, the period in s,
        skewness, kurtosis, correlation, exponent change and ratios dimensionless.
    """
    main = results["main"]
    thrust, kappa = main["posterior"][:, 6], main["posterior"][:, 7]
    true = float(main["thrust_true_N"])
    one = results["one_acceleration"]
    fit_low, fit_high = (float(v) for v in one["fit_thrust_ci_N"])
    q_low, q_high = (float(v) for v in np.quantile(one["posterior"][:, 6], [0.025, 0.975]))
    me = results["model_error"]
    return {
        PREFIX + "s2_6.thrust_mean_error": abs(float(thrust.mean()) - true) / true,
        PREFIX + "s2_6.thrust_uncertainty_3sigma": 3.0 * float(thrust.std(ddof=1)) / true,
        PREFIX + "fig2_7.mean_density": float(kappa.mean()) / cfg["spacecraft"]["drag_area_coefficient"],
        PREFIX + "fig2_6.thrust_skewness": abs(float(stats.skew(thrust))),
        PREFIX + "fig2_8.thrust_kappa_correlation": float(np.corrcoef(thrust, kappa)[0, 1]),
        PREFIX + "s2_7_1.fit_thrust_ci_low": fit_low,
        PREFIX + "s2_7_1.fit_thrust_ci_high": fit_high,
        PREFIX + "fig2_15.thrust_ci_low": q_low,
        PREFIX + "fig2_15.thrust_ci_high": q_high,
        PREFIX + "ch5.uncertainty_reduction": (fit_high - fit_low) / (q_high - q_low),
        PREFIX + "fig2_1.error_period": envelope_period(me["time_s"], me["error_rtn_m_s2"][:, 1]),
        # Fig. 2-2's "near-Gaussian": the along-track error's tails, as its excess kurtosis (0 for a Gaussian)
        PREFIX + "fig2_2.along_track_excess_kurtosis": abs(float(stats.kurtosis(me["error_rtn_m_s2"][:, 1]))),
        PREFIX + "fig2_12.knee_exponent_change": interval_knee(cfg, me),
        PREFIX + "fig2_13.short_duration_plateau": short_duration_plateau(cfg),
    }
