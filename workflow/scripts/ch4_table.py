"""Snakemake script: thesis Table 4.2 or 4.3 as CSV and Markdown, beside the published values."""

import sys
from pathlib import Path

snakemake = globals()["snakemake"]  # injected by Snakemake
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # the checkout's code

from repro.ch4_levitation.computed import table_4_2_asteroids  # noqa: E402
from repro.ch4_levitation.printed import table_4_2_printed, table_4_3_printed  # noqa: E402
from repro.ch4_levitation.tables import anchoring_table, levitation_summary_table  # noqa: E402
from repro.io import write_table  # noqa: E402
from repro.published import load_registry  # noqa: E402
from repro.workflow import logged  # noqa: E402

with logged(snakemake):
    cfg = snakemake.params.cfg
    vehicle, anchor, lev = cfg["vehicle"], cfg["anchoring"], cfg["levitation"]
    registry = load_registry(snakemake.input.registry)
    r = vehicle["radius"]

    if snakemake.params.table == "ch4_tab02_anchoring_potential":
        table = anchoring_table(table_4_2_asteroids(), anchor["height"], vehicle["mass"], r, r, anchor["bulk_density"])
        printed = table_4_2_printed(table, registry)
        title = (
            f"Table 4.2 -- source potential that anchors a {vehicle['mass']:g} kg vehicle (h = {anchor['height'] * 100:g} cm, "
            f"{r * 100:g} cm charging areas, gravity of {anchor['bulk_density'] / 1e3:g} g/cm³ subtracted)."
        )
    else:
        table = levitation_summary_table(
            lev["bodies"], vehicle["mass"], r, vehicle["characteristic_dimension"], lev["normalized_height"],
            lev["charging_potential"], lev["surface_current"],
        )
        printed = table_4_3_printed(table, registry)
        title = (
            f"Table 4.3 -- derived parameters for a {vehicle['mass']:g} kg, {vehicle['characteristic_dimension'] * 100:g} cm "
            f"vehicle with disk capacitance; {lev['surface_current'] * 1e6:g} µA charges the surface."
        )
    write_table(printed, snakemake.output.csv, snakemake.output.md, title=title)
