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


# Every figure but Fig. 4-6 needs the configuration, and Figs. 4-12 to 4-14 the quoted measurements;
# figures and tables that read the same files are one job (repro.workflow.output_batches).
CH4_BATCHES = output_batches("ch4", area="ch4_levitation", area_dir="ch4", outputs=[
    *(figure(name, {"measurements": "data/ch4_quoted_measurements.csv" if name in CH4_MEASURED_FIGURES else []},
             cfg=CH4, n=CH4_SIZES["curve_points"])
      for name in CH4_FIGURES if name != "ch4_fig06_anchoring_force"),
    # the configured LCDB summary file, else the shipped, cited table
    figure("ch4_fig06_anchoring_force", {"asteroids": CH4["lightcurve_database"] or "data/asteroids.csv"},
           cfg=CH4, n=CH4_SIZES["curve_points"], lcdb=bool(CH4["lightcurve_database"]),
           highlighted=list(TABLE_4_2_ASTEROIDS)),
    *(table(name, {"asteroids": "data/asteroids.csv", "registry": "data/published.csv"}, cfg=CH4) for name in CH4_TABLES),
])

for _rule, _batch in CH4_BATCHES.items():

    rule:
        name:
            _rule
        input:
            _batch["input"],
        output:
            batch_output(_batch, "ch4", "Thesis Ch. 4"),
        log:
            f"logs/ch4/{_rule}.log",
        benchmark:
            f"results/benchmarks/{_rule}.tsv",
        params:
            outputs=_batch["outputs"],
        script:
            "../scripts/outputs.py"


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
