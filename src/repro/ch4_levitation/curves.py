"""Model curves behind the Chapter 4 figures (pure: arrays in, arrays out).

Each ``figNN_*`` function takes the ``ch4_levitation`` configuration section
and a point count and returns a dict of SI arrays and scalars that the
plotting function of the same name in :mod:`repro.ch4_levitation.figures`
draws. No plotting here, and no published result: every curve is computed.
"""

from __future__ import annotations

import numpy as np

from repro.ch4_levitation import anchoring, charging, experiment, levitation


def _logspace(bounds, n):
    low, high = bounds
    return np.geomspace(low, high, n)


def fig03_natural_levitation(cfg, n):
    """Fig. 4-3: source potential for natural-charging levitation vs body radius (V, m).

    Parameters
    ----------
    cfg : dict
        ``ch4_levitation`` configuration section (SI).
    n : int
        Number of curve points.

    Returns
    -------
    dict
        ``radius_m`` (n,) body radius (m, log-spaced); ``potential_V`` (n,)
        levitation potential (V); ``example_potential_V`` (V) and
        ``example_radius_m`` (m), the largest body at the example potential;
        ``capacitance_F`` (F); ``bulk_density_kg_m3`` (kg/m³).
    """
    vehicle, natural = cfg["vehicle"], cfg["natural_charging"]
    c_nat = charging.sphere_capacitance(vehicle["natural_capacitance_radius"])
    radius = _logspace(natural["radius_range"], n)
    gravity = charging.surface_gravity(radius, natural["bulk_density"])
    potential = charging.natural_levitation_potential(gravity, vehicle["mass"], c_nat, natural["surface_field"])
    example_v = natural["example_potential"]
    example_r = charging.natural_levitation_max_radius(
        example_v, vehicle["mass"], c_nat, natural["surface_field"], natural["bulk_density"]
    )
    return {"radius_m": radius, "potential_V": potential, "example_potential_V": example_v, "example_radius_m": example_r,
            "capacitance_F": c_nat, "bulk_density_kg_m3": natural["bulk_density"]}


def _height_family(cfg, n, quantity):
    vehicle, surface = cfg["vehicle"], cfg["surface_charging"]
    r = vehicle["radius"]
    height = _logspace(surface["height_range"], n)
    curves = {}
    for potential in surface["figure_potentials"]:
        if quantity == "field":
            curves[potential] = charging.surface_field(potential, height, r, r)
        else:
            curves[potential] = anchoring.attractive_force(potential, height, r, r)
    return height, curves


def fig04_surface_field(cfg, n):
    """Fig. 4-4: artificial field (V/m) vs height (m) per source potential (V).

    Parameters
    ----------
    cfg : dict
        ``ch4_levitation`` configuration section (SI).
    n : int
        Number of curve points.

    Returns
    -------
    dict
        ``height_m`` (n,) height (m, log-spaced); ``field_V_m`` dict mapping
        each source potential (V) to an (n,) field (V/m); ``example`` tuple
        (height (m), field (V/m)).
    """
    height, curves = _height_family(cfg, n, "field")
    example = cfg["surface_charging"]["field_example"]
    r = cfg["vehicle"]["radius"]
    return {"height_m": height, "field_V_m": curves, "example": (example["height"], charging.surface_field(example["potential"], example["height"], r, r))}


def fig05_attractive_force(cfg, n):
    """Fig. 4-5: attractive force (N) vs height (m) per source potential (V).

    Parameters
    ----------
    cfg : dict
        ``ch4_levitation`` configuration section (SI).
    n : int
        Number of curve points.

    Returns
    -------
    dict
        ``height_m`` (n,) height (m, log-spaced); ``force_N`` dict mapping each
        source potential (V) to an (n,) force (N); ``example`` tuple
        (height (m), force (N)).
    """
    height, curves = _height_family(cfg, n, "force")
    example = cfg["surface_charging"]["force_example"]
    r = cfg["vehicle"]["radius"]
    return {"height_m": height, "force_N": curves,
            "example": (example["height"], anchoring.attractive_force(example["potential"], example["height"], r, r))}


