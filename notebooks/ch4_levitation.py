# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Thesis Chapter 4 — electric anchoring and levitation
#
# O. Jia-Richards, *Exploration of Planetary Bodies with Electrospray Thrusters*
# (MIT Sc.D. thesis, 2022), Chapter 4. A vehicle that fires an ionic-liquid ion
# source into the ground charges itself and the surface with opposite charges
# and is pulled down (anchoring); charging itself to the surface's polarity
# instead pushes it up (levitation). This notebook walks through the chapter
# with the same functions the workflow and the tests use
# (`repro.ch4_levitation`), in SI units; it converts to kV, mN or ms only for
# display.

# %%
import numpy as np
import pandas as pd

from repro.ch4_levitation import (
    anchoring_potential,
    attractive_force,
    computed_values,
    curves,
    figures,
    max_levitation_height,
    surface_field,
)
from repro.ch4_levitation.computed import table_4_2_asteroids
from repro.ch4_levitation.tables import anchoring_table, levitation_summary_table
from repro.config import load_config
from repro.figstyle import apply_style
from repro.published import load_registry
from repro.scorecard import build_scorecard, summary_line

apply_style()
config = load_config()
cfg = config["ch4_levitation"]
vehicle = cfg["vehicle"]
r = vehicle["radius"]

# %% [markdown]
# ## §4.3 — charging the surface
#
# With vehicle and charged spot both of radius 5 cm, the field the vehicle
# leaves behind on the surface is Eq. 4.13, reduced by the disk factor
# δ(h) of Eq. 4.12. The text quotes ≈ 5 kV/m at 10 kV and 10 cm:

# %%
print(f"E(10 kV, 10 cm) = {surface_field(1e4, 0.10, r, r) / 1e3:.2f} kV/m")
figures.ch4_fig04_surface_field(curves.fig04_surface_field(cfg, 200));

# %% [markdown]
# ## §4.4 — anchoring
#
# The residual charge pulls the vehicle down with Eq. 4.15; at 10 kV and
# 1 cm this is the "≈ 30 mN" the thesis uses as its electric line.

# %%
print(f"F_a(10 kV, 1 cm) = {attractive_force(1e4, 0.01, r, r) * 1e3:.1f} mN")

# %% [markdown]
# Table 4.2 asks which potential anchors a 1 kg vehicle on five small, fast
# spinning asteroids. The thesis does not print the height it used; 1 cm (the
# height of the 30 mN example) with the S-type surface gravity subtracted
# reproduces every row within 2 %:

# %%
anchor = cfg["anchoring"]
table_4_2 = anchoring_table(table_4_2_asteroids(), anchor["height"], vehicle["mass"], r, r, anchor["bulk_density"])
table_4_2.assign(required_potential_kV=table_4_2["required_potential_V"] / 1e3)[
    ["name", "radius_m", "period_s", "required_potential_kV"]
]

# %% [markdown]
# `anchoring_potential` is the one-call version for your own asteroid and
# vehicle. Say a 2 kg lander, 3 cm charging areas, on a 20 m body spinning
# every 5 minutes:

# %%
print(f"{anchoring_potential(20.0, 300.0, 0.01, mass=2.0, charge_radius=0.03, vehicle_radius=0.03, bulk_density=2710.0) / 1e3:.1f} kV")

# %% [markdown]
# ## §4.5 — levitation
#
# Levitation needs the vehicle charged like the surface. The surface must
# stay reachable by the ions, which caps the height (Eq. 4.26, infinite where
# the vehicle's own field beats the surface's):

# %%
for name, g in cfg["levitation"]["bodies"].items():
    heights = [max_levitation_height(g, v, vehicle["mass"], r) for v in (1e4, 5e4)]
    print(f"{name:7s} g = {g:5.2f} m/s²: h* = " + ", ".join(f"{h * 100:.2g} cm" for h in heights) + " at 10 / 50 kV")

# %% [markdown]
# Table 4.3, recomputed. The printed heights and speeds use the 10 cm
# characteristic dimension as the length and the charging rows the 10 kV of
# Table 4.1 — the reading `docs/deviations/ch4.md` documents.

# %%
lev = cfg["levitation"]
levitation_summary_table(
    lev["bodies"], vehicle["mass"], r, vehicle["characteristic_dimension"], lev["normalized_height"],
    lev["charging_potential"], lev["surface_current"],
)

# %%
figures.ch4_fig08_levitation_height(curves.fig08_levitation_height(cfg, 200));

# %% [markdown]
# ## §4.6–4.7 — the experiment
#
# The hardware traces are not in the text, so the experiment figures show the
# model band over the stated heights with the measured values the text quotes.

# %%
figures.ch4_fig12_attractive_run(curves.fig12_attractive_run(cfg, 200));

# %% [markdown]
# ## Chapter 4 on the scorecard
#
# Every Chapter 4 number of the registry beside the computed value. Misses are
# explained in the notes and in `docs/` (typos listed in `docs/errata.md`, numbers the thesis rounded
# before using them, and the experiment areas no reading reproduces exactly).

# %%
registry = load_registry()
card = build_scorecard(registry[registry["id"].str.startswith("thesis.ch4.")], computed_values(config))
print(summary_line(card))
pd.set_option("display.max_colwidth", 60)
card[["id", "published", "computed", "unit", "rel_error", "status"]]
