"""Coulomb figures (plotting only): controls, trajectories, state and charge histories, family.

Each function takes a solved study (``store.read_study``), its metrics table
and the configuration section, and returns a matplotlib figure.
"""

from __future__ import annotations

import numpy as np

from repro.coulomb.dynamics import equal_and_opposite_charge, hill_free_drift
from repro.figstyle import THESIS_WIDTH, new_figure

STYLE = {"time": "-", "acceleration": "--", "fuel": ":", "power": "-."}
LABEL = {"time": "min time", "acceleration": "min acceleration", "fuel": "min fuel", "power": "min power"}


def _cost(name):
    for c in STYLE:
        if name.startswith(c):
            return c
    return "time"


def _charge(force, separation, cfg):
    """Craft-1 charge (C) of each node's Coulomb force: :func:`equal_and_opposite_charge` with the config's constants."""
    return equal_and_opposite_charge(force, separation, cfg["debye_length"], cfg["coulomb_constant"])


def _maneuver(study, summary, cfg, title, problems=None):
    fig, axes = new_figure(THESIS_WIDTH, 0.75, nrows=2, ncols=2)
    (a, b), (c, d) = axes
    names = problems or list(study)
    for name in names:
        s = study[name]
        cost = _cost(name)
        orbits = s["t_s"] * cfg["omega"] / (2 * np.pi)
        lab = LABEL[cost] + (" (stated limit)" if "stated" in name else "")
        kw = {"color": "0.5", "lw": 1.0} if "stated" in name else {}
        line, = a.plot(orbits, s["coulomb_force_N"] * 1e6, ":" if "stated" in name else STYLE[cost], label=f"CP {lab}", **kw)
        if np.any(s["ep_force_psi_N"] != 0):
            a.plot(orbits, s["ep_force_psi_N"] * 1e6, STYLE[cost], color=line.get_color(), alpha=0.5, lw=0.9)
        x = s["separation_m"] * np.cos(s["psi_rad"])
        y = s["separation_m"] * np.sin(s["psi_rad"])
        b.plot(y, x, STYLE[cost], color=line.get_color(), label=lab)
        b.plot(y[-1], x[-1], "s", color=line.get_color(), ms=3)
        c.plot(orbits, s["separation_m"], STYLE[cost], color=line.get_color())
        c2 = c.twinx() if not hasattr(c, "_twin") else c._twin
        c._twin = c2
        c2.plot(orbits, np.degrees(s["psi_rad"]), STYLE[cost], color=line.get_color(), alpha=0.5, lw=0.9)
        d.plot(orbits, _charge(s["coulomb_force_N"], s["separation_m"], cfg) * 1e6, STYLE[cost], color=line.get_color())
    a.set(xlabel="time (orbits)", ylabel="force (µN)", title="a) CP (and faint: EP F_ψ) controls")
    a.legend(fontsize=6)
    b.set(xlabel="along-track y (m)", ylabel="radial x (m)", title="b) in-plane trajectory (craft 1 rel. craft 2)")
    b.set_aspect("equal", adjustable="datalim")
    c.set(xlabel="time (orbits)", ylabel="separation L (m)", title="c) L (bold) and ψ (faint, deg)")
    if hasattr(c, "_twin"):
        c._twin.set_ylabel("ψ (deg)")
    d.set(xlabel="time (orbits)", ylabel="charge q1 (µC)", title="d) craft-1 charge (q2 = -q1)")
    fig.suptitle(title, fontsize=9)
    fig.subplots_adjust(hspace=0.55, wspace=0.75)
    return fig


def coulomb_fig03_expansion(study, summary, cfg):
    """Fig. 3: radial expansion 25 -> 35 m (min time, min acceleration, min power)."""
    return _maneuver(study, summary, cfg, "Fig. 3 -- radial expansion 25 → 35 m (calibrated limit; dotted grey: stated)",
                     ["time_calibrated", "acceleration", "power_calibrated", "time_stated"])


def coulomb_fig04_contraction(study, summary, cfg):
    """Fig. 4: radial contraction 25 -> 15 m."""
    return _maneuver(study, summary, cfg, "Fig. 4 -- radial contraction 25 → 15 m")


def coulomb_fig05_along_track(study, summary, cfg):
    """Fig. 5: radial -> along-track at 25 m, ψ_f = -π/2, all four costs."""
    return _maneuver(study, summary, cfg, "Fig. 5 -- radial → along-track at 25 m (ψ_f = -π/2)")