def fig06_anchoring_force(cfg, n, asteroids, highlighted=()):
    """Fig. 4-6: anchoring force (N) of each asteroid vs radius (m), with the two lines.

    Parameters
    ----------
    cfg : dict
        ``ch4_levitation`` configuration.
    n : int
        Points of the gravity line.
    asteroids : pandas.DataFrame
        ``name, radius_m, period_s`` (shipped table or LCDB).
    highlighted : sequence of str
        Names to label (the Table 4.2 asteroids).

    Returns
    -------
    dict
        ``radius_m`` (k,) asteroid radius (m) and ``force_N`` (k,) anchoring
        force (N), one per table row; ``names`` list of k str; ``highlighted``
        the names to label; ``line_radius_m`` (n,) (m) and ``gravity_force_N``
        (n,) vehicle weight on a uniform body (N); ``electric_force_N`` the
        example attractive force (N); ``bulk_density_kg_m3`` (kg/m³).
    """
    vehicle, anchor, surface = cfg["vehicle"], cfg["anchoring"], cfg["surface_charging"]
    m, r = vehicle["mass"], vehicle["radius"]
    force = anchoring.anchoring_force(m, asteroids["radius_m"].to_numpy(), asteroids["period_s"].to_numpy())
    line_radius = _logspace(anchor["radius_range"], n)
    gravity_force = m * charging.surface_gravity(line_radius, anchor["bulk_density"])
    electric = anchoring.attractive_force(surface["force_example"]["potential"], surface["force_example"]["height"], r, r)
    names = asteroids["name"].tolist()
    return {"radius_m": asteroids["radius_m"].to_numpy(), "force_N": np.asarray(force), "names": names,
            "highlighted": [name for name in names if name in set(highlighted)],
            "line_radius_m": line_radius, "gravity_force_N": gravity_force, "electric_force_N": electric,
            "bulk_density_kg_m3": anchor["bulk_density"]}


def fig07_levitation_potential(cfg, n):
    """Fig. 4-7: source potential (V) vs surface gravity (m/s²), natural and ion-bombardment.

    Parameters
    ----------
    cfg : dict
        ``ch4_levitation`` configuration section (SI).
    n : int
        Number of curve points.

    Returns
    -------
    dict
        ``gravity_m_s2`` (n,) surface gravity (m/s², log-spaced);
        ``natural_potential_V`` and ``bombardment_potential_V`` (n,) (V);
        ``height_m`` levitation height (m); ``bodies`` dict of body name to
        surface gravity (m/s²).
    """
    vehicle, natural, lev = cfg["vehicle"], cfg["natural_charging"], cfg["levitation"]
    m, r = vehicle["mass"], vehicle["radius"]
    gravity = _logspace(lev["gravity_range"], n)
    c_nat = charging.sphere_capacitance(vehicle["natural_capacitance_radius"])
    natural_v = charging.natural_levitation_potential(gravity, m, c_nat, natural["surface_field"])
    bombarded_v = levitation.levitation_potential(gravity, m, lev["height"], charging.disk_capacitance(r), r, r)
    return {"gravity_m_s2": gravity, "natural_potential_V": natural_v, "bombardment_potential_V": bombarded_v,
            "height_m": lev["height"], "bodies": lev["bodies"]}


def fig08_levitation_height(cfg, n):
    """Fig. 4-8: normalized maximum levitation height vs surface gravity (m/s²) per potential (V).

    Parameters
    ----------
    cfg : dict
        ``ch4_levitation`` configuration section (SI).
    n : int
        Number of curve points.

    Returns
    -------
    dict
        ``gravity_m_s2`` (n,) surface gravity (m/s², log-spaced);
        ``normalized_height`` dict mapping each potential (V) to an (n,)
        height over vehicle radius (dimensionless, ``inf`` where unbounded);
        ``bodies`` dict of body name to surface gravity (m/s²).
    """
    lev = cfg["levitation"]
    gravity = _logspace(lev["gravity_range"], n)
    curves = {v: levitation.normalized_max_levitation_height(gravity, v, cfg["vehicle"]["mass"]) for v in lev["height_potentials"]}
    return {"gravity_m_s2": gravity, "normalized_height": curves, "bodies": lev["bodies"]}


