# Thesis Ch. 4 -- electric anchoring and levitation (src/repro/ch4_levitation).
# Each rule is a few lines: a script under workflow/scripts calls the package.

from repro.ch4_levitation.curves import FIGURES as CH4_FIGURES
from repro.ch4_levitation.curves import MEASURED_FIGURES as CH4_MEASURED_FIGURES
from repro.ch4_levitation.tables import TABLE_4_2_ASTEROIDS

CH4 = config["ch4_levitation"]
CH4_SIZES = run_sizes(config, "ch4_levitation")
CH4_TABLES = ["ch4_tab02_anchoring_potential", "ch4_tab03_levitation_summary"]
ALL_OUTPUTS += [f for name in CH4_FIGURES for f in figure_outputs("ch4", name)]
ALL_OUTPUTS += [f for name in CH4_TABLES for f in table_outputs("ch4", name)]
COMPUTED_VALUES.append("results/computed/ch4_levitation.csv")


# Every figure but Fig. 4-6 needs the configuration, and Figs. 4-12 to 4-14 the quoted measurements.
for _name in [n for n in CH4_FIGURES if n != "ch4_fig06_anchoring_force"]:

    rule:
        name:
            _name
        input:
            measurements="data/ch4_quoted_measurements.csv" if _name in CH4_MEASURED_FIGURES else [],
        output:
            pdf=f"figures/ch4/{_name}.pdf",
            png=report(f"figures/ch4/{_name}.png", caption=report_caption("ch4", _name), category="Thesis Ch. 4"),
        log:
            f"logs/ch4/{_name}.log",
        benchmark:
            f"results/benchmarks/{_name}.tsv",
        params:
            area="ch4_levitation",
            name=_name,
            cfg=CH4,
            n=CH4_SIZES["curve_points"],
        script:
            "../scripts/figure.py"


rule ch4_fig06_anchoring_force:
    input:
        # the configured LCDB summary file, else the shipped, cited table
        asteroids=CH4["lightcurve_database"] or "data/asteroids.csv",
    output:
        pdf="figures/ch4/ch4_fig06_anchoring_force.pdf",
        png=report(
            "figures/ch4/ch4_fig06_anchoring_force.png",
            caption=report_caption("ch4", "ch4_fig06_anchoring_force"),
            category="Thesis Ch. 4",
        ),
    log:
        "logs/ch4/ch4_fig06_anchoring_force.log",
    benchmark:
        "results/benchmarks/ch4_fig06_anchoring_force.tsv",
    params:
        area="ch4_levitation",
        name="ch4_fig06_anchoring_force",
        cfg=CH4,
        n=CH4_SIZES["curve_points"],
        lcdb=bool(CH4["lightcurve_database"]),
        highlighted=list(TABLE_4_2_ASTEROIDS),
    script:
        "../scripts/figure.py"


for _name in CH4_TABLES:

    rule:
        name:
            _name
        input:
            asteroids="data/asteroids.csv",
            registry="data/published.csv",
        output:
            csv=f"tables/ch4/{_name}.csv",
            md=f"tables/ch4/{_name}.md",
        log:
            f"logs/ch4/{_name}.log",
        benchmark:
            f"results/benchmarks/{_name}.tsv",
        params:
            area="ch4_levitation",
            name=_name,
            cfg=CH4,
        script:
            "../scripts/table.py"


rule ch4_computed_values:
    input:
        asteroids="data/asteroids.csv",
        measurements="data/ch4_quoted_measurements.csv",
    output:
        "results/computed/ch4_levitation.csv",
    log:
        "logs/ch4/ch4_computed_values.log",
    benchmark:
        "results/benchmarks/ch4_computed_values.tsv",
    params:
        area="ch4_levitation",
        cfg=CH4,
    script:
        "../scripts/computed_values.py"