def coulomb_fig06_non_natural(study, summary, cfg):
    """Fig. 6: radial -> along-track at 25 m, ψ_f = +π/2 (non-natural); min time free, the other costs at a fixed t_f."""
    return _maneuver(study, summary, cfg, "Fig. 6 -- radial → along-track at 25 m, non-natural ψ_f = +π/2 "
                     "(min time free; acceleration, fuel, power at fixed t_f)",
                     [name for name in ("time", "acceleration", "fuel", "power") if name in study])


def _non_natural_family(study, summary):
    """Final separation (m) -> (trajectory arrays, summary row) of the non-natural min-time solves."""
    rows = summary.set_index("problem")
    return {float(rows.loc[name, "final_separation_m"]): (study[name], rows.loc[name])
            for name in study if name == "time" or name.startswith("family_time_")}


def coulomb_fig08_family_min_time(study, summary, cfg, non_natural=None, non_natural_summary=None):
    """Fig. 8: min-time family radial (25 m) -> along-track (25-125 m), natural (ψ_f = -π/2) and
    non-natural (ψ_f = +π/2, dashed, from ``non_natural``/``non_natural_summary``): trajectories and solve times."""
    fig, (a, b) = new_figure(THESIS_WIDTH, 0.45, ncols=2)
    times = summary[summary["cost"] == "time"]
    colors = {}
    for name, s in study.items():
        if not name.startswith("time_"):
            continue
        x = s["separation_m"] * np.cos(s["psi_rad"])
        y = s["separation_m"] * np.sin(s["psi_rad"])
        line, = a.plot(y, x, "-", label=name.split("_", 1)[1])
        colors[round(float(s["separation_m"][-1]))] = line.get_color()
    family = _non_natural_family(non_natural, non_natural_summary) if non_natural is not None else {}
    for sep, (s, _) in sorted(family.items()):
        x = s["separation_m"] * np.cos(s["psi_rad"])
        y = s["separation_m"] * np.sin(s["psi_rad"])
        a.plot(y, x, "--", lw=0.9, color=colors.get(round(sep), "0.4"))
    drift_t = np.linspace(0.0, float(times["final_time_s"].max()), 200)
    drift_x, drift_y = hill_free_drift(cfg["along_track"]["separation"], drift_t, cfg["omega"])
    a.plot(drift_y, drift_x, ":", color="k", lw=1, label="free drift (Hill)")
    a.set(xlabel="along-track y (m)", ylabel="radial x (m)",
          title="a) min-time paths (—: ψ_f = -π/2, --: +π/2)")
    a.set_aspect("equal", adjustable="datalim")
    a.legend(fontsize=6)
    b.plot(times["final_separation_m"], times["solve_time_s"], "o-", label="natural (IPOPT wall time)")
    if family:
        seps = sorted(family)
        b.plot(seps, [family[v][1]["solve_time_s"] for v in seps], "s--", color="C1",
               label="non-natural ψ_f = +π/2 (IPOPT wall time)")
    b.set(xlabel="final separation (m)", ylabel="solve time (s)", title="b) solve time")
    top = max([times["solve_time_s"].max()] + [row["solve_time_s"] for _, row in family.values()])
    b.set_ylim(0, 1.4 * top)  # room for the legend above the points
    b.legend(fontsize=6, loc="upper right")
    fig.subplots_adjust(wspace=0.4)
    return fig


def coulomb_fig07_family_controls(study, summary, cfg):
    """Fig. 7: RMS Coulomb and EP control over the family, per cost."""
    fig, (a, b) = new_figure(THESIS_WIDTH, 0.45, ncols=2)
    for cost in sorted(set(summary["cost"])):
        rows = summary[summary["cost"] == cost].sort_values("final_separation_m")
        a.plot(rows["final_separation_m"], rows["rms_coulomb_force_N"] * 1e6, STYLE[cost] + "o", ms=3, label=LABEL[cost])
        b.plot(rows["final_separation_m"], rows["rms_ep_force_N"] * 1e6, STYLE[cost] + "o", ms=3, label=LABEL[cost])
    a.set(xlabel="final separation (m)", ylabel="RMS CP thrust (µN)", title="a) Coulomb propulsion")
    b.set(xlabel="final separation (m)", ylabel="RMS EP thrust (µN)", title="b) electric propulsion")
    a.legend(fontsize=7)
    fig.subplots_adjust(wspace=0.4)
    return fig
