# Thesis Ch. 2 part 1 -- thrust inference with an ensemble Kalman update (src/repro/ch2_thrust,
# Part 1). Compute once, plot many: the model-error record, three EnKF cases and every sweep
# point are their own jobs writing results/ch2/*.npz; figures, tables and the registry values
# read those. Each sweep point is a wildcard job, so `--cores N` (or a cluster executor, see
# profiles/slurm/) spreads a sweep over N workers.

from repro.ch2_thrust.enkf.files import FIGURE_INPUTS as CH2_FIGURES
from repro.ch2_thrust.enkf.files import SWEEPS as CH2_SWEEPS
from repro.ch2_thrust.enkf.files import figure_input_files as ch2_figure_inputs
from repro.ch2_thrust.enkf.files import sweep_result_files as ch2_sweep_files
from repro.ch2_thrust.enkf.outputs import TABLES as CH2_TABLES

CH2 = config["ch2_thrust"]
CH2_SIZES = run_sizes(config, "ch2_thrust")
ALL_OUTPUTS += [f for name in CH2_FIGURES for f in figure_outputs("ch2", name)]
ALL_OUTPUTS += [f for name in CH2_TABLES for f in table_outputs("ch2", name)]
COMPUTED_VALUES.append("results/computed/ch2_thrust.csv")


#: Keyword arguments of the sweep figures: the smallest abscissa of the exponent fit (s) and the
#: §2.6 30 ng threshold line (m/s^2) whose crossing the duration sweeps report.
CH2_FIGURE_KWARGS = {
    "ch2_fig11_sd_vs_duration": {"threshold": CH2["sd_threshold"]},
    "ch2_fig12_sd_vs_interval": {"minimum": CH2["interval_fit_min"]},
    "ch2_fig13_sd_without_model_error": {"minimum": CH2["ideal_long_duration_min"], "threshold": CH2["sd_threshold"]},
}


rule ch2_model_error:
    output:
        "results/ch2/model_error.npz",
    log:
        "logs/ch2/ch2_model_error.log",
    benchmark:
        "results/benchmarks/ch2_model_error.tsv",
    params:
        kind="model_error",
        cfg=CH2,
        sizes=CH2_SIZES,
        seed=config["seed"],
    script:
        "../scripts/ch2_thrust_compute.py"


rule ch2_case:
    input:
        model_error="results/ch2/model_error.npz",
    output:
        "results/ch2/{case}.npz",
    log:
        "logs/ch2/ch2_case_{case}.log",
    benchmark:
        "results/benchmarks/ch2_case/{case}.tsv",
    wildcard_constraints:
        case="main|heavy|one_acceleration",
    params:
        kind="case",
        case=lambda wc: wc.case,
        cfg=CH2,
        sizes=CH2_SIZES,
        seed=config["seed"],
    script:
        "../scripts/ch2_thrust_compute.py"


rule ch2_sweep_point:
    input:
        model_error="results/ch2/model_error.npz",
    output:
        "results/ch2/sweep/{sweep}/{index}.npz",
    log:
        "logs/ch2/sweep/{sweep}_{index}.log",
    benchmark:
        "results/benchmarks/ch2_sweep_point/{index}_{sweep}.tsv",
    wildcard_constraints:
        sweep="|".join(CH2_SWEEPS),
        index=r"\d+",
    params:
        kind="sweep",
        sweep=lambda wc: wc.sweep,
        index=lambda wc: int(wc.index),
        cfg=CH2,
        sizes=CH2_SIZES,
        seed=config["seed"],
    script:
        "../scripts/ch2_thrust_compute.py"


# figures and tables that read the same results are one job (repro.workflow.output_batches)
CH2_BATCHES = output_batches("ch2", area="ch2_thrust.enkf", area_dir="ch2", outputs=[
    *(figure(name, ch2_figure_inputs(name, CH2_SIZES), kwargs=CH2_FIGURE_KWARGS.get(name, {})) for name in CH2_FIGURES),
    *(table(name, {"model_error": "results/ch2/model_error.npz"}) for name in CH2_TABLES),
])

for _rule, _batch in CH2_BATCHES.items():

    rule:
        name:
            _rule
        input:
            _batch["input"],
        output:
            batch_output(_batch, "ch2", "Thesis Ch. 2"),
        log:
            f"logs/ch2/{_rule}.log",
        benchmark:
            f"results/benchmarks/{_rule}.tsv",
        params:
            outputs=_batch["outputs"],
        script:
            "../scripts/outputs.py"


rule ch2_computed_values:
    input:
        model_error="results/ch2/model_error.npz",
        main="results/ch2/main.npz",
        heavy="results/ch2/heavy.npz",
        one_acceleration="results/ch2/one_acceleration.npz",
        **{f"sweep_{name}": ch2_sweep_files(CH2_SIZES, name) for name in CH2_SWEEPS},
    output:
        "results/computed/ch2_thrust.csv",
    log:
        "logs/ch2/ch2_computed_values.log",
    benchmark:
        "results/benchmarks/ch2_computed_values.tsv",
    params:
        area="ch2_thrust.enkf",
        cfg=CH2,
    script:
        "../scripts/computed_values.py"
