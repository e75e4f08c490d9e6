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


# Figures that need only the configuration (and the seed).
for _name in [n for n in AB_FIGURES if n not in AB_RUN_FIGURES]:

    rule:
        name:
            _name
        output:
            pdf=f"figures/airbearing/{_name}.pdf",
            png=report(f"figures/airbearing/{_name}.png", caption=report_caption("airbearing", _name), category="Air-bearing paper"),
        log:
            f"logs/airbearing/{_name}.log",
        benchmark:
            f"results/benchmarks/{_name}.tsv",
        params:
            area="airbearing",
            name=_name,
            cfg=AB,
            n=AB_SIZES["curve_points"] if _name != "airbearing_figx1_twobody_check" else AB_SIZES["twobody_points"],
            seed=config["seed"],
        script:
            "../scripts/figure.py"


# Figures of the simulated escape run.
for _name in AB_RUN_FIGURES:

    rule:
        name:
            _name
        input:
            run="results/airbearing/escape_run.npz",
        output:
            pdf=f"figures/airbearing/{_name}.pdf",
            png=report(f"figures/airbearing/{_name}.png", caption=report_caption("airbearing", _name), category="Air-bearing paper"),
        log:
            f"logs/airbearing/{_name}.log",
        benchmark:
            f"results/benchmarks/{_name}.tsv",
        params:
            area="airbearing",
            name=_name,
            cfg=AB,
            seed=config["seed"],
        script:
            "../scripts/figure.py"


for _name in [n for n in AB_TABLES if n != "airbearing_tab03_claims"]:

    rule:
        name:
            _name
        output:
            csv=f"tables/airbearing/{_name}.csv",
            md=f"tables/airbearing/{_name}.md",
        log:
            f"logs/airbearing/{_name}.log",
        benchmark:
            f"results/benchmarks/{_name}.tsv",
        params:
            area="airbearing",
            name=_name,
            cfg=AB,
            n=AB_SIZES["twobody_points"],
            seed=config["seed"],
        script:
            "../scripts/table.py"


rule airbearing_tab03_claims:
    input:
        registry="data/published.csv",
        run="results/airbearing/escape_run.npz",
        run_no_delay="results/airbearing/escape_run_no_delay.npz",
    output:
        csv="tables/airbearing/airbearing_tab03_claims.csv",
        md="tables/airbearing/airbearing_tab03_claims.md",
    log:
        "logs/airbearing/airbearing_tab03_claims.log",
    benchmark:
        "results/benchmarks/airbearing_tab03_claims.tsv",
    params:
        area="airbearing",
        name="airbearing_tab03_claims",
        cfg=AB,
        n=AB_SIZES["twobody_points"],
        seed=config["seed"],
    script:
        "../scripts/table.py"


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