def fig09_charging_time(cfg, n):
    """Fig. 4-9: surface charging time (s) vs surface gravity (m/s²).

    Parameters
    ----------
    cfg : dict
        ``ch4_levitation`` configuration section (SI).
    n : int
        Number of curve points.

    Returns
    -------
    dict
        ``gravity_m_s2`` (n,) surface gravity (m/s², log-spaced);
        ``charging_time_s`` (n,) (s); ``bodies`` dict of body name to surface
        gravity (m/s²); ``current_A`` surface current (A); ``potential_V``
        charging potential (V).
    """
    vehicle, lev = cfg["vehicle"], cfg["levitation"]
    m, r = vehicle["mass"], vehicle["radius"]
    gravity = _logspace(lev["gravity_range"], n)
    field = levitation.levitation_surface_field(gravity, m, charging.disk_capacitance(r), lev["charging_potential"])
    t_c = levitation.surface_charging_time(r, field, lev["surface_current"])
    return {"gravity_m_s2": gravity, "charging_time_s": t_c, "bodies": lev["bodies"],
            "current_A": lev["surface_current"], "potential_V": lev["charging_potential"]}


#: The figures that draw a quoted measurement (their rules declare the measurements file as an input).
MEASURED_FIGURES = ("ch4_fig12_attractive_run", "ch4_fig13_repulsive_run", "ch4_fig14_force_vs_potential")


def _measured(run, measurements):
    # imported here: pandas is most of every other Ch. 4 figure job's start-up
    from repro.ch4_levitation.measurements import load_quoted_measurements

    table = load_quoted_measurements(measurements).set_index("run")
    return float(table.loc[run, "value_si"]), float(table.loc[run, "potential_V"])


def fig12_attractive_run(cfg, n, measurements=None):
    """Fig. 4-12: model attractive force (N) vs initial height (m) at the run's potential.

    Parameters
    ----------
    cfg : dict
        ``ch4_levitation`` configuration section (SI).
    n : int
        Number of curve points.
    measurements : str or Path, optional
        The quoted-measurements CSV; default the shipped ``data/ch4_quoted_measurements.csv``.

    Returns
    -------
    dict
        ``height_m`` (n,) (m); ``force_N`` (n,) model force (N);
        ``height_band_m`` (low, high) (m); ``force_band_N`` sorted pair (N);
        ``measured_N`` measured force (N); ``potential_V`` (V).
    """
    ex = cfg["experiment"]
    r = ex["radius"]
    low, high = ex["attractive"]["height_range"]
    height = np.linspace(0.8 * low, 1.2 * high, n)
    force = anchoring.attractive_force(ex["attractive"]["potential"], height, r, r)
    measured, _ = _measured("attractive", measurements)
    band = anchoring.attractive_force(ex["attractive"]["potential"], np.array([low, high]), r, r)
    return {"height_m": height, "force_N": force, "height_band_m": (low, high), "force_band_N": tuple(sorted(band)),
            "measured_N": measured, "potential_V": ex["attractive"]["potential"]}


def fig13_repulsive_run(cfg, n, measurements=None):
    """Fig. 4-13: model repulsive force (N) vs initial height (m) at the run's potential.

    Parameters
    ----------
    cfg : dict
        ``ch4_levitation`` configuration section (SI).
    n : int
        Number of curve points.
    measurements : str or Path, optional
        The quoted-measurements CSV; default the shipped ``data/ch4_quoted_measurements.csv``.

    Returns
    -------
    dict
        ``height_m`` (n,) (m); ``force_N`` (n,) model force (N);
        ``height_band_m`` (low, high) (m); ``force_band_N`` sorted pair (N);
        ``measured_N`` measured force (N); ``potential_V`` (V).
    """
    ex = cfg["experiment"]
    r = ex["radius"]
    c_test = charging.disk_capacitance(r)
    low, high = ex["repulsive"]["height_range"]
    height = np.linspace(0.8 * low, 1.2 * high, n)
    force = levitation.repulsive_force(ex["repulsive"]["potential"], height, c_test, r, r)
    measured, _ = _measured("repulsive", measurements)
    band = levitation.repulsive_force(ex["repulsive"]["potential"], np.array([low, high]), c_test, r, r)
    return {"height_m": height, "force_N": force, "height_band_m": (low, high), "force_band_N": tuple(sorted(band)),
            "measured_N": measured, "potential_V": ex["repulsive"]["potential"]}


