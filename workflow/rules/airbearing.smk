# Air-bearing paper -- escape spirals, waypoint LP, simulated PD/PWM platform, Vicon (src/repro/airbearing).
# Each rule is a few lines: a script under workflow/scripts calls the package. The closed-loop
# escape run is computed once (results/airbearing/escape_run.npz); Figs. 5-6, the claims table and the
# registry numbers read it.

from repro.airbearing.curves import FIGURES as AB_FIGURES, RUN_FIGURES as AB_RUN_FIGURES, TABLES as AB_TABLES

AB = config["airbearing"]
AB_SIZES = run_sizes(config, "airbearing")
ALL_OUTPUTS += [f for name in AB_FIGURES for f in figure_outputs("airbearing", name)]
ALL_OUTPUTS += [f for name in AB_TABLES for f in table_outputs("airbearing", name)]
COMPUTED_VALUES.append("results/computed/airbearing.csv")


rule airbearing_escape_run:
    output:
        "results/airbearing/escape_run.npz",
    log:
        "logs/airbearing/airbearing_escape_run.log",
    benchmark:
        "results/benchmarks/airbearing_escape_run.tsv",
    params:
        cfg=AB,
        seed=config["seed"],
        driver_delay=None,
    script:
        "../scripts/airbearing_escape_run.py"


# The same run with the Emerald delay removed (10 ms minimum open time, §VI.B).
rule airbearing_escape_run_no_delay:
    output:
        "results/airbearing/escape_run_no_delay.npz",
    log:
        "logs/airbearing/airbearing_escape_run_no_delay.log",
    benchmark:
        "results/benchmarks/airbearing_escape_run_no_delay.tsv",
    params:
        cfg=AB,
        seed=config["seed"],
        driver_delay=0.0,
    script:
        "../scripts/airbearing_escape_run.py"


# Figures and tables that need only the configuration (and the seed) are one job, those of the
# simulated escape run another, the claims table (both runs and the registry) a third.
AB_BATCHES = output_batches("airbearing", area="airbearing", area_dir="airbearing", outputs=[
    *(figure(name, cfg=AB, n=AB_SIZES["curve_points"] if name != "airbearing_figx1_twobody_check" else AB_SIZES["twobody_points"],
             seed=config["seed"])
      for name in AB_FIGURES if name not in AB_RUN_FIGURES),
    *(figure(name, {"run": "results/airbearing/escape_run.npz"}, cfg=AB, seed=config["seed"]) for name in AB_RUN_FIGURES),
    *(table(name, cfg=AB, n=AB_SIZES["twobody_points"], seed=config["seed"]) for name in AB_TABLES if name != "airbearing_tab03_claims"),
    table("airbearing_tab03_claims",
          {"registry": "data/published.csv", "run": "results/airbearing/escape_run.npz",
           "run_no_delay": "results/airbearing/escape_run_no_delay.npz"},
          cfg=AB, n=AB_SIZES["twobody_points"], seed=config["seed"]),
])

for _rule, _batch in AB_BATCHES.items():

    rule:
        name:
            _rule
        input:
            _batch["input"],
        output:
            batch_output(_batch, "airbearing", "Air-bearing paper"),
        log:
            f"logs/airbearing/{_rule}.log",
        benchmark:
            f"results/benchmarks/{_rule}.tsv",
        params:
            outputs=_batch["outputs"],
        script:
            "../scripts/outputs.py"


rule airbearing_computed_values:
    input:
        run="results/airbearing/escape_run.npz",
        run_no_delay="results/airbearing/escape_run_no_delay.npz",
    output:
        "results/computed/airbearing.csv",
    log:
        "logs/airbearing/airbearing_computed_values.log",
    benchmark:
        "results/benchmarks/airbearing_computed_values.tsv",
    params:
        area="airbearing",
        cfg=AB,
        seed=config["seed"],
    script:
        "../scripts/computed_values.py"