def fig14_force_vs_potential(cfg, n, measurements=None):
    """Fig. 4-14: model attractive-force band (N) vs source potential (V) over the height range.

    Parameters
    ----------
    cfg : dict
        ``ch4_levitation`` configuration section (SI).
    n : int
        Number of curve points.
    measurements : str or Path, optional
        The quoted-measurements CSV; default the shipped ``data/ch4_quoted_measurements.csv``.

    Returns
    -------
    dict
        ``potential_V`` (n,) (V); ``force_low_height_N`` and
        ``force_high_height_N`` (n,) model force at the band's ends (N);
        ``height_band_m`` (low, high) (m); ``measured_N`` (N);
        ``measured_potential_V`` (V).
    """
    ex = cfg["experiment"]
    r = ex["radius"]
    potential = np.linspace(*ex["sweep"]["potential_range"], n)
    low, high = ex["sweep"]["height_range"]
    measured, measured_v = _measured("sweep_2kV", measurements)
    return {"potential_V": potential,
            "force_low_height_N": anchoring.attractive_force(potential, low, r, r),
            "force_high_height_N": anchoring.attractive_force(potential, high, r, r),
            "height_band_m": (low, high), "measured_N": measured, "measured_potential_V": measured_v}


def fig15_leakage(cfg, n):
    """Fig. 4-15: model attractive force (N) vs time after turn-off (s) with the leakage of §4.7.

    Parameters
    ----------
    cfg : dict
        ``ch4_levitation`` configuration section (SI).
    n : int
        Number of curve points.

    Returns
    -------
    dict
        ``time_s`` (n,) (s); ``potential_V`` (n,) linearly decaying potential
        (V); ``force_low_height_N`` and ``force_high_height_N`` (n,) (N);
        ``height_band_m`` (low, high) (m); ``leakage_current_A`` (A).
    """
    ex = cfg["experiment"]
    r = ex["radius"]
    leak = ex["leakage"]
    c_test = charging.disk_capacitance(r)
    current = experiment.leakage_current(c_test, leak["potential_drop"], leak["duration"])
    time = np.linspace(0.0, leak["duration"], n)
    # constant leakage current: the potential falls linearly (dV/dt = -I / C)
    potential = leak["start_potential"] - current / c_test * time
    low, high = ex["sweep"]["height_range"]
    return {"time_s": time, "potential_V": potential,
            "force_low_height_N": anchoring.attractive_force(potential, low, r, r),
            "force_high_height_N": anchoring.attractive_force(potential, high, r, r),
            "height_band_m": (low, high), "leakage_current_A": current}


#: Figure name -> curve function, for the workflow.
FIGURES = {
    "ch4_fig03_natural_levitation": fig03_natural_levitation,
    "ch4_fig04_surface_field": fig04_surface_field,
    "ch4_fig05_attractive_force": fig05_attractive_force,
    "ch4_fig06_anchoring_force": fig06_anchoring_force,
    "ch4_fig07_levitation_potential": fig07_levitation_potential,
    "ch4_fig08_levitation_height": fig08_levitation_height,
    "ch4_fig09_charging_time": fig09_charging_time,
    "ch4_fig12_attractive_run": fig12_attractive_run,
    "ch4_fig13_repulsive_run": fig13_repulsive_run,
    "ch4_fig14_force_vs_potential": fig14_force_vs_potential,
    "ch4_fig15_leakage": fig15_leakage,
}
